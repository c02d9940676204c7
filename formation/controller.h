#pragma once
// The formation controllers. A controller is a pure function of one snapshot of the swarm (the
// two-phase step: every command from the same snapshot, then the simulator integrates), so it can
// run on disjoint agent ranges in parallel with identical results.
#include <cstddef>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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
  // Per agent: the agent's estimate of the shape layer's pose (where the layer is for that agent).
  std::span<const Pose> layer_pose;
  // Per agent: the agent's estimate of the reference velocity (cdot_i of the shape-assembly law).
  std::span<const Vec2> reference_velocity;
  const Neighbours* sensed = nullptr;               // within r_sense
  const collision::ObstacleWorld* world = nullptr;  // may be null (no obstacles)
};

// Gains by name (e.g. "c1", "lambda"); each controller declares its own with defaults.
using Gains = std::map<std::string, double>;

struct GainSpec {
  std::string name;
  double default_value = 0.0;
  std::string description;  // one line: what it does and the trade-off
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string_view name() const = 0;
  // Phase 1: new velocity of agents [begin, end) from `view` (already saturated at v_max),
  // written to out[i]. Reads only `view` and the controller's immutable configuration.
  virtual void computeCommands(const SwarmView& view, std::size_t begin, std::size_t end,
                               std::span<Vec2> out) const = 0;
};

struct ControllerType {
  std::string name;         // "paper" (default), "shape_assembly"
  std::string description;  // one line
  std::vector<GainSpec> gains;
};

// The selectable controllers, their gains and defaults.
const std::vector<ControllerType>& controllerTypes();
// Throws std::invalid_argument (one line listing valid names / gains) on an unknown name or gain.
std::unique_ptr<Controller> makeController(const std::string& name, const Gains& gains, const ShapeLayers& layers,
                                           const AgentParams& agents);

// Speed saturation: v scaled down to |v| = v_max when faster.
inline Vec2 saturate(Vec2 v, double v_max) {
  const double n2 = v.squaredNorm();
  return n2 > v_max * v_max ? v * (v_max / std::sqrt(n2)) : v;
}

}  // namespace swarmform::formation
