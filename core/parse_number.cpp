#include "core/parse_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace swarmform::core {

bool parseFiniteNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  // A NUL inside `text` stops strtod early, so the end check also rejects "1\0x".
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
  out = v;
  return true;
}

}  // namespace swarmform::core
