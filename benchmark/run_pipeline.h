#pragma once
// The adapter from one finished simulator run to its runs.csv row, exposed so the success rule and
// the transit time can be tested against hand-made runs.
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"

namespace swarmform::sim {
struct Scenario;
struct RunResult;
}  // namespace swarmform::sim

namespace swarmform::benchmark {

// Figures, success (plan solved, not cancelled, the entering / coverage thresholds reached by
// within_s, at most max_collisions collisions), transit (first recorded time the swarm centroid is
// within r_sense of the goal) and the progress samples of `rr`, run as `s` for the config entry `bs`.
void fillRow(const BenchScenario& bs, const sim::Scenario& s, const sim::RunResult& rr, RunRow& row);

}  // namespace swarmform::benchmark
