#pragma once
// What the figures and the replay draw of a dynamic run (docs/dynamic.md, "What the figures and the
// replay show"): where each moving, timed or unknown obstacle was at the recorded times, when an
// unknown one was discovered, and which plans the swarm adopted. Static obstacles are not listed (they
// are drawn as always).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "collision/motion.h"
#include "collision/obstacle.h"
#include "core/vec2.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::report {

// One obstacle of the scenario that moves, appears or disappears (motion.active()) or is unknown.
struct ObstacleTimeline {
  std::size_t obstacle = 0;  // index into scenario.obstacles
  bool moves = false;        // motion.moves(): its pose changes over time
  bool timed = false;        // motion.timed(): it appears or disappears
  bool known = true;
  core::Vec2 anchor;                   // what the motion turns and shifts it about (its box's centre)
  std::vector<collision::Pose> poses;  // one per time asked for
  std::optional<double> discovered_s;  // unknown obstacles: when an agent sensed it
  std::size_t discovered_by = 0;       // that agent
};

// The timelines of the run's special obstacles (in scenario order) at `times` (e.g. result.record_t).
// Empty for a run that is not dynamic.
std::vector<ObstacleTimeline> obstacleTimelines(const sim::Scenario& scenario, const sim::RunResult& result,
                                                const std::vector<double>& times);

// The obstacle's geometry at a pose: every circle, convex piece and outline ring turned by pose.theta
// about `anchor` and shifted by pose.offset (as the run's obstacle world places it).
collision::Obstacle posedObstacle(const collision::Obstacle& obstacle, core::Vec2 anchor, const collision::Pose& pose);
// Where the anchor is at a pose.
inline core::Vec2 posedAnchor(core::Vec2 anchor, const collision::Pose& pose) { return anchor + pose.offset; }

// The index of the last of `poses` that is present (nullopt: never present).
std::optional<std::size_t> lastPresent(const std::vector<collision::Pose>& poses);

// The adopted plans of a run, oldest first (a failed plan is not adopted). A static run: its one plan
// when it has a path.
std::vector<const sim::PlanRecord*> adoptedPlans(const sim::RunResult& result);
// The index into `plans` (times ascending) of the plan the swarm follows at time t: the last one with
// t_s <= t (nullopt when none has started yet or there is none).
std::optional<std::size_t> planAt(const std::vector<double>& plan_times, double t);

// Where agent `agent` was at time t, linearly between the recorded states around t (clamped to the
// first and last; the origin when nothing is recorded).
core::Vec2 agentPositionAt(const sim::RunResult& result, std::size_t agent, double t);

}  // namespace swarmform::report
