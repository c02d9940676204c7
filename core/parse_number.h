#pragma once
// The one rule for reading a real number from text (planner parameters, bench configs, CSV fields).
#include <string>

namespace swarmform::core {

// Parses all of `text` as a finite real number with std::strtod (decimal or hex float, optional
// sign, leading white space allowed). Returns false and leaves `out` unchanged when `text` is
// empty, has any character left over (trailing white space included), is out of range (ERANGE:
// overflow, or underflow to zero or a subnormal) or is inf/nan. "1.5x" or "" are errors, not 1.5 / 0.
bool parseFiniteNumber(const std::string& text, double& out);

}  // namespace swarmform::core
