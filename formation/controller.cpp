// The controller registry: names, descriptions, declared gains, placement, factory.
#include "formation/controller.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parse_number.h"
#include "formation/controller_internal.h"

namespace swarmform::formation {

ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r;
    registerBuiltinControllers(r);
    return r;
  }();
  return registry;
}

void ControllerRegistry::add(ControllerType type) {
  const std::string where = "controller registry: '" + type.name + "': ";
  if (type.name.empty()) throw std::logic_error("controller registry: empty controller name");
  if (find(type.name)) throw std::logic_error(where + "registered twice");
  if (!type.factory) throw std::logic_error(where + "has no factory");
  if (type.placement != "goal" && type.placement != "travel")
    throw std::logic_error(where + "placement '" + type.placement + "' is not goal or travel");
  for (const core::ParamSpec& p : type.params) {
    double v = 0.0;
    if (p.kind != core::ParamKind::kReal) throw std::logic_error(where + "gain '" + p.name + "' is not kReal");
    if (!core::parseFiniteNumber(p.default_value, v) || !core::inRange(p, v))
      throw std::logic_error(where + "gain '" + p.name + "' default '" + p.default_value + "' is not a number in " +
                             core::rangeText(p));
  }
  types_.push_back(std::move(type));
}

const ControllerType* ControllerRegistry::find(const std::string& name) const {
  for (const ControllerType& t : types_)
    if (t.name == name) return &t;
  return nullptr;
}

const std::string& ControllerRegistry::defaultName() const {
  if (types_.empty()) throw std::logic_error("controller registry: no controller registered");
  return types_.front().name;
}

std::string ControllerRegistry::nameList(const char* separator) const {
  std::string names;
  for (const ControllerType& t : types_) names += (names.empty() ? "" : separator) + t.name;
  return names;
}

Gains ControllerRegistry::validate(const std::string& name, const Gains& gains) const {
  const ControllerType* type = find(name);
  if (!type) throw std::invalid_argument("unknown controller '" + name + "' (valid: " + nameList() + ")");
  Gains full;
  for (const core::ParamSpec& g : type->params) {
    double v = 0.0;
    core::parseFiniteNumber(g.default_value, v);  // checked by add()
    full[g.name] = v;
  }
  for (const auto& [key, value] : gains) {
    const core::ParamSpec* spec = nullptr;
    for (const core::ParamSpec& g : type->params)
      if (g.name == key) spec = &g;
    if (!spec) {
      std::string valid;
      for (const core::ParamSpec& g : type->params) valid += (valid.empty() ? "" : ", ") + g.name;
      throw std::invalid_argument("unknown gain '" + key + "' for controller '" + name + "' (valid: " + valid + ")");
    }
    if (!std::isfinite(value))
      throw std::invalid_argument("gain '" + key + "' of controller '" + name + "' is not finite");
    if (!core::inRange(*spec, value))
      throw std::invalid_argument("gain '" + key + "' of controller '" + name + "' = " + core::messageNumber(value) +
                                  " is out of range " + core::rangeText(*spec));
    full[key] = value;
  }
  return full;
}

std::unique_ptr<Controller> ControllerRegistry::create(const std::string& name, const Gains& gains,
                                                       const ShapeLayers& layers, const AgentParams& agents) const {
  const Gains full = validate(name, gains);
  detail::checkAgents(agents);
  if (layers.width() <= 0 || layers.blackCount() == 0)
    throw std::invalid_argument("controller '" + name + "': the shape layers are empty");
  return find(name)->factory(full, layers, agents);
}

const std::vector<ControllerType>& controllerTypes() { return ControllerRegistry::instance().all(); }

std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const ShapeLayers& layers,
                                           const AgentParams& agents) {
  return ControllerRegistry::instance().create(name, gains, layers, agents);
}

const std::string& defaultControllerName() { return ControllerRegistry::instance().defaultName(); }

}  // namespace swarmform::formation
