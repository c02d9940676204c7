#pragma once
// One run of a sweep, as runs.csv holds it. Its figures are the run-figure table's
// (sim/metric_table.h), indexed by sim::RunFigure.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/metric_table.h"

namespace swarmform::benchmark {

using sim::RunFigure;
using enum sim::RunFigure;  // kPlanTime, kPathLength, ... as benchmark names
inline constexpr std::size_t kFigureCount = sim::kRunFigureCount;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using ProgressSample = std::array<double, 1 + sim::kProgressMetrics.size()>;  // t, then kProgressMetrics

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
  std::array<double, kFigureCount> fig;  // NaN = not available; only runsCsvFigures() are kept in runs.csv
  // The registered metrics' final values (sim/metric_registry.h), in registration order: runs.csv
  // columns final_<name> after the built-in figures.
  std::vector<double> plugin;
  std::string error;                     // one line, for status error/timeout (and failed plans' message)
  // Sampled metric curve (t, then sim::kProgressMetrics) for the OMPL log's progress properties; kept
  // in progress.csv, not runs.csv.
  std::vector<ProgressSample> progress;

  RunRow() { fig.fill(kNaN); }
};

}  // namespace swarmform::benchmark
