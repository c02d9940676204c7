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

std::string GeometryRegistry::typeList() const {
  std::string s;
  for (const auto& [type, info] : entries_) s += (s.empty() ? "" : ", ") + type;
  return s;
}

namespace {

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
  validateEntry(entry, *info);  // kinds, ranges and required keys: the builder reads only valid values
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
