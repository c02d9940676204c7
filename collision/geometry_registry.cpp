#include "collision/geometry_registry.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "collision/builder_util.h"
#include "core/error.h"
#include "core/yaml_errors.h"

namespace swarmform::collision {

using core::InputError;

GeometryRegistry& GeometryRegistry::instance() {
  // Function-local static: initialised once, thread-safe, filled before first use.
  static GeometryRegistry registry = [] {
    GeometryRegistry r;
    registerBuiltinGeometries(r);
    return r;
  }();
  return registry;
}

void GeometryRegistry::add(GeometryInfo info) {
  if (info.type.empty()) throw std::logic_error("geometry type name is empty");
  if (!info.build) throw std::logic_error("geometry '" + info.type + "' has no builder");
  const std::string type = info.type;
  if (!entries_.emplace(type, std::move(info)).second)
    throw std::logic_error("geometry type '" + type + "' registered twice");
}

const GeometryInfo* GeometryRegistry::find(const std::string& type) const {
  const auto it = entries_.find(type);
  return it == entries_.end() ? nullptr : &it->second;
}

std::string GeometryRegistry::typeList() const {
  std::string s;
  for (const auto& [type, info] : entries_) s += (s.empty() ? "" : ", ") + type;
  return s;
}

void buildObstacles(const YAML::Node& node, const GeometrySource& source, std::vector<Obstacle>& out) {
  const GeometryRegistry& registry = GeometryRegistry::instance();
  const std::string label = source.name.empty() ? std::string("obstacle") : source.name;
  if (!node.IsMap())
    throw InputError(source.file, build::lineOf(node), label + " is not a mapping",
                     "a mapping with 'type': one of " + registry.typeList());
  const YAML::Node type = node["type"];
  if (!type)
    throw InputError(source.file, build::lineOf(node), label + ": missing key 'type'", "one of " + registry.typeList());
  if (!type.IsScalar())
    throw InputError(source.file, build::lineOf(type), label + ": 'type' is not a string",
                     "one of " + registry.typeList());
  const GeometryInfo* info = registry.find(type.Scalar());
  if (!info)
    throw InputError(source.file, build::lineOf(type), label + ": unknown obstacle type '" + type.Scalar() + "'",
                     "one of " + registry.typeList());
  const std::size_t first = out.size();
  {
    const build::TypeScope scope(info->type);
    core::guardYaml(source.file, [&] { info->build(node, source, out); });
  }
  for (std::size_t i = first; i < out.size(); ++i) {
    if (out[i].type.empty()) out[i].type = info->type;
    if (out[i].name.empty()) out[i].name = label;
  }
}

}  // namespace swarmform::collision
