#include "core/param_spec.h"

#include <sstream>

namespace swarmform::core {

const char* kindName(ParamKind kind) {
  switch (kind) {
    case ParamKind::kReal:
      return "real";
    case ParamKind::kInt:
      return "int";
    case ParamKind::kBool:
      return "bool";
    case ParamKind::kEnum:
      return "enum";
    case ParamKind::kPoint:
      return "point";
    case ParamKind::kPoints:
      return "points";
    case ParamKind::kList:
      return "list";
    case ParamKind::kText:
      return "text";
  }
  return "?";
}

bool hasRange(const ParamSpec& spec) { return spec.kind == ParamKind::kReal || spec.kind == ParamKind::kInt; }

bool inRange(const ParamSpec& spec, double value) {
  if (!hasRange(spec)) return true;
  const bool above_min = spec.min_exclusive ? value > spec.min : value >= spec.min;
  return above_min && value <= spec.max;
}

std::string messageNumber(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

std::string rangeText(const ParamSpec& spec) {
  switch (spec.kind) {
    case ParamKind::kReal:
    case ParamKind::kInt: {
      // append() rather than operator+ chains: GCC 12 reports a false -Wrestrict on those.
      std::string s(spec.min_exclusive ? "(" : "[");
      s.append(messageNumber(spec.min)).append(", ").append(messageNumber(spec.max)).append("]");
      return s;
    }
    case ParamKind::kBool:
      return "true|false";
    case ParamKind::kEnum: {
      std::string s;
      for (const auto& c : spec.choices) s += (s.empty() ? "" : "|") + c;
      return s;
    }
    case ParamKind::kPoint:
    case ParamKind::kPoints:
    case ParamKind::kList:
    case ParamKind::kText:
      return "";
  }
  return "";
}

}  // namespace swarmform::core
