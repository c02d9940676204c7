#pragma once
// The sweep-axis reports (docs/bench.md, "Sweep axes"): with `sweep:` in the config, axis.md and
// axis.csv put every figure against the axis values, one row per base scenario x planner, and
// plots/axis_KEY_{success,t_enter95}.png (one figure per axis and metric, every base x planner a line
// with its 95% band) draw them against the values. Nothing is written without a sweep.
#include <string>
#include <vector>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_tables.h"

namespace swarmform::benchmark {

void writeAxisReports(const BenchConfig& config, const std::vector<SummaryRow>& summary, const std::string& out_dir,
                      const std::vector<std::string>& plot_formats);  // {}: no plots

}  // namespace swarmform::benchmark
