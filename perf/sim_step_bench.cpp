// The simulation step with the full default controller (guided; BM_StepLiteral: the literal paper
// law on the same agents) on the snowflake, at N = 30 (the
// paper scenario) and the scale_<N> scenarios (raster scaled so black cells per agent stay as in the
// paper scenario): neighbour index, negotiation, carrots, entering, exploration over the window,
// avoidance against agents and obstacles, safety filter, integration, safety monitor and the shape
// metrics every step (as runScenario does). items_per_second = agent-steps per second.
//   build-perf/bench/sim_step_bench --benchmark_counters_tabular=true
//   build-perf/bench/sim_step_bench --benchmark_filter='BM_Step/100000'
// Arguments: N, threads. Also BM_PaperRun: the whole paper scenario (plan + 2000 steps, no file output).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include "perf/scale_case.h"

namespace {

using swarmform::perf::ScaleCase;

// One warmed-up simulation per (N, threads), built on first use and kept (the state keeps evolving
// across repetitions, which is what a long run does).
// `controller` empty: the scenario's own, the default law.
ScaleCase& caseFor(std::size_t n, int threads, const std::string& controller) {
  static std::map<std::tuple<std::size_t, int, std::string>, std::unique_ptr<ScaleCase>> cases;
  auto& c = cases[{n, threads, controller}];
  if (!c) c = swarmform::perf::makeScaleCase(n, threads, swarmform::perf::kWarmupSteps, controller);
  return *c;
}

void stepWith(benchmark::State& state, const std::string& controller) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  ScaleCase* c = nullptr;
  try {
    c = &caseFor(n, threads, controller);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  for (auto _ : state) {
    c->step();
    benchmark::DoNotOptimize(c->last);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(n));
  state.counters["ns_per_agent_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  const auto& nb = c->sim->neighbours();
  state.counters["mean_degree"] = static_cast<double>(nb.index.size()) / static_cast<double>(n);
  state.counters["entering"] = c->last.entering;
}

void BM_Step(benchmark::State& state) { stepWith(state, {}); }
void BM_StepLiteral(benchmark::State& state) { stepWith(state, "paper"); }

void stepArgs(benchmark::internal::Benchmark* b) {
  for (long n : {30L, 300L, 3000L, 10000L, 30000L, 100000L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"N", "threads"});
}
BENCHMARK(BM_Step)->Apply(stepArgs)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_StepLiteral)->Apply(stepArgs)->Unit(benchmark::kMicrosecond)->MinTime(0.5);

// The paper scenario end to end as `swarmform run` computes it (load excluded, outputs excluded):
// world, A*, placement, 2000 steps with metrics every step, recording every 10th step.
void BM_PaperRun(benchmark::State& state) {
  const swarmform::sim::Scenario s = swarmform::sim::loadScenario(swarmform::perf::scaleScenarioPath(30));
  swarmform::sim::RunOptions opt;
  opt.threads = static_cast<int>(state.range(0));
  double sim_s = 0.0;
  for (auto _ : state) {
    const swarmform::sim::RunResult r = swarmform::sim::runScenario(s, opt);
    sim_s += r.summary.sim_time_s;
    benchmark::DoNotOptimize(r.final_positions.data());
  }
  state.counters["sim_only_ms"] = 1e3 * sim_s / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PaperRun)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
