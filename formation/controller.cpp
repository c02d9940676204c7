// Controller registry: names, descriptions, declared gains, factory.
#include "formation/controller.h"

#include <stdexcept>
#include <string>

#include "formation/controller_internal.h"

namespace swarmform::formation {

const std::vector<ControllerType>& controllerTypes() {
  static const std::vector<ControllerType> types = {
      {"paper",
       "the paper's law (eqs. 14-18): entering toward the predicted centre + pheromone exploration + avoidance",
       detail::paperGainSpecs()},
      {"shape_assembly",
       "Sun et al. 2023 shape assembly: entering to darker cells + exploration to free black cells + interaction, "
       "first-order lag",
       detail::shapeAssemblyGainSpecs()},
  };
  return types;
}

std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const ShapeLayers& layers,
                                           const AgentParams& agents) {
  const ControllerType* type = nullptr;
  std::string names;
  for (const ControllerType& t : controllerTypes()) {
    if (t.name == name) type = &t;
    names += (names.empty() ? "" : ", ") + t.name;
  }
  if (!type) throw std::invalid_argument("unknown controller '" + name + "' (valid: " + names + ")");
  Gains full;
  for (const GainSpec& g : type->gains) full[g.name] = g.default_value;
  for (const auto& [key, value] : gains) {
    if (!full.count(key)) {
      std::string valid;
      for (const GainSpec& g : type->gains) valid += (valid.empty() ? "" : ", ") + g.name;
      throw std::invalid_argument("unknown gain '" + key + "' for controller '" + name + "' (valid: " + valid + ")");
    }
    if (!std::isfinite(value))
      throw std::invalid_argument("gain '" + key + "' of controller '" + name + "' is not finite");
    full[key] = value;
  }
  detail::checkAgents(agents);
  if (layers.width() <= 0 || layers.blackCount() == 0)
    throw std::invalid_argument("controller '" + name + "': the shape layers are empty");
  if (type->name == "paper") return detail::makePaperController(full, layers, agents);
  return detail::makeShapeAssemblyController(full, layers, agents);
}

}  // namespace swarmform::formation
