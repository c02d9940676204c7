// Sweep-axis tables and plots (benchmark/sweep_axis.h).
#include "benchmark/sweep_axis.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "benchmark/ompl_log.h"
#include "report/plot.h"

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
                      bool plots) {
  // Axes in config order, each with its bases and values in order.
  struct Axis {
    std::string key;
    std::vector<std::string> bases, values;
  };
  std::vector<Axis> axes;
  for (const BenchScenario& s : config.scenarios) {
    if (s.axis_key.empty()) continue;
    Axis* a = nullptr;
    for (Axis& x : axes)
      if (x.key == s.axis_key) a = &x;
    if (!a) a = &axes.emplace_back(Axis{s.axis_key, {}, {}});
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
  if (!plots) return;
  std::error_code ec;
  std::filesystem::create_directories(dir / "plots", ec);
  for (const Axis& a : axes)
    for (const auto& b : a.bases)
      for (const BenchPlanner& p : config.planners) {
        std::vector<double> rates;
        for (const auto& v : a.values) {
          const SummaryRow* r = row(b, a.key, v, p.id);
          rates.push_back(r && r->runs ? r->success_rate : 0.0);
        }
        const std::string stem = safeFileName("axis_" + a.key + "_" + b + "_" + p.id);
        report::drawBarChart((dir / "plots" / (stem + "_success_rate.png")).string(),
                             b + " / " + p.id + ": success rate against " + a.key, "success rate", a.values, rates,
                             1.0);
      }
}

}  // namespace swarmform::benchmark
