#pragma once
// Every metric described once. Two tables:
//   - step metrics: one value per simulated state (metrics.csv columns after t, the fig_metrics panels);
//   - run figures: one value per run (runs.csv columns, summary.json fields, the sweep tables and their
//     "best" marking, the OMPL log's run properties).
// Writers iterate the tables; nothing else lists metric names, so the outputs cannot disagree.
//
// Adding a step metric: a field in StateMetrics, its computation in Simulation::evaluate(), and one
// entry in stepMetrics() (metric_table.cpp) at the position of its metrics.csv column.
// Adding a run figure: one entry in runFigures() with its compute function (metric_table.cpp), and its
// RunFigure index at the same position. An entry with a column joins runs.csv and the sweep tables;
// with a summary key, summary.json; with an OMPL property, the OMPL log (which needs the column too,
// since `bench merge` rebuilds the log from runs.csv). Entries with a column come first, in runs.csv
// order. test/sim/metric_table_test.cpp checks these rules.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "sim/path_metrics.h"

namespace swarmform::sim {

struct Scenario;
struct RunResult;

// Shape metrics of one state (the formulas are in sim/metrics.h).
struct StateMetrics {
  double coverage = 0.0, entering = 0.0, uniformity = 0.0, polarisation = 0.0, min_separation = 0.0;
  // The registered metrics' values (sim/metric_registry.h), in registration order; empty without any.
  std::vector<double> plugin;
};

enum class Better { kLower, kHigher };

// ---- Step metrics ------------------------------------------------------------------------------------

enum StepMetric : std::size_t {
  kStepCoverage,
  kStepEntering,
  kStepUniformity,
  kStepPolarisation,
  kStepMinSeparation,
  kStepMetricCount
};

// Where fig_metrics draws a step metric: the top panel of rates on [0, 1] (with the 0.95 line), a
// bottom panel on the metric's own scale, or not at all.
enum class Panel { kNone, kRates, kOwnScale };

struct StepMetricInfo {
  const char* column;  // metrics.csv column (the file starts with t)
  const char* label;   // plot label, without the unit
  const char* unit;    // UTF-8; "" for a rate
  Better better;
  Panel panel;
  double StateMetrics::*value;  // filled by Simulation::evaluate()
};
// Indexed by StepMetric, in metrics.csv column order.
const std::array<StepMetricInfo, kStepMetricCount>& stepMetrics();

// The step metrics a sweep samples into each run's progress curve (progress.csv after run,t; the OMPL
// log's progress properties after time), in that column order.
inline constexpr std::array<StepMetric, 2> kProgressMetrics = {kStepEntering, kStepCoverage};

// ---- Run figures -------------------------------------------------------------------------------------

enum RunFigure : std::size_t {
  // With a runs.csv column, in column order.
  kPlanTime,
  kPathLength,
  kClearance,
  kWaypoints,
  kSmoothness,
  kTEnter95,
  kTCover95,
  kFinalCoverage,
  kFinalEntering,
  kFinalUniformity,
  kCollisions,
  kMinSeparation,
  kTransit,
  kSimWall,
  // summary.json only.
  kFinalPolarisation,
  kAgentCollisions,
  kObstacleCollisions,
  kMaxSimultaneousContacts,
  kInitialOverlaps,
  kMinObstacleClearance,
  kPathTrackingError,
  kPathTrackingMax,
  kSimTime,
  kRunFigureCount
};

enum class FigureKind {
  kReal,
  kInteger,  // a count: no decimals in summary.md, an integer in summary.json, INTEGER in the OMPL log
  kTime,     // a simulated time k dt: summary.json rounds it to the microsecond
};

// The run being measured. Path figures need the obstacles: the path's metrics are computed on the
// first request only, so writers that use no path figure (summary.json) never build an obstacle world.
class RunFigureInputs {
 public:
  // `world`: the run's obstacle world when the caller has it (built once per run); otherwise the
  // path metrics build one from the scenario's obstacles on first use.
  RunFigureInputs(const Scenario& scenario, const RunResult& result, const collision::ObstacleWorld* world = nullptr);

  const Scenario& scenario() const { return *scenario_; }
  const RunResult& result() const { return *result_; }
  bool planned() const;  // the planner found a path the swarm could follow
  const PathMetrics& path();

 private:
  const Scenario* scenario_;
  const RunResult* result_;
  const collision::ObstacleWorld* world_;
  std::optional<PathMetrics> path_;  // made on first use
};

struct RunFigureInfo {
  const char* column;  // runs.csv and sweep-table column; nullptr: not a runs.csv column
  const char* label;   // summary.md header and plot axis label, with its unit
  const char* unit;    // SI unit of the value ("" for a rate or a count)
  Better better;       // for marking the best median of a scenario
  FigureKind kind;
  bool wall_clock;                      // a measured wall time: differs between otherwise identical runs
  bool box_plot;                        // the sweep draws its per-planner box plot (needs a column)
  const char* summary_key;              // JSON pointer into summary.json ("/final/coverage"); nullptr: absent
  const char* ompl_property;            // OMPL log run property (type REAL, or INTEGER for a count); nullptr: absent
  double (*compute)(RunFigureInputs&);  // NaN: not available for this run (e.g. no path)
};
// Indexed by RunFigure.
const std::array<RunFigureInfo, kRunFigureCount>& runFigures();

}  // namespace swarmform::sim
