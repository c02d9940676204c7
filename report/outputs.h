#pragma once
// Writes a run's files (docs/scenario.md, "Outputs"): summary.json (provenance: seed, scenario, version; the summary
// figures), metrics.csv, trajectories.csv, path.csv, the three figures (report/figures.h) and replay.html
// (report/replay.h).
// CSV numbers have fixed precision, so the same seed gives the same bytes; wall times appear only in
// summary.json. metrics.csv's columns and summary.json's metric fields come from the metric tables
// (sim/metric_table.h).
#include <string>
#include <vector>

#include "report/figures.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::report {

struct OutputOptions {
  bool figures = true;
  bool replay = true;  // replay.html (report/replay.h)
  std::vector<std::string> figure_formats = {"png"};  // "png", "svg", "pdf" (report/figures.h)
  int threads = 1;  // > 1: the figures are drawn side by side (`run --threads`)
};

// Creates `dir` (and parents). Throws std::runtime_error with a one-line message naming the file on
// an I/O failure.
void writeRunOutputs(const std::string& dir, const sim::Scenario& scenario, const sim::RunResult& result,
                     const OutputOptions& options = {});

// The data of the run's three figures; the metrics figure's 0.95 crossings are summary.json's
// t_enter95_s / t_cover95_s (measured every step), not the first recorded row above 0.95.
FigureData runFigureData(const sim::Scenario& scenario, const sim::RunResult& result);

// The summary.json document as text (also used by tests and the CLI).
std::string summaryJson(const sim::Scenario& scenario, const sim::RunResult& result);

// "%.6f" with "-0.000000" printed as "0.000000" (so the bytes never depend on the sign of zero).
std::string fixed6(double v);

}  // namespace swarmform::report
