// Writing replay.html for the paper run (report/replay.h) against the run itself: the replay must add
// < 10% to a paper run's wall time (docs/replay.md, "Cost").
//   build/perf/replay_bench
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "report/replay.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace {

using namespace swarmform;

const std::string kPaper = SWARMFORM_SOURCE_DIR "/data/scenarios/paper.yaml";

void BM_PaperRun(benchmark::State& state) {
  const sim::RunSetup setup = sim::loadRunSetup(kPaper, {});
  for (auto _ : state) benchmark::DoNotOptimize(sim::runScenario(setup));
}
BENCHMARK(BM_PaperRun)->Unit(benchmark::kMillisecond);

void BM_PaperReplayWrite(benchmark::State& state) {
  const sim::RunSetup setup = sim::loadRunSetup(kPaper, {});
  const sim::RunResult result = sim::runScenario(setup);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "swarmform_replay_bench";
  std::filesystem::create_directories(dir);
  for (auto _ : state) report::writeReplay(dir.string(), setup.scenario, result);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_PaperReplayWrite)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
