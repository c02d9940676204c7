#pragma once
// The formation controllers. A controller is a pure function of one snapshot of the swarm (the
// two-phase step: every command from the same snapshot, then the simulator integrates), so it can
// run on disjoint agent ranges in parallel with identical results.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/param_spec.h"
#include "core/vec2.h"
#include "formation/neighbours.h"
#include "formation/shape_layers.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::formation {

// Physical constants of the agents (SI).
struct AgentParams {
  double body_radius = 0.2;  // r_a: bodies overlap when centres are closer than 2 r_a
  double r_avoid = 1.5;      // collision-avoidance radius (eq. 17)
  double r_sense = 2.5;      // sensing / communication radius (the graph of eqs. 4-13)
  double v_max = 5.0;        // speed saturation
  double dt = 0.01;          // control period
};

// One snapshot of the swarm, read-only during the compute phase. Spans index agents 0..N-1.
struct SwarmView {
  std::span<const Vec2> position;
  std::span<const Vec2> velocity;
  // Per agent: the predicted future formation centre P_c,i(k+m) of eq. 14 (the carrot on the path
  // m steps ahead of the agent's negotiated reference estimate).
  std::span<const Vec2> target;
  // Per agent: the path point m steps ahead of the agent's *own* nearest path point (pure pursuit of the
  // path from where the agent is); filled only for a controller whose usesPathTarget() is true.
  std::span<const Vec2> path_target;
  // Per agent: the agent's estimate of the shape layer's pose (where the layer is for that agent).
  std::span<const Pose> layer_pose;
  // Per agent: the agent's estimate of the reference velocity (cdot_i of the shape-assembly law).
  std::span<const Vec2> reference_velocity;
  const Neighbours* sensed = nullptr;               // within r_sense
  const collision::ObstacleWorld* world = nullptr;  // may be null (no obstacles)
  // Optional, per agent (empty: none): the agent senses the obstacles as if it stood at
  // position[i] + obstacle_shift[i], every point moved back by the shift (a sensing error of the
  // obstacle points relative to the agent; docs/uncertainty.md).
  std::span<const Vec2> obstacle_shift;
  // Optional, per agent (empty: none): a unit direction toward the goal around the obstacles the
  // swarm's map knows (zero where there is none; issue 29). The guided controller follows it where
  // its pull runs into an obstacle in range, and in the gray band wherever `guide_blocked` is set.
  std::span<const Vec2> guide;
  // Optional, per agent (empty: none; else the size of `guide`): 1 where the straight way from the
  // agent to the goal crosses an obstacle on the swarm's map.
  std::span<const std::uint8_t> guide_blocked;
};

// Gains by name (e.g. "c1", "lambda"); each controller declares its own (core::ParamSpec, kind
// kReal, with a default, an inclusive range and a unit).
using Gains = std::map<std::string, double>;

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view name() const = 0;
  // True when computeCommands reads SwarmView::path_target (the simulator computes it only then).
  virtual bool usesPathTarget() const { return false; }
  // Phase 1: new velocity of agents [begin, end) from `view` (already saturated at v_max),
  // written to out[i]. Reads only `view` and the controller's immutable configuration.
  virtual void computeCommands(const SwarmView& view, std::size_t begin, std::size_t end,
                               std::span<Vec2> out) const = 0;
};

// Builds a controller from the full gain set (every declared gain present and in range).
using ControllerFactory = std::function<std::unique_ptr<Controller>(const Gains& gains, const ShapeLayers& layers,
                                                                    const AgentParams& agents)>;

struct ControllerType {
  std::string name;         // the `controller: name:` of a scenario and --controller
  std::string description;  // one line
  std::vector<core::ParamSpec> params;  // the gains
  ControllerFactory factory;
  // The shape-layer placement `shape.placement: auto` resolves to with this controller: "goal" (the
  // layer waits at the goal) or "travel" (the layer rides on the reference from the start).
  std::string placement = "goal";
};

// Name -> controller type, like the planner and geometry registries. A new controller is one file
// defining `register<Name>Controller(ControllerRegistry&)` plus one line in builtin_controllers.cpp.
class ControllerRegistry {
 public:
  // The process-wide registry, holding the built-in controllers after first use.
  static ControllerRegistry& instance();

  // Throws std::logic_error on an empty or duplicate name, a missing factory, a gain that is not kReal
  // or whose default is not a number in its range, or an unknown placement.
  void add(ControllerType type);
  // nullptr when unknown.
  const ControllerType* find(const std::string& name) const;
  // In registration order; the first one is the default.
  const std::vector<ControllerType>& all() const { return types_; }
  const std::string& defaultName() const;
  // "paper, shape_assembly" (registration order) for error messages.
  std::string nameList(const char* separator = ", ") const;

  // The full gain set: defaults filled in, `gains` checked. Throws std::invalid_argument with one
  // line: unknown controller (listing the valid names), unknown gain (listing the declared ones), a
  // value that is not finite or outside the gain's range (naming the gain and the range).
  Gains validate(const std::string& name, const Gains& gains) const;
  // validate(), agent and layer checks, then the factory.
  std::unique_ptr<Controller> create(const std::string& name, const Gains& gains, const ShapeLayers& layers,
                                     const AgentParams& agents) const;

 private:
  std::vector<ControllerType> types_;
};

// Registers the built-in controllers (builtin_controllers.cpp). Called by instance().
void registerBuiltinControllers(ControllerRegistry& registry);

// Shorthands for ControllerRegistry::instance().all() / .create().
const std::vector<ControllerType>& controllerTypes();
std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const ShapeLayers& layers,
                                           const AgentParams& agents);
// The default controller's name (the first registered).
const std::string& defaultControllerName();

// Speed saturation: v scaled down to |v| = v_max when faster.
inline Vec2 saturate(Vec2 v, double v_max) {
  const double n2 = v.squaredNorm();
  return n2 > v_max * v_max ? v * (v_max / std::sqrt(n2)) : v;
}

}  // namespace swarmform::formation
