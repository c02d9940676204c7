#pragma once
// The planning problem a scenario poses: the one request `swarmform run`, `swarmform plan` and the
// benchmarks send to the planner, so a path planned alone is the path of the run.
#include <cstdint>

#include "planners/planner.h"
#include "core/rng.h"
#include "sim/scenario.h"

namespace swarmform::sim {

// start -> goal, the scenario's clearance (planClearance: default 2 r_avoid), its time
// budget, and the planner's seed stream of `seed` (normally the scenario's).
inline planners::PlanRequest planRequest(const Scenario& s, std::uint64_t seed) {
  planners::PlanRequest req;
  req.start = s.start;
  req.goal = s.goal;
  req.clearance = planClearance(s);
  req.time_budget_s = s.planner.time_budget_s;
  req.seed = core::streamSeed(seed, core::Stream::kPlanner);
  return req;
}

// The same problem of a 3D scenario (docs/3d.md): start and goal with their heights.
inline planners::PlanRequest3 planRequest3(const Scenario& s, std::uint64_t seed) {
  const planners::PlanRequest flat = planRequest(s, seed);
  planners::PlanRequest3 req;
  req.start = start3(s);
  req.goal = goal3(s);
  req.clearance = flat.clearance;
  req.time_budget_s = flat.time_budget_s;
  req.seed = flat.seed;
  return req;
}

}  // namespace swarmform::sim
