#pragma once
// Charts of estimates with their intervals, for the benchmark's comparisons (docs/bench.md, "Plots"):
// a grouped chart (every scenario x planner of a bench in one figure: bars for rates, markers for
// medians, each with its 95% error bar) and a sweep chart (a figure against a swept parameter, one
// line per series with its 95% band). Both use the shared palette (plot.h) and write PNG, or SVG /
// PDF when the path ends so.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace swarmform::report {

// One estimate and its interval; NaN value: nothing to draw.
struct IntervalPoint {
  double value = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;     // runs behind it
  bool invalid = false;  // drawn gray and hatched (or as an open gray marker), with a legend line
};

struct GroupedChart {
  std::string title, caption, y_label;
  std::vector<std::string> groups;                 // along x (scenarios)
  std::vector<std::string> series;                 // one colour each, in the legend (planners)
  std::vector<std::vector<IntervalPoint>> points;  // [group][series]
  bool bars = false;                               // bars from 0 (rates), else markers (medians)
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
  bool log_y = false;                              // decades; values <= 0 are left out
  std::string invalid_note;                        // legend text for invalid points
};
// Throws std::invalid_argument when points do not match groups x series.
void drawGroupedChart(const std::string& path, const GroupedChart& chart);

struct SweepSeries {
  std::string label;
  std::vector<IntervalPoint> points;  // one per x value
};
struct SweepChart {
  std::string title, caption, x_label, y_label;
  std::vector<double> x;  // the swept values, ascending
  std::vector<SweepSeries> series;
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
};
// Throws std::invalid_argument when a series has not one point per x value.
void drawSweepChart(const std::string& path, const SweepChart& chart);

}  // namespace swarmform::report
