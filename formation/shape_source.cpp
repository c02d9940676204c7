#include "formation/shape_source.h"

#include <cmath>
#include <stdexcept>

#include "core/parse_number.h"

namespace swarmform::formation {

ShapeSourceRegistry& ShapeSourceRegistry::instance() {
  // Never destroyed: plugin builders live in libraries that may be unloaded at exit.
  static ShapeSourceRegistry* registry = new ShapeSourceRegistry;
  return *registry;
}

void ShapeSourceRegistry::add(ShapeSourceType type) {
  const std::string where = "shape source registry: '" + type.name + "': ";
  if (type.name.empty()) throw std::logic_error("shape source registry: empty name");
  if (find(type.name)) throw std::logic_error(where + "registered twice");
  if (!type.build) throw std::logic_error(where + "has no builder");
  for (const core::ParamSpec& p : type.params) {
    if (p.kind != core::ParamKind::kReal && p.kind != core::ParamKind::kInt)
      throw std::logic_error(where + "parameter '" + p.name + "' is not real or int");
    double v = 0.0;
    if (!p.default_value.empty() && (!core::parseFiniteNumber(p.default_value, v) || !core::inRange(p, v)))
      throw std::logic_error(where + "parameter '" + p.name + "' default '" + p.default_value +
                             "' is not a number in " + core::rangeText(p));
  }
  types_.push_back(std::move(type));
}

const ShapeSourceType* ShapeSourceRegistry::find(const std::string& name) const {
  for (const ShapeSourceType& t : types_)
    if (t.name == name) return &t;
  return nullptr;
}

std::string ShapeSourceRegistry::nameList() const {
  std::string names;
  for (const ShapeSourceType& t : types_) names += (names.empty() ? "" : ", ") + t.name;
  return names.empty() ? "none" : names;
}

ShapeParams ShapeSourceRegistry::validate(const std::string& name, const ShapeParams& values) const {
  const ShapeSourceType* type = find(name);
  if (!type) throw std::invalid_argument("unknown shape source '" + name + "' (valid: " + nameList() + ")");
  for (const auto& [key, value] : values) {
    bool declared = false;
    for (const core::ParamSpec& p : type->params) declared = declared || p.name == key;
    if (!declared) {
      std::string valid;
      for (const core::ParamSpec& p : type->params) valid += (valid.empty() ? "" : ", ") + p.name;
      throw std::invalid_argument("unknown parameter '" + key + "' for shape source '" + name +
                                  "' (valid: " + (valid.empty() ? "none" : valid) + ")");
    }
  }
  ShapeParams full;
  for (const core::ParamSpec& p : type->params) {
    const auto it = values.find(p.name);
    double v = 0.0;
    if (it == values.end()) {
      if (p.default_value.empty())
        throw std::invalid_argument("shape source '" + name + "': missing parameter '" + p.name + "'");
      core::parseFiniteNumber(p.default_value, v);  // checked by add()
    } else {
      v = it->second;
    }
    const std::string head = "shape source '" + name + "': parameter '" + p.name + "' = " + core::messageNumber(v);
    if (!std::isfinite(v)) throw std::invalid_argument(head + " is not finite");
    if (p.kind == core::ParamKind::kInt && v != std::floor(v)) throw std::invalid_argument(head + " is not an integer");
    if (!core::inRange(p, v)) throw std::invalid_argument(head + " is out of range " + core::rangeText(p));
    full[p.name] = v;
  }
  return full;
}

ShapeRaster ShapeSourceRegistry::create(const std::string& name, const ShapeParams& values) const {
  const ShapeParams full = validate(name, values);
  ShapeRaster raster = find(name)->build(full);
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.black.size() != static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height))
    throw std::invalid_argument("shape source '" + name + "' made a raster whose size does not match its cells");
  if (raster.blackCount() == 0) throw std::invalid_argument("shape source '" + name + "' made a shape with no black cell");
  return raster;
}

}  // namespace swarmform::formation
