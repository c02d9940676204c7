#pragma once
// Name -> factory registry of global planners (docs/architecture.md), with metadata as data:
// type id, one-line description, capabilities, declared parameters with defaults and ranges.
// Instances (id -> type + parameter values) are separate from types, so one type can run twice
// with different parameters in one benchmark.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/param_spec.h"
#include "planners/planner.h"

namespace swarmform::planners {

// The one parameter description (core/param_spec.h); `name` is the OMPL name for OMPL planners,
// e.g. "range", "goal_bias". Planners use the kinds kReal, kInt, kBool and kEnum.
using ParamKind = core::ParamKind;
using ParamSpec = core::ParamSpec;

struct Capabilities {
  bool optimizing = false;     // improves path cost with more time
  bool anytime = false;        // can return a valid path early and keep improving
  bool deterministic = false;  // result independent of the seed
  // The dimensions it plans in (docs/3d.md): a planner without plans_3d is refused on a 3D scenario
  // with one line. Every planner plans in 2D.
  bool plans_3d = false;
};

// Parameter values by name, as text (from YAML or --set). Validated against the specs on creation.
using ParamValues = std::map<std::string, std::string>;

// Validated parameters handed to a factory: every declared parameter present (default filled in).
class Params {
 public:
  Params() = default;
  explicit Params(ParamValues values) : values_(std::move(values)) {}
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const ParamValues& values() const { return values_; }

 private:
  ParamValues values_;
};

using PlannerFactory = std::function<std::unique_ptr<Planner>(const PlanningSpace& space, const Params& params)>;

struct PlannerType {
  std::string type;         // e.g. "grid_astar", "ompl_rrtstar"
  std::string description;  // one line
  Capabilities capabilities;
  std::vector<ParamSpec> params;
  PlannerFactory factory;
};

// A named, configured instance: `rrt_fast: {type: ompl_rrtstar, range: 5}`.
struct PlannerInstance {
  std::string id;
  std::string type;
  ParamValues params;  // only the ones given; defaults come from the type
};

class PlannerRegistry {
 public:
  // The process-wide registry, holding the built-in planners (and any plugin's) after first use.
  static PlannerRegistry& instance();

  // Throws std::logic_error on a duplicate type id.
  void add(PlannerType type);
  const PlannerType* find(const std::string& type) const;
  const std::map<std::string, PlannerType>& all() const { return types_; }
  std::vector<std::string> typeIds() const;

  // Checks every value against the type's ParamSpec and fills defaults.
  // Throws std::invalid_argument with a one-line message: unknown type (listing the valid ones),
  // unknown parameter (listing the declared ones), wrong kind, out of range.
  Params validate(const std::string& type, const ParamValues& values) const;

  // validate() then the factory.
  std::unique_ptr<Planner> create(const std::string& type, const ParamValues& values, const PlanningSpace& space) const;

 private:
  std::map<std::string, PlannerType> types_;
};

// Registers the core's planners (grid_astar, straight). Called by instance(). Planner libraries above
// the core (planners/ompl/) are registered by the executable that links them.
void registerBuiltinPlanners(PlannerRegistry& registry);

// Run-time plugins: loads a shared library and calls its entry point
//   extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry* registry);
// (returns 0 on success). Throws core::InputError (a std::runtime_error) with a one-line message
// "plugin <path>: ..." on failure (cannot open, missing entry point, entry point failed, duplicate type).
void loadPlannerPlugin(const std::string& path, PlannerRegistry& registry);

}  // namespace swarmform::planners

// The entry point a plugin defines (see examples/).
#define SWARMFORM_PLUGIN_ENTRY_POINT "swarmform_register_planners"
