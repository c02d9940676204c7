#pragma once
// One description of a named parameter for every extension point: planner parameters, controller
// gains and obstacle-geometry keys. `swarmform list` prints it, validation checks against it and the
// docs tables show the same fields.
#include <string>
#include <vector>

namespace swarmform::core {

enum class ParamKind {
  kReal,    // a finite number
  kInt,     // an integer
  kBool,    // true or false
  kEnum,    // one of `choices`
  kPoint,   // [x, y]
  kPoints,  // [[x, y], ...]
  kList,    // another list shape (the description says which)
  kText,    // a string, e.g. a file path
};

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kReal;
  // As text, e.g. "0.05", "8", "true", "octile". Empty: the parameter is required (or has no
  // default that can be written as one value; the description says what happens without it).
  std::string default_value;
  double min = 0.0;  // inclusive range for kReal / kInt (+-infinity for an open end)
  double max = 0.0;
  std::vector<std::string> choices;  // for kEnum
  std::string description;           // one line, including the trade-off it controls
  std::string unit;                  // e.g. "m", "m/s", "1/s"; empty = dimensionless or not a number
  bool min_exclusive = false;        // the range is (min, max] rather than [min, max]
};

// "real", "int", "bool", "enum", "point", "points", "list", "text".
const char* kindName(ParamKind kind);
// Whether min / max apply (kReal and kInt).
bool hasRange(const ParamSpec& spec);
// Whether `value` lies in the spec's range (always true for kinds without one).
bool inRange(const ParamSpec& spec, double value);
// The range for messages and listings: "[0, 1000]", "(0, 1]", "[0, inf]"; "true|false" for kBool,
// "a|b" for kEnum, "" for the others (their description says what shape they take).
std::string rangeText(const ParamSpec& spec);
// A number for an error message or a listing, as `std::ostream <<` prints it ("0.05", "1e+06", "inf").
// (CSV outputs use core::formatNumber, %.9g.)
std::string messageNumber(double value);

}  // namespace swarmform::core
