#include "collision/geometry_registry.h"

#include <stdexcept>

#include "core/error.h"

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

void buildObstacles(EntryReader& entry, std::vector<Obstacle>& out) {
  const GeometryRegistry& registry = GeometryRegistry::instance();
  const GeometrySource& source = entry.source();
  const std::string label = source.name.empty() ? std::string("obstacle") : source.name;
  if (!entry.isMapping())
    throw InputError(source.file, entry.line(), label + " is not a mapping",
                     "a mapping with 'type': one of " + registry.typeList());
  if (!entry.has("type"))
    throw InputError(source.file, entry.line(), label + ": missing key 'type'", "one of " + registry.typeList());
  const std::optional<std::string> type = entry.scalar("type");
  if (!type)
    throw InputError(source.file, entry.line("type"), label + ": 'type' is not a string",
                     "one of " + registry.typeList());
  const GeometryInfo* info = registry.find(*type);
  if (!info)
    throw InputError(source.file, entry.line("type"), label + ": unknown obstacle type '" + *type + "'",
                     "one of " + registry.typeList());
  const std::size_t first = out.size();
  entry.setType(info->type);
  std::vector<std::string> keys;
  for (const core::ParamSpec& p : info->params) keys.push_back(p.name);
  entry.checkKeys(keys);
  info->build(entry, out);
  // Keys any obstacle may carry (issue 14): its motion and whether the planner knows it.
  Motion motion;
  if (const std::unique_ptr<EntryReader> m = entry.child("motion")) motion = parseMotion(*m);
  const bool known = entry.boolean("known", true);
  for (std::size_t i = first; i < out.size(); ++i) {
    if (out[i].type.empty()) out[i].type = info->type;
    if (out[i].name.empty()) out[i].name = label;
    out[i].motion = motion;
    out[i].known = known;
  }
}

}  // namespace swarmform::collision
