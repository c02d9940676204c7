// Sweep-axis tables and plots (benchmark/sweep_axis.h).
#include "benchmark/sweep_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "benchmark/ompl_log.h"
#include "report/stat_charts.h"

namespace swarmform::benchmark {

namespace {

std::string num(double v, const char* f = "%.3g") {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Column {
  const char* title;
  bool rate;
  RunFigure fig;
};

}  // namespace

void writeAxisReports(const BenchConfig& config, const std::vector<SummaryRow>& summary, const std::string& out_dir,
                      const std::vector<std::string>& plot_formats) {
  // Axes in config order, each with its bases and values in order.
  struct Axis {
    std::string key, unit;
    std::vector<std::string> bases, values;
  };
  std::vector<Axis> axes;
  for (const BenchScenario& s : config.scenarios) {
    if (s.axis_key.empty()) continue;
    Axis* a = nullptr;
    for (Axis& x : axes)
      if (x.key == s.axis_key) a = &x;
    if (!a) a = &axes.emplace_back(Axis{s.axis_key, s.axis_unit, {}, {}});
    auto add = [](std::vector<std::string>& v, const std::string& x) {
      for (const auto& y : v)
        if (y == x) return;
      v.push_back(x);
    };
    add(a->bases, s.base);
    add(a->values, s.axis_value);
  }
  if (axes.empty()) return;
  auto row = [&](const std::string& base, const std::string& key, const std::string& value,
                 const std::string& planner) -> const SummaryRow* {
    const std::string name = base + "[" + key + "=" + value + "]";
    for (const SummaryRow& r : summary)
      if (r.scenario == name && r.planner == planner) return &r;
    return nullptr;
  };
  const std::vector<Column> columns{{"success rate", true, kTEnter95},
                                    {"t_enter95 median (s)", false, kTEnter95},
                                    {"collisions median", false, kCollisions},
                                    {"final entering median", false, kFinalEntering},
                                    {"final uniformity median (m²)", false, kFinalUniformity}};
  const std::filesystem::path dir(out_dir);
  std::string md = "# " + config.name + ": figures against the sweep axes\n";
  std::string csv = "axis,scenario,planner,value,runs,success_rate,t_enter95_median_s,collisions_median,"
                    "final_entering_median,final_uniformity_median\n";
  for (const Axis& a : axes) {
    for (const Column& c : columns) {
      md += std::string("\n## ") + c.title + " against `" + a.key + "`\n\n| scenario | planner |";
      for (const auto& v : a.values) md += " " + v + " |";
      md += "\n|---|---|";
      for (std::size_t k = 0; k < a.values.size(); ++k) md += "---|";
      md += "\n";
      for (const auto& b : a.bases) {
        for (const BenchPlanner& p : config.planners) {
          md += "| " + b + " | " + p.id + " |";
          for (const auto& v : a.values) {
            const SummaryRow* r = row(b, a.key, v, p.id);
            md += " " + (!r || r->runs == 0 ? std::string("-")
                          : c.rate        ? num(100.0 * r->success_rate, "%.0f%%")
                                          : num(r->fig[c.fig].median)) +
                  " |";
          }
          md += "\n";
        }
      }
    }
    for (const auto& b : a.bases)
      for (const BenchPlanner& p : config.planners)
        for (const auto& v : a.values) {
          const SummaryRow* r = row(b, a.key, v, p.id);
          if (!r) continue;
          csv += a.key + "," + b + "," + p.id + "," + v + "," + std::to_string(r->runs) + "," +
                 num(r->success_rate, "%.6g") + "," + num(r->fig[kTEnter95].median, "%.6g") + "," +
                 num(r->fig[kCollisions].median, "%.6g") + "," + num(r->fig[kFinalEntering].median, "%.6g") + "," +
                 num(r->fig[kFinalUniformity].median, "%.6g") + "\n";
        }
  }
  std::ofstream(dir / "axis.md", std::ios::binary) << md;
  std::ofstream(dir / "axis.csv", std::ios::binary) << csv;
  if (plot_formats.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir / "plots", ec);
  // One figure per axis and metric: every base scenario (a controller, in robustness.yaml) x planner
  // overlaid as one line with its 95% band; the x axis is the swept value.
  struct Metric {
    std::string stem, label;
    bool rate;
    RunFigure fig;
  };
  const sim::RunFigureInfo& t95 = sim::runFigures()[kTEnter95];
  const std::string t95_column = t95.column;
  const std::vector<Metric> metrics{
      {"success", "success rate", true, kTEnter95},
      {t95_column.substr(0, t95_column.rfind('_')), std::string(t95.label) + ", median", false, kTEnter95}};
  for (const Axis& a : axes) {
    std::vector<double> x;
    bool numeric = true;
    for (std::size_t k = 0; k < a.values.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(a.values[k].c_str(), &end);
      numeric = numeric && end && *end == '\0' && std::isfinite(v);
      x.push_back(numeric ? v : static_cast<double>(k));
    }
    std::vector<std::size_t> order(a.values.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
    std::vector<double> xs;
    for (std::size_t k : order) xs.push_back(x[k]);
    const std::string x_label = a.key + (a.unit.empty() ? "" : " (" + a.unit + ")") +
                                (numeric ? "" : " (value index)");
    for (const Metric& m : metrics) {
      report::SweepChart chart;
      chart.title = config.name + ": " + m.label + " against " + a.key;
      chart.caption = m.rate ? "band: Wilson 95% interval of the success rate; n = runs per value"
                             : "band: bootstrap 95% interval of the median; n = runs that reached 0.95";
      chart.x_label = x_label;
      chart.y_label = m.label;
      chart.x = xs;
      if (m.rate) chart.y_min = 0.0, chart.y_max = 1.0;
      for (const auto& b : a.bases)
        for (const BenchPlanner& p : config.planners) {
          report::SweepSeries ser;
          ser.label = config.planners.size() > 1 ? b + " / " + p.id : b;
          for (std::size_t k : order) {
            const SummaryRow* r = row(b, a.key, a.values[k], p.id);
            report::IntervalPoint pt;
            if (r && r->runs > 0) {
              if (m.rate)
                pt = {r->success_rate, r->success_ci.lo, r->success_ci.hi, r->runs, r->invalid()};
              else if (r->fig[m.fig].n > 0)
                pt = {r->fig[m.fig].median, r->median_ci[m.fig].lo, r->median_ci[m.fig].hi, r->fig[m.fig].n,
                      r->invalid()};
            }
            ser.points.push_back(pt);
          }
          chart.series.push_back(std::move(ser));
        }
      const std::string stem = safeFileName("axis_" + a.key + "_" + m.stem);
      for (const std::string& format : plot_formats)
        report::drawSweepChart((dir / "plots" / (stem + "." + format)).string(), chart);
    }
  }
}

}  // namespace swarmform::benchmark
