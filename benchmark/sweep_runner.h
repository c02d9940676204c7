#pragma once
// The benchmark sweep: runs = scenarios x planners x seeds in a fixed order (scenario-major, then
// planner, then seed), each run independent and seeded, executed on a pool of threads; rows are kept
// and written in run order, so the content and order of runs.csv do not depend on the job count.
// The rows' files are runs_csv.h, the stderr progress sweep_progress.h.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "benchmark/run_row.h"
#include "benchmark/runs_csv.h"
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_progress.h"
#include "benchmark/sweep_transport.h"

namespace swarmform::benchmark {

// ---- The sweep -----------------------------------------------------------------------------------------
struct RunSpec {
  std::size_t index = 0;
  std::size_t scenario = 0;  // into BenchConfig::scenarios
  std::size_t planner = 0;   // into BenchConfig::planners
  std::uint64_t seed = 0;
};
// Every run of the config, in run order.
std::vector<RunSpec> enumerateRuns(const BenchConfig& config);

// Fills the identification fields of a row (run, seed, scenario, planner, type, params, version).
RunRow blankRow(const BenchConfig& config, const RunSpec& spec);

// Runs one scenario x planner x seed through the whole pipeline (plan, then the swarm). `cancel` is
// raised by the sweep when the run passes the wall limit. May throw; the sweep records the error.
using RunExecutor = std::function<RunRow(const BenchConfig&, const RunSpec&, const std::atomic<bool>& cancel)>;
// The real pipeline (runScenario through the adapter in run_pipeline.cpp).
RunRow executePipelineRun(const BenchConfig& config, const RunSpec& spec, const std::atomic<bool>& cancel);
// The same, keeping the run's own outputs (summary.json, the CSVs, replay.html; no figures) in
// keep_root / keptRunFolder(...) (`bench --keep-runs`); an empty keep_root keeps nothing.
RunRow executeAndKeepRun(const BenchConfig& config, const RunSpec& spec, const std::atomic<bool>& cancel,
                         const std::string& keep_root);
// "runs/<scenario>/<planner id>/seed_<seed>" (names made file-safe), relative to the bench folder.
std::string keptRunFolder(const BenchConfig& config, const RunSpec& spec);
// Loads every scenario once with its overrides, so an invalid scenario stops the sweep before any
// run, and resolves each scenario's time_limit_s (0 -> the file's duration) and success.within_s
// (0 -> the time limit). Throws InputError.
void validateScenarios(BenchConfig& config);

struct SweepOptions {
  int jobs = 0;  // <= 0: all cores
  ShardSpec shard;
  // Keep rows already in out_dir/runs.csv: same scenario, planner id, type, parameters and seed.
  bool resume = false;
  std::string out_dir;  // runs.csv / progress.csv are (re)written here as rows complete, in run order
  ProgressMode progress = ProgressMode::kAuto;  // kAuto: bar on a terminal stderr, lines otherwise
  // A distributed sweep (sweep_transport.h), or nullptr for one process. On rank 0 `jobs` threads run
  // runs beside the coordinator; every worker rank runs its own `jobs` threads. Only rank 0 touches
  // out_dir and reports progress; a worker's result has only the counts.
  SweepTransport* transport = nullptr;
};

// What the coordinator's messages cost (rank 0 of a distributed sweep; zeros otherwise).
struct CoordinatorStats {
  int ranks = 1;
  std::size_t messages = 0;       // sent and received by rank 0
  std::size_t bytes = 0;          // payload bytes of those messages
  std::size_t remote_runs = 0;    // runs executed by worker ranks
  double handling_s = 0.0;        // rank 0's time in receiving, decoding and sending them
  double recording_s = 0.0;       // rank 0's time appending the workers' rows to the files (as for its own)
};

struct SweepResult {
  // The shard's rows in run order (resumed + executed), as read back from runs.csv and progress.csv.
  std::vector<RunRow> rows;
  std::size_t executed = 0;
  std::size_t skipped = 0;  // resumed
  std::size_t failed = 0;   // status error or timeout
  double wall_s = 0.0;
  CoordinatorStats coordinator;
};

// The rows `--resume` keeps from out_dir (none without a runs.csv): runs.csv and progress.csv read and
// validated in memory, a half-written last line (an interrupted append) left out. Writes nothing, so
// a resume refused here (InputError) leaves the folder byte-identical; runSweep calls it first.
std::vector<RunRow> readResumableRows(const std::string& out_dir);

// Creates out_dir (InputError when it cannot be created or written), then runs the sweep.
SweepResult runSweep(const BenchConfig& config, const SweepOptions& options, const RunExecutor& executor);

// Checks that `dir` exists or can be created and that a file can be written in it. Throws InputError.
void ensureWritableDir(const std::string& dir);

}  // namespace swarmform::benchmark
