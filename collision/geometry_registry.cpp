#include "collision/geometry_registry.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "core/param_spec.h"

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

std::string GeometryRegistry::typeList(int dimensions) const {
  std::string s;
  for (const auto& [type, info] : entries_)
    if (dimensions == 3 || info.dimensions == GeometryDimensions::kPlanar) s += (s.empty() ? "" : ", ") + type;
  return s;
}

const char* dimensionsLabel(GeometryDimensions d) {
  return d == GeometryDimensions::kSolid ? "3D" : "2D, 3D extruded";
}

namespace {

std::string typesOf(const GeometryRegistry& registry, GeometryDimensions d) {
  std::string s;
  for (const auto& [type, info] : registry.all())
    if (info.dimensions == d) s += (s.empty() ? "" : ", ") + type;
  return s;
}

// "radius -1 is negative" (expected a number >= 0) for the common one-sided ranges, "... is out of
// range [a, b]" otherwise.
[[noreturn]] void failRange(const EntryReader& entry, const core::ParamSpec& p, double v) {
  const std::string as_written = p.name + " " + entry.scalar(p.name).value_or(core::messageNumber(v));
  const bool open_top = p.max == std::numeric_limits<double>::infinity();
  if (open_top && p.min == 0.0 && !p.min_exclusive) entry.fail(p.name, as_written + " is negative", "a number >= 0");
  if (open_top)
    entry.fail(p.name, as_written + " is " + (p.min_exclusive ? "<= " : "< ") + core::messageNumber(p.min),
               std::string("a number ") + (p.min_exclusive ? "> " : ">= ") + core::messageNumber(p.min));
  entry.fail(p.name, as_written + " is out of range " + core::rangeText(p), "a number in " + core::rangeText(p));
}

}  // namespace

void validateEntry(const EntryReader& entry, const GeometryInfo& info) {
  using core::ParamKind;
  for (const core::ParamSpec& p : info.params) {
    const bool given = entry.has(p.name);
    if (!given && !p.default_value.empty()) continue;  // the builder's default applies
    // An absent required key: the getter of its kind reports "missing key" as every builder would.
    switch (p.kind) {
      case ParamKind::kReal:
      case ParamKind::kInt: {
        const double v = entry.number(p.name);
        if (p.kind == ParamKind::kInt && v != std::floor(v))
          entry.fail(p.name, p.name + " " + entry.scalar(p.name).value_or("") + " is not an integer", "an integer");
        if (!core::inRange(p, v)) failRange(entry, p, v);
        break;
      }
      case ParamKind::kBool:
        if (!given) entry.fail("", "missing key '" + p.name + "'", p.name + ": true or false");
        entry.boolean(p.name, false);
        break;
      case ParamKind::kEnum: {
        const std::string value = entry.text(p.name);
        bool known = false;
        for (const std::string& c : p.choices) known = known || c == value;
        if (!known) {
          std::string choices;
          for (const std::string& c : p.choices) choices += (choices.empty() ? "" : ", ") + c;
          entry.fail(p.name, p.name + " '" + value + "' is not a choice", "one of " + choices);
        }
        break;
      }
      case ParamKind::kPoint:
        entry.point(p.name);
        break;
      case ParamKind::kPoints:
        entry.points(p.name);
        break;
      case ParamKind::kText:
        entry.text(p.name);
        break;
      case ParamKind::kList:  // its shape is the builder's to check (the description says which)
        if (!given) entry.fail("", "missing key '" + p.name + "'", p.name + ": " + p.description);
        break;
    }
  }
}

void buildObstacles(EntryReader& entry, std::vector<Obstacle>& out) {
  const GeometryRegistry& registry = GeometryRegistry::instance();
  const GeometrySource& source = entry.source();
  const std::string label = source.name.empty() ? std::string("obstacle") : source.name;
  if (!entry.isMapping())
    throw InputError(source.file, entry.line(), label + " is not a mapping",
                     "a mapping with 'type': one of " + registry.typeList(source.dimensions));
  if (!entry.has("type"))
    throw InputError(source.file, entry.line(), label + ": missing key 'type'", "one of " + registry.typeList(source.dimensions));
  const std::optional<std::string> type = entry.scalar("type");
  if (!type)
    throw InputError(source.file, entry.line("type"), label + ": 'type' is not a string",
                     "one of " + registry.typeList(source.dimensions));
  const GeometryInfo* info = registry.find(*type);
  if (!info)
    throw InputError(source.file, entry.line("type"), label + ": unknown obstacle type '" + *type + "'",
                     "one of " + registry.typeList(source.dimensions));
  const std::size_t first = out.size();
  entry.setType(info->type);
  const bool solid = info->dimensions == GeometryDimensions::kSolid;
  const bool three_d = source.dimensions == 3;
  if (solid && !three_d)
    entry.fail("type", "'" + info->type + "' is a 3D geometry, the scenario is 2D (map.bounds has 4 numbers)",
               "a 2D geometry (" + typesOf(registry, GeometryDimensions::kPlanar) +
                   "), or map.bounds with 6 numbers for a 3D scenario");
  if (entry.has("heights") && !(three_d && !solid))
    entry.fail("heights",
               three_d ? "'heights' extrudes a 2D geometry; '" + info->type + "' is 3D already"
                       : std::string("'heights' is for 3D scenarios (map.bounds has 4 numbers)"),
               three_d ? "no 'heights' on a 3D geometry" : "no 'heights' in a 2D scenario");
  std::vector<std::string> keys;
  for (const core::ParamSpec& p : info->params) keys.push_back(p.name);
  if (three_d && !solid) keys.push_back("heights");
  entry.checkKeys(keys);
  if (three_d && (entry.has("motion") || entry.has("known")))
    entry.fail(entry.has("motion") ? "motion" : "known",
               "moving and unknown obstacles are 2D only for now (the scenario is 3D)",
               "static, known obstacles in a 3D scenario");
  validateEntry(entry, *info);  // kinds, ranges and required keys: the builder reads only valid values
  info->build(entry, out);
  // A 2D geometry in a 3D scenario: its pieces extruded between the heights (default: the map's).
  double z0 = source.min_z, z1 = source.max_z;
  if (three_d && !solid && entry.has("heights")) {
    if (entry.listSize("heights") != 2) entry.fail("heights", "heights is not a list of 2 numbers", "[z_min, z_max] in metres");
    z0 = entry.numberAt("heights", 0, "heights[0]");
    z1 = entry.numberAt("heights", 1, "heights[1]");
    if (!(z1 > z0)) entry.fail("heights", "heights is empty", "[z_min, z_max] with z_min < z_max");
  }
  if (three_d && !solid)
    for (std::size_t i = first; i < out.size(); ++i) {
      out[i].z_min = z0;
      out[i].z_max = z1;
    }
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
