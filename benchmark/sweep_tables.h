#pragma once
// The benchmark's tables and figures, computed from runs.csv rows alone (so `bench merge` rebuilds
// them from shard folders): summary.csv / summary.md / summary.json per scenario x planner, box plots
// and success-rate bars (PNG), the OMPL benchmark log results.log (ompl_log.h), and bench.json (the
// resolved config, which merge needs to order and label everything).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "benchmark/statistics.h"
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"

namespace swarmform::benchmark {

// Median and quartiles (linear interpolation, Hyndman-Fan type 7) over the runs where a figure exists.
struct FigureSummary {
  std::size_t n = 0;
  double median = kNaN, q1 = kNaN, q3 = kNaN;
  double iqr() const { return q3 - q1; }
};
FigureSummary summariseValues(std::vector<double> values);  // NaN values ignored

// A run ranks only when it is valid: it met its scenario's success rule and its path does not cross
// an obstacle (path clearance >= 0; no path figure counts as no crossing).
bool pathCollides(const RunRow& r);
bool validRun(const RunRow& r);

// One pairwise test of two planners of a scenario, seen from the row that holds it.
struct PairTest {
  std::string column;  // "success_rate", or the figure's runs.csv column
  std::string other;   // the other planner's id
  double p = kNaN;     // two-sided p-value (Fisher's exact test for success, Mann-Whitney U otherwise)
  double p_holm = kNaN;  // Holm-adjusted over the scenario's planner pairs for this column
  int direction = 0;   // +1: this planner is better (higher rate, smaller values), -1 worse, 0 even
  bool significantlyBetter() const { return direction > 0 && p_holm < 0.05; }
};

// The columns compared pairwise: the success rate, then these figures (over the runs with
// collision-free paths only, so a path through a wall cannot win).
const std::vector<RunFigure>& comparedFigures();

struct SummaryRow {
  std::string scenario, planner, planner_type, planner_params;
  std::size_t runs = 0, successes = 0, errors = 0, timeouts = 0, solved = 0;  // solved: plan found
  std::size_t valid = 0;     // validRun(): the runs that rank
  std::size_t collided = 0;  // runs whose path crosses an obstacle
  double success_rate = kNaN;                                                 // successes / runs
  Interval success_ci{kNaN, kNaN};                                            // Wilson 95%
  std::array<FigureSummary, kFigureCount> fig;
  std::array<Interval, kFigureCount> median_ci;  // bootstrap 95% of the median (seeded by the names)
  // The registered metrics' final values (sim/metric_registry.h), in registration order: median and
  // quartiles only (no best mark, no pairwise test).
  std::vector<FigureSummary> plugin;
  bool best_success = false;              // highest success rate in its scenario
  std::array<bool, kFigureCount> best{};  // best median in its scenario (direction per sim::runFigures())
  std::vector<PairTest> tests;            // against every other planner of the scenario
  // No valid run: marked in every table and plot, never "best".
  bool invalid() const { return runs > 0 && valid == 0; }
  // May be bold or "better than": a valid run and no path through an obstacle on any seed.
  bool ranks() const { return valid > 0 && collided == 0; }

  SummaryRow() { median_ci.fill(Interval{kNaN, kNaN}); }
};

// One row per scenario x planner in config order. Rows of unknown scenarios/planners are ignored.
// "Best" is marked only where at least two planners of the scenario have a value; ties are all marked.
// Only rows that ranks() compete (a valid run, and no path through an obstacle on any seed: the best
// path length is the shortest collision-free one); a best success rate is above 0.
std::vector<SummaryRow> summarise(const BenchConfig& config, const std::vector<RunRow>& rows);

void writeSummaryCsv(const std::string& path, const std::vector<SummaryRow>& summary);
void writeSummaryMarkdown(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary,
                          std::size_t expected_runs, std::size_t present_runs);
void writeSummaryJson(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary);

// bench.json: the resolved config (scenario names, files, time limits, success rules; planner ids,
// types, parameters; seeds; wall limit) and the version.
void writeBenchMeta(const std::string& path, const BenchConfig& config);
// Throws core::InputError on a missing or malformed file.
BenchConfig readBenchMeta(const std::string& path);

struct ReportOptions {
  bool plots = true;
  std::vector<std::string> plot_formats = {"png"};  // "png", "svg", "pdf": each plot in each format
};
// Writes summary.{csv,md,json}, plots/*.png (and .svg / .pdf per plot_formats), summary.html
// (benchmark/summary_html.h), results.log and bench.json into out_dir.
// `expected_runs`: the size of the full sweep (for "N of M runs present" in summary.md).
void writeReports(const BenchConfig& config, const std::vector<RunRow>& rows, const std::string& out_dir,
                  std::size_t expected_runs, const ReportOptions& options = {});

// Before a sweep, a resume or a merge writes into out_dir (issue 32): refuses (core::InputError) a
// FIFO, socket or device among its entries and those of plots/ and ompl/ (a write would block, or
// summary.md be read back without end), a folder where one of the outputs goes, and a plots/ or ompl/
// that is not a folder, so a refusal changes nothing instead of failing after half the files.
void checkBenchOutputFolder(const std::string& out_dir);

// `bench merge`: reads runs.csv (+ progress.csv) and bench.json of every dir, checks that the configs
// agree, keeps one row per run index (the first dir that has it), and writes runs.csv, progress.csv and
// every report into out_dir. Returns the merged rows; `missing` gets the number of runs of the sweep no
// dir had. Throws core::InputError (unreadable dir, different configs).
std::vector<RunRow> mergeBenchDirs(const std::vector<std::string>& dirs, const std::string& out_dir,
                                   std::size_t& missing, const ReportOptions& options = {});

}  // namespace swarmform::benchmark
