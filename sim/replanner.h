#pragma once
// Replanning during a run (docs/dynamic.md): the swarm's map (the known obstacles plus those an agent
// has sensed), the triggers (the look-ahead becomes blocked, the swarm stalls, a period) and a record
// of every plan with its time and trigger. The run (sim/simulation.cpp) calls update() after each step
// and switches the swarm to the path it returns.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "planners/planner.h"
#include "sim/reference.h"
#include "sim/replan_spec.h"
#include "sim/uncertainty.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::sim {

struct Scenario;

// One plan of a run: the one at t = 0 ("initial") and every replan ("blocked", "predicted", "stall",
// "period").
struct PlanRecord {
  double t_s = 0.0;
  std::string trigger;
  Vec2 start;  // where the plan starts: the scenario's start, then the negotiated formation reference
  planners::PlanResult result;
  bool adopted = false;  // the swarm switched to it (solved with a path)
};

// An unknown obstacle (`known: false`) entering the swarm's map.
struct Discovery {
  double t_s = 0.0;
  std::size_t obstacle = 0;
  std::size_t agent = 0;  // the first agent that sensed it
};

// What a check reads of the swarm.
struct SwarmSnapshot {
  double t = 0.0;
  std::span<const Vec2> positions;
  std::span<const FaultKind> health;  // empty: every agent healthy
  Vec2 reference;                     // the negotiated formation reference (mean healthy estimate)
  double reference_arc = 0.0;         // the true reference's arc length on `path`
  const PathReference* path = nullptr;
  // The swarm has formed (its reference at the path's end and the entering rate at the success
  // threshold): the period trigger no longer fires.
  bool formed = false;
};

// The centroid of the healthy agents (all agents when `health` is empty; zero when none is healthy).
Vec2 healthyCentroid(std::span<const Vec2> positions, std::span<const FaultKind> health);

// The swarm's map at t = 0 (into an empty `out`): every obstacle of the scenario, those with
// `known: false` hidden. `swarmform plan` and the run's first plan both plan on it.
void buildSwarmMap(const Scenario& scenario, collision::ObstacleWorld& out);
bool hasUnknownObstacles(const Scenario& scenario);

class Replanner {
 public:
  // `map` holds the scenario's obstacles (the same indices as `truth`); the replanner hides those with
  // `known: false` until an agent senses one in `truth`, and moves `map` to each check's time.
  // `planner` plans on `map`; `request` is the run's request (clearance, budget, seed, goal).
  // Everything must outlive the replanner.
  Replanner(const Scenario& scenario, collision::ObstacleWorld& map, const collision::ObstacleWorld& truth,
            planners::Planner& planner, planners::PlanRequest request);

  // The plan at t = 0 from the scenario's start, on the map (unknown obstacles hidden).
  const PlanRecord& planInitial();
  // One step of the run at time state.t: discovery, then (every check period, when replanning is on)
  // the triggers. A new path when the swarm should switch to it.
  std::optional<std::vector<Vec2>> update(const SwarmSnapshot& state);

  const std::vector<PlanRecord>& plans() const { return plans_; }
  const std::vector<Discovery>& discoveries() const { return discoveries_; }
  std::size_t replans() const { return plans_.empty() ? 0 : plans_.size() - 1; }
  double planningTime() const;  // s, wall time of every plan (initial included)

 private:
  void discover(const SwarmSnapshot& state);
  // The first trigger that fires at this check ("" for none), and for "predicted" the time whose map
  // blocks the path.
  std::string trigger(const SwarmSnapshot& state, double& plan_time);
  bool windowBlocked(const SwarmSnapshot& state, double swarm_arc) const;
  // `inside`: the start lies inside an obstacle of the map.
  std::vector<Vec2> startCandidates(Vec2 start, bool& inside) const;
  PlanRecord plan(const SwarmSnapshot& state, const std::string& trigger, double map_time, double swarm_arc);

  ReplanSpec spec_;
  double body_radius_, sense_range_;
  collision::ObstacleWorld& map_;
  const collision::ObstacleWorld& truth_;
  planners::Planner& planner_;
  planners::PlanRequest request_;
  std::vector<std::uint8_t> unknown_;  // per obstacle: hidden from the map until sensed
  std::size_t undiscovered_ = 0;
  std::vector<PlanRecord> plans_;
  std::vector<Discovery> discoveries_;
  double next_check_ = 0.0, last_attempt_ = -1e300, last_adopted_ = 0.0;
  bool was_blocked_ = false;
  std::vector<std::pair<double, double>> progress_;  // (t, swarm arc) since the last adopted plan
};

}  // namespace swarmform::sim
