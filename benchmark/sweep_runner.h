#pragma once
// The benchmark sweep: runs = scenarios x planners x seeds in a fixed order (scenario-major, then
// planner, then seed), each run independent and seeded, executed on a pool of threads; rows are kept
// and written in run order, so the content and order of runs.csv do not depend on the job count.
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "benchmark/sweep_config.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::benchmark {

// ---- Per-run figures ---------------------------------------------------------------------------------
enum Figure : std::size_t {
  kPlanTime,         // plan_time_s: wall time in plan() (wall clock)
  kPathLength,       // path_length_m
  kClearance,        // path_clearance_m: minimum distance from the path to any obstacle
  kWaypoints,        // waypoints: number of path vertices
  kSmoothness,       // smoothness_rad: sum of absolute turning angles at interior vertices
  kTEnter95,         // t_enter95_s: first simulated time entering >= 0.95 (NaN: never)
  kTCover95,         // t_cover95_s: first simulated time coverage >= 0.95 (NaN: never)
  kFinalCoverage,    // final_coverage
  kFinalEntering,    // final_entering
  kFinalUniformity,  // final_uniformity (lower is better)
  kCollisions,       // collisions
  kMinSeparation,    // min_separation_m: minimum agent-agent distance
  kTransit,          // transit_s: simulated time the formation reference took along the path
  kSimWall,          // sim_wall_s: wall time of the whole run (wall clock)
  kFigureCount
};

struct FigureInfo {
  const char* column;     // runs.csv column
  const char* label;      // table header / plot axis label
  bool higher_is_better;  // for marking the best value
  bool wall_clock;        // a measured wall time: differs between otherwise identical runs
  bool integer;           // printed without decimals
};
const std::array<FigureInfo, kFigureCount>& figureInfo();

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One row of runs.csv.
struct RunRow {
  std::size_t run = 0;  // index in the full (unsharded) sweep
  std::uint64_t seed = 0;
  std::string scenario;
  std::string planner;  // instance id
  std::string planner_type;
  std::string planner_params;  // "k=v;k=v"
  std::string version;
  std::string status = "ok";             // ok | error (the run threw) | timeout (past the wall limit)
  std::string plan_status;               // planners::toString(PlanStatus); empty when no plan was made
  bool success = false;                  // by the scenario's success rule
  std::array<double, kFigureCount> fig;  // NaN = not available
  std::string error;                     // one line, for status error/timeout (and failed plans' message)
  // Sampled metric curve (t, entering, coverage) for the OMPL log's progress properties; kept in
  // progress.csv, not runs.csv.
  std::vector<std::array<double, 3>> progress;

  RunRow() { fig.fill(kNaN); }
};

// runs.csv header and rows (RFC 4180 quoting where needed; numbers with 9 significant digits, so a
// row read back and written again is byte-identical). "" for NaN.
std::vector<std::string> runColumns();
std::string runCsvHeader();
std::string toCsvLine(const RunRow& row);
// Throws core::InputError(path:line) on a malformed file or missing column.
std::vector<RunRow> readRunsCsv(const std::string& path);
void writeRunsCsv(const std::string& path, const std::vector<RunRow>& rows);
// progress.csv: run,t,entering,coverage. readProgressCsv fills rows[i].progress by run index.
void writeProgressCsv(const std::string& path, const std::vector<RunRow>& rows);
void readProgressCsv(const std::string& path, std::vector<RunRow>& rows);
// A number as runs.csv writes it ("" for NaN, "inf"/"-inf").
std::string formatNumber(double v);

// ---- Path metrics --------------------------------------------------------------------------------------
struct PathMetrics {
  double length = 0.0;
  // min over segments of the largest r for which the disc of radius r swept along the segment is
  // collision-free (exact capsule test, bisected to 1e-6 m); infinite without obstacles or with a
  // null world. Negative (the deepest sampled penetration) when a segment crosses an obstacle.
  double clearance = std::numeric_limits<double>::infinity();
  std::size_t waypoints = 0;
  double smoothness = 0.0;  // sum over interior vertices of |turning angle| (rad); 0 for <= 2 vertices
};
PathMetrics computePathMetrics(const std::vector<core::Vec2>& path, const collision::ObstacleWorld* world);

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
// The real pipeline (runScenario through the adapter in bench_runner.cpp).
RunRow executePipelineRun(const BenchConfig& config, const RunSpec& spec, const std::atomic<bool>& cancel);
// Loads every scenario once with its overrides, so an invalid scenario stops the sweep before any
// run, and resolves each scenario's time_limit_s (0 -> the file's duration) and success.within_s
// (0 -> the time limit). Throws InputError.
void validateScenarios(BenchConfig& config);

enum class ProgressMode { kAuto, kBar, kLines, kNone };

struct SweepOptions {
  int jobs = 0;  // <= 0: all cores
  ShardSpec shard;
  // Keep rows already in out_dir/runs.csv: same scenario, planner id, type, parameters and seed.
  bool resume = false;
  std::string out_dir;  // runs.csv / progress.csv are (re)written here as rows complete, in run order
  ProgressMode progress = ProgressMode::kAuto;  // kAuto: bar on a terminal stderr, lines otherwise
};

struct SweepResult {
  std::vector<RunRow> rows;  // the shard's rows in run order (resumed + executed)
  std::size_t executed = 0;
  std::size_t skipped = 0;  // resumed
  std::size_t failed = 0;   // status error or timeout
  double wall_s = 0.0;
};

// Creates out_dir (InputError when it cannot be created or written), then runs the sweep.
SweepResult runSweep(const BenchConfig& config, const SweepOptions& options, const RunExecutor& executor);

// Checks that `dir` exists or can be created and that a file can be written in it. Throws InputError.
void ensureWritableDir(const std::string& dir);

}  // namespace swarmform::benchmark
