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

}  // namespace swarmform::sim
