// Cost of the metrics computed every step (issue 6 target: <= 10% of a step at N = 10,000), on the
// scale_<N> scenarios after the warm-up: the step without metrics (Simulation::advance, which
// includes the neighbour index and the safety monitor), the shape metrics (Simulation::evaluate:
// coverage, entering, uniformity, polarisation, min separation) and each metric alone.
// Compare BM_Evaluate with BM_Advance at the same N (the "metrics_share" of BM_Evaluate is its time
// over the step's, measured here on the same state).
//   build-perf/bench/metrics_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "bench/scale_case.h"
#include "sim/metrics.h"

namespace {

using swarmform::bench::ScaleCase;
namespace sim = swarmform::sim;

ScaleCase& caseFor(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<ScaleCase>> cases;
  auto& c = cases[n];
  if (!c) c = swarmform::bench::makeScaleCase(n, 1, swarmform::bench::kWarmupSteps);
  return *c;
}

void BM_Advance(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  for (auto _ : state) c.sim->advance();
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void BM_Evaluate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  // The step's own time on this state, for the share (a few steps, outside the timed loop).
  const auto t0 = std::chrono::steady_clock::now();
  constexpr int kSteps = 5;
  for (int k = 0; k < kSteps; ++k) c.sim->advance();
  const double step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kSteps;
  const auto t1 = std::chrono::steady_clock::now();
  std::size_t iters = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.sim->evaluate());
    ++iters;
  }
  const double eval_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() /
                        static_cast<double>(iters ? iters : 1);
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
  state.counters["metrics_share"] = eval_s / (eval_s + step_s);
}

void BM_Coverage(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  sim::ShapeScorer scorer(c.sim->layers(), c.scenario.agents.r_avoid);
  const swarmform::formation::Pose pose = c.sim->formationPose();
  for (auto _ : state) benchmark::DoNotOptimize(scorer.coverage(pose, c.sim->positions()));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void BM_Entering(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  sim::ShapeScorer scorer(c.sim->layers(), c.scenario.agents.r_avoid);
  const swarmform::formation::Pose pose = c.sim->formationPose();
  for (auto _ : state) benchmark::DoNotOptimize(scorer.entering(pose, c.sim->positions()));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void BM_Uniformity(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  for (auto _ : state)
    benchmark::DoNotOptimize(sim::uniformity(c.sim->positions(), c.sim->neighbours(), c.scenario.agents.r_sense));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void BM_Polarisation(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  for (auto _ : state) benchmark::DoNotOptimize(sim::polarisation(c.sim->velocities()));
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void BM_FormationPose(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  for (auto _ : state) benchmark::DoNotOptimize(c.sim->formationPose());
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {3000L, 10000L, 100000L}) b->Arg(n);
  b->ArgName("N");
}
BENCHMARK(BM_Advance)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Evaluate)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Coverage)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Entering)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Uniformity)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Polarisation)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FormationPose)->Apply(sizes)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
