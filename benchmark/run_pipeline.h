#pragma once
// The adapter from one finished simulator run to its runs.csv row, exposed so the success rule and
// the transit time can be tested against hand-made runs.
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"

namespace swarmform::collision {
class ObstacleWorld;
}
namespace swarmform::sim {
struct Scenario;
struct RunResult;
}  // namespace swarmform::sim

namespace swarmform::benchmark {

// Figures, success (plan solved, not cancelled, the entering / coverage thresholds reached by
// within_s, at most max_collisions collisions), transit (first recorded time the swarm centroid is
// within r_sense of the goal) and the progress samples of `rr`, run as `s` for the config entry `bs`.
// `world`: the run's obstacle world (null: path metrics build one from the scenario's obstacles).
void fillRow(const BenchScenario& bs, const sim::Scenario& s, const collision::ObstacleWorld* world,
             const sim::RunResult& rr, RunRow& row);
inline void fillRow(const BenchScenario& bs, const sim::Scenario& s, const sim::RunResult& rr, RunRow& row) {
  fillRow(bs, s, nullptr, rr, row);
}

}  // namespace swarmform::benchmark
