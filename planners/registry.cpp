#include "planners/registry.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/csv.h"
#include "core/param_spec.h"
#include "core/parse_number.h"

namespace swarmform::planners {

namespace {


// Full-string numeric parses: "1.5x" or "" are errors, not 1.5 / 0.
bool parseInt(const std::string& text, long& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return false;
  out = v;
  return true;
}

bool parseBool(const std::string& text, bool& out) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") {
    out = true;
    return true;
  }
  if (text == "false" || text == "0" || text == "no" || text == "off") {
    out = false;
    return true;
  }
  return false;
}

}  // namespace

// --- Params -------------------------------------------------------------------------------------

const std::string& Params::text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::invalid_argument("planner parameter '" + name + "' is not set");
  return it->second;
}

double Params::real(const std::string& name) const {
  double v = 0.0;
  if (!core::parseFiniteNumber(text(name), v))
    throw std::invalid_argument("planner parameter '" + name + "' = '" + text(name) + "' is not a real number");
  return v;
}

long Params::integer(const std::string& name) const {
  long v = 0;
  if (!parseInt(text(name), v))
    throw std::invalid_argument("planner parameter '" + name + "' = '" + text(name) + "' is not an integer");
  return v;
}

bool Params::boolean(const std::string& name) const {
  bool v = false;
  if (!parseBool(text(name), v))
    throw std::invalid_argument("planner parameter '" + name + "' = '" + text(name) + "' is not a boolean");
  return v;
}

// --- PlannerRegistry ----------------------------------------------------------------------------

PlannerRegistry& PlannerRegistry::instance() {
  // Never destroyed: plugin factories may live in libraries unloaded at exit.
  static PlannerRegistry* registry = [] {
    auto* r = new PlannerRegistry;
    registerBuiltinPlanners(*r);
    return r;
  }();
  return *registry;
}

void PlannerRegistry::add(PlannerType type) {
  if (type.type.empty()) throw std::logic_error("planner registry: empty planner type id");
  if (types_.count(type.type) != 0)
    throw std::logic_error("planner registry: duplicate planner type '" + type.type + "'");
  for (const ParamSpec& spec : type.params) {
    if (spec.kind != ParamKind::kReal && spec.kind != ParamKind::kInt && spec.kind != ParamKind::kBool &&
        spec.kind != ParamKind::kEnum)
      throw std::logic_error("planner registry: parameter '" + spec.name + "' of '" + type.type + "' has kind " +
                             core::kindName(spec.kind) + " (planners take real, int, bool or enum)");
  }
  std::string name = type.type;
  types_.emplace(std::move(name), std::move(type));
}

const PlannerType* PlannerRegistry::find(const std::string& type) const {
  const auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> PlannerRegistry::typeIds() const {
  std::vector<std::string> ids;
  ids.reserve(types_.size());
  for (const auto& [id, type] : types_) ids.push_back(id);
  return ids;
}

Params PlannerRegistry::validate(const std::string& type, const ParamValues& values) const {
  const PlannerType* t = find(type);
  if (t == nullptr)
    throw std::invalid_argument("unknown planner type '" + type + "' (valid: " + core::joined(typeIds(), ", ") + ")");
  const std::string where = "planner type '" + type + "': ";

  for (const auto& [name, value] : values) {
    bool declared = false;
    for (const auto& spec : t->params) declared = declared || spec.name == name;
    if (!declared) {
      std::vector<std::string> names;
      for (const auto& spec : t->params) names.push_back(spec.name);
      throw std::invalid_argument(where + "unknown parameter '" + name +
                                  "' (declared: " + (names.empty() ? std::string("none") : core::joined(names, ", ")) + ")");
    }
  }

  ParamValues out;
  for (const auto& spec : t->params) {
    const auto it = values.find(spec.name);
    std::string value = it == values.end() ? spec.default_value : it->second;
    const std::string head = where + "parameter '" + spec.name + "' = '" + value + "' ";
    switch (spec.kind) {
      case ParamKind::kReal: {
        double v = 0.0;
        if (!core::parseFiniteNumber(value, v)) throw std::invalid_argument(head + "is not a real number");
        if (v < spec.min || v > spec.max)
          throw std::invalid_argument(head + "is out of range [" + core::messageNumber(spec.min) + ", " +
                                      core::messageNumber(spec.max) + "]");
        break;
      }
      case ParamKind::kInt: {
        long v = 0;
        if (!parseInt(value, v)) throw std::invalid_argument(head + "is not an integer");
        if (static_cast<double>(v) < spec.min || static_cast<double>(v) > spec.max)
          throw std::invalid_argument(head + "is out of range [" + core::messageNumber(spec.min) + ", " +
                                      core::messageNumber(spec.max) + "]");
        break;
      }
      case ParamKind::kBool: {
        bool v = false;
        if (!parseBool(value, v)) throw std::invalid_argument(head + "is not a boolean (expected true or false)");
        value = v ? "true" : "false";
        break;
      }
      case ParamKind::kEnum: {
        bool ok = false;
        for (const auto& c : spec.choices) ok = ok || c == value;
        if (!ok) throw std::invalid_argument(head + "is not one of " + core::joined(spec.choices, "|"));
        break;
      }
      case ParamKind::kPoint:
      case ParamKind::kPoints:
      case ParamKind::kList:
      case ParamKind::kText:
        throw std::logic_error(where + "parameter '" + spec.name + "' has a kind planners do not support (" +
                               core::kindName(spec.kind) + ")");
    }
    out.emplace(spec.name, std::move(value));
  }
  return Params(std::move(out));
}

std::unique_ptr<Planner> PlannerRegistry::create(const std::string& type, const ParamValues& values,
                                                 const PlanningSpace& space) const {
  Params params = validate(type, values);
  const PlannerType* t = find(type);
  if (!t->factory) throw std::logic_error("planner type '" + type + "' has no factory");
  if (space.dimensions != 2 && space.dimensions != 3)
    throw std::logic_error("planner type '" + type + "': a planning space of " + std::to_string(space.dimensions) +
                           " dimensions");
  if (space.dimensions == 3) {
    if (!t->capabilities.plans_3d) {
      std::vector<std::string> three;
      for (const auto& [id, other] : types_)
        if (other.capabilities.plans_3d) three.push_back(id);
      throw std::invalid_argument("planner type '" + type + "' plans in 2D only, the scenario is 3D (expected one of " +
                                  (three.empty() ? std::string("none") : core::joined(three, ", ")) + ")");
    }
  } else if (space.world == nullptr && space.grid == nullptr) {
    throw std::invalid_argument("planner type '" + type + "': the planning space has neither a world nor a grid");
  }
  return t->factory(space, params);
}

}  // namespace swarmform::planners
