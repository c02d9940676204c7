// Cost of the metrics computed every step (issue 6 target: <= 10% of a step at N = 10,000), on the
// scale_<N> scenarios after the warm-up: the step without metrics (Simulation::advance, which
// includes the neighbour index and the safety monitor), the shape metrics (Simulation::evaluate:
// coverage, entering, uniformity, polarisation, min separation) and each metric alone (coverage both
// incremental, as the run computes it, and from scratch).
// Compare BM_Evaluate with BM_Advance at the same N (the "metrics_share" of BM_Evaluate is its time
// over the step's, both measured in its own loop: one step, then the metrics of the new state).
//   build-perf/bench/metrics_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include "perf/scale_case.h"
#include "sim/metrics.h"

namespace {

using swarmform::perf::ScaleCase;
namespace sim = swarmform::sim;

ScaleCase& caseFor(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<ScaleCase>> cases;
  auto& c = cases[n];
  if (!c) c = swarmform::perf::makeScaleCase(n, 1, swarmform::perf::kWarmupSteps);
  return *c;
}

void BM_Advance(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  for (auto _ : state) c.sim->advance();
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
}

// Evaluate after each step, as the run does (the step itself is outside the timed region): the
// incremental coverage then sees one step's cell changes, not an unchanged state.
void BM_Evaluate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  double step_s = 0.0, eval_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto t0 = std::chrono::steady_clock::now();
    c.sim->advance();
    const auto t1 = std::chrono::steady_clock::now();
    state.ResumeTiming();
    benchmark::DoNotOptimize(c.sim->evaluate());
    const auto t2 = std::chrono::steady_clock::now();
    step_s += std::chrono::duration<double>(t1 - t0).count();
    eval_s += std::chrono::duration<double>(t2 - t1).count();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
  state.counters["metrics_share"] = eval_s / (eval_s + step_s);
}

// Coverage as the run computes it: incremental over the agents whose cell changed since the last
// call. The calls alternate between two consecutive states (before and after one step), so every
// call sees one step's worth of cell changes.
void BM_Coverage(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  sim::ShapeScorer scorer(c.sim->layers(), c.scenario.agents.r_avoid);
  const swarmform::formation::Pose pose = c.sim->formationPose();
  const std::vector<swarmform::core::Vec2> before = c.sim->positions();
  c.sim->advance();
  const std::vector<swarmform::core::Vec2> after = c.sim->positions();
  std::size_t changed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    changed += c.sim->layers().cellOf(pose, before[i]).col != c.sim->layers().cellOf(pose, after[i]).col ||
               c.sim->layers().cellOf(pose, before[i]).row != c.sim->layers().cellOf(pose, after[i]).row;
  }
  bool flip = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scorer.coverage(pose, flip ? after : before));
    flip = !flip;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
  state.counters["cells_changed_per_step"] = static_cast<double>(changed) / static_cast<double>(n);
}

// The same from scratch (a new scorer per call: every agent stamps its square).
void BM_CoverageFromScratch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  const swarmform::formation::Pose pose = c.sim->formationPose();
  for (auto _ : state) {
    sim::ShapeScorer scorer(c.sim->layers(), c.scenario.agents.r_avoid);
    benchmark::DoNotOptimize(scorer.coverage(pose, c.sim->positions()));
  }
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

// The uniformity Simulation::evaluate computes: from the safety monitor's nearest distances.
void BM_UniformityFused(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScaleCase& c = caseFor(n);
  std::vector<double> scratch;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        sim::uniformityFromNearest(c.sim->safety().nearestSquared(), c.scenario.agents.r_sense, scratch));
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
BENCHMARK(BM_Evaluate)->Apply(sizes)->Unit(benchmark::kMicrosecond)->Iterations(40);
BENCHMARK(BM_Coverage)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CoverageFromScratch)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Entering)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Uniformity)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UniformityFused)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Polarisation)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FormationPose)->Apply(sizes)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
