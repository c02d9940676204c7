#include "benchmark/sweep_tables.h"
#include "benchmark/sweep_axis.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/input_file.h"
#include "core/json_errors.h"
#include "benchmark/ompl_log.h"
#include "benchmark/runs_csv.h"
#include "benchmark/summary_html.h"
#include "core/csv.h"
#include "core/error.h"
#include "report/plot.h"

namespace swarmform::benchmark {

namespace {

using core::csvField;
using core::formatNumber;
using core::InputError;
using nlohmann::json;
using report::drawBarChart;
using report::drawBoxPlot;
namespace fs = std::filesystem;

double quantileSorted(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

// Short human-readable numbers for the markdown table.
std::string shortNumber(double v, bool integer) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[48];
  const double a = std::abs(v);
  if (integer && std::abs(v - std::round(v)) < 1e-9)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (a >= 100)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string percent(double rate) {
  if (std::isnan(rate)) return "-";
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f%%", rate * 100.0);
  return buf;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text)) throw std::runtime_error("cannot write '" + path + "'");
}

json figureJson(const FigureSummary& f) {
  return json{{"n", f.n}, {"median", f.median}, {"q1", f.q1}, {"q3", f.q3}, {"iqr", f.iqr()}};
}

json configJson(const BenchConfig& c, bool with_files) {
  json j;
  j["name"] = c.name;
  if (with_files) j["file"] = c.file;
  j["seeds"] = c.seeds;
  j["wall_limit_s"] = c.wall_limit_s;
  json planners = json::array();
  for (const auto& p : c.planners) {
    json params = json::object();
    for (const auto& [k, v] : p.params) params[k] = v;
    json entry = {{"id", p.id}, {"type", p.type}, {"params", params}, {"time_budget_s", p.time_budget_s}};
    if (p.replan) entry["replan"] = *p.replan;
    planners.push_back(std::move(entry));
  }
  j["planners"] = planners;
  json scenarios = json::array();
  for (const auto& s : c.scenarios) {
    json success = {{"entering", s.success.entering}, {"within_s", s.success.within_s}};
    if (s.success.coverage) success["coverage"] = *s.success.coverage;
    if (s.success.max_collisions) success["max_collisions"] = *s.success.max_collisions;
    json js = {{"name", s.name}, {"time_limit_s", s.time_limit_s}, {"success", success}, {"set", s.overrides}};
    if (with_files) js["file"] = s.file;
    if (!s.axis_key.empty()) js["axis"] = {{"base", s.base}, {"key", s.axis_key}, {"value", s.axis_value}};
    scenarios.push_back(js);
  }
  j["scenarios"] = scenarios;
  return j;
}

}  // namespace

FigureSummary summariseValues(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }), values.end());
  FigureSummary f;
  f.n = values.size();
  if (values.empty()) return f;
  std::sort(values.begin(), values.end());
  f.q1 = quantileSorted(values, 0.25);
  f.median = quantileSorted(values, 0.5);
  f.q3 = quantileSorted(values, 0.75);
  return f;
}

std::vector<SummaryRow> summarise(const BenchConfig& config, const std::vector<RunRow>& rows) {
  std::vector<SummaryRow> out;
  const auto& info = sim::runFigures();
  for (const auto& s : config.scenarios) {
    const std::size_t first = out.size();
    for (const auto& p : config.planners) {
      SummaryRow row;
      row.scenario = s.name;
      row.planner = p.id;
      row.planner_type = p.type;
      row.planner_params = p.paramsText();
      std::array<std::vector<double>, kFigureCount> values;
      for (const auto& r : rows) {
        if (r.scenario != s.name || r.planner != p.id) continue;
        ++row.runs;
        row.successes += r.success ? 1 : 0;
        row.errors += r.status == "error" ? 1 : 0;
        row.timeouts += r.status == "timeout" ? 1 : 0;
        row.solved += (r.plan_status == "exact" || r.plan_status == "approximate") ? 1 : 0;
        for (RunFigure f : runsCsvFigures())
          if (std::isfinite(r.fig[f])) values[f].push_back(r.fig[f]);
      }
      if (row.runs > 0) row.success_rate = static_cast<double>(row.successes) / static_cast<double>(row.runs);
      for (RunFigure f : runsCsvFigures()) row.fig[f] = summariseValues(values[f]);
      out.push_back(std::move(row));
    }
    // Best per column within the scenario.
    auto mark = [&](auto get, bool higher, auto set) {
      std::size_t candidates = 0;
      double best = higher ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      for (std::size_t i = first; i < out.size(); ++i) {
        const double v = get(out[i]);
        if (std::isnan(v)) continue;
        ++candidates;
        best = higher ? std::max(best, v) : std::min(best, v);
      }
      if (candidates < 2) return;
      for (std::size_t i = first; i < out.size(); ++i) {
        const double v = get(out[i]);
        if (!std::isnan(v) && std::abs(v - best) <= 1e-12 * std::max(1.0, std::abs(best))) set(out[i]);
      }
    };
    mark([](const SummaryRow& r) { return r.success_rate; }, true, [](SummaryRow& r) { r.best_success = true; });
    for (RunFigure f : runsCsvFigures())
      mark([f](const SummaryRow& r) { return r.fig[f].median; }, info[f].better == sim::Better::kHigher,
           [f](SummaryRow& r) { r.best[f] = true; });
  }
  return out;
}

void writeSummaryCsv(const std::string& path, const std::vector<SummaryRow>& summary) {
  const auto& info = sim::runFigures();
  std::ostringstream out;
  out << "scenario,planner,planner_type,planner_params,runs,successes,success_rate,solved,errors,timeouts";
  for (RunFigure f : runsCsvFigures())
    out << "," << info[f].column << "_median," << info[f].column << "_iqr," << info[f].column << "_n";
  out << ",best\n";
  for (const auto& r : summary) {
    out << csvField(r.scenario) << "," << csvField(r.planner) << "," << csvField(r.planner_type) << ","
        << csvField(r.planner_params) << "," << r.runs << "," << r.successes << "," << formatNumber(r.success_rate)
        << "," << r.solved << "," << r.errors << "," << r.timeouts;
    std::string best = r.best_success ? "success_rate" : "";
    for (RunFigure f : runsCsvFigures()) {
      out << "," << formatNumber(r.fig[f].median) << "," << formatNumber(r.fig[f].iqr()) << "," << r.fig[f].n;
      if (r.best[f]) {
        if (!best.empty()) best += ';';
        best += info[f].column;
      }
    }
    out << "," << best << "\n";
  }
  writeText(path, out.str());
}

void writeSummaryMarkdown(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary,
                          std::size_t expected_runs, std::size_t present_runs) {
  const auto& info = sim::runFigures();
  std::ostringstream out;
  out << "# Benchmark `" << config.name << "` (swarmform " << SWARMFORM_VERSION << ")\n\n";
  out << present_runs << " of " << expected_runs << " runs: " << config.scenarios.size()
      << (config.scenarios.size() == 1 ? " scenario x " : " scenarios x ") << config.planners.size() << " planners x "
      << config.seeds.size() << (config.seeds.size() == 1 ? " seed. " : " seeds. ");
  out << "Cells: median (IQR) over the runs where the figure exists; **bold**: best of the scenario. "
         "Wall-clock columns (plan time, wall) depend on the machine.\n\n";

  // Overview: success rate, planners x scenarios.
  out << "## Success rate\n\n| planner |";
  for (const auto& s : config.scenarios) out << " " << s.name << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < config.scenarios.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& p : config.planners) {
    out << "| " << p.id << " |";
    for (const auto& s : config.scenarios)
      for (const auto& r : summary)
        if (r.scenario == s.name && r.planner == p.id) {
          const std::string cell = percent(r.success_rate);
          out << " " << (r.best_success ? "**" + cell + "**" : cell) << " |";
        }
    out << "\n";
  }
  out << "\n";

  for (const auto& s : config.scenarios) {
    out << "## " << s.name << "\n\n";
    out << "`" << fs::path(s.file).filename().string() << "`, simulated " << formatNumber(s.time_limit_s)
        << " s, success: " << s.success.describe() << ".\n\n";
    out << "| planner | type | success |";
    for (RunFigure f : runsCsvFigures()) out << " " << info[f].label << " |";
    out << "\n|---|---|---|";
    for (std::size_t i = 0; i < runsCsvFigures().size(); ++i) out << "---|";
    out << "\n";
    for (const auto& r : summary) {
      if (r.scenario != s.name) continue;
      std::string succ =
          percent(r.success_rate) + " (" + std::to_string(r.successes) + "/" + std::to_string(r.runs) + ")";
      if (r.best_success) succ = "**" + succ + "**";
      if (r.errors + r.timeouts > 0)
        succ += ", " + std::to_string(r.errors) + " err, " + std::to_string(r.timeouts) + " t/o";
      out << "| " << r.planner << " | " << r.planner_type << " | " << succ << " |";
      for (RunFigure f : runsCsvFigures()) {
        const FigureSummary& fs = r.fig[f];
        std::string cell = fs.n == 0 ? "-" : shortNumber(fs.median, info[f].kind == sim::FigureKind::kInteger);
        // An IQR at rounding-noise level (1e-16 between identical runs) prints as 0.
        const double iqr = std::abs(fs.iqr()) <= 1e-9 * std::max(1.0, std::abs(fs.median)) ? 0.0 : fs.iqr();
        if (fs.n > 1) cell += " (" + shortNumber(iqr, false) + ")";
        if (r.best[f]) cell = "**" + cell + "**";
        out << " " << cell << " |";
      }
      out << "\n";
    }
    out << "\n";
  }
  writeText(path, out.str());
}

void writeSummaryJson(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary) {
  const auto& info = sim::runFigures();
  json j;
  j["version"] = SWARMFORM_VERSION;
  j["bench"] = config.name;
  j["config"] = configJson(config, true);
  json scenarios = json::array();
  for (const auto& s : config.scenarios) {
    json planners = json::array();
    for (const auto& r : summary) {
      if (r.scenario != s.name) continue;
      json figs = json::object();
      json best = json::array();
      if (r.best_success) best.push_back("success_rate");
      for (RunFigure f : runsCsvFigures()) {
        figs[info[f].column] = figureJson(r.fig[f]);
        if (r.best[f]) best.push_back(info[f].column);
      }
      planners.push_back({{"planner", r.planner},
                          {"type", r.planner_type},
                          {"params", r.planner_params},
                          {"runs", r.runs},
                          {"successes", r.successes},
                          {"success_rate", r.success_rate},
                          {"solved", r.solved},
                          {"errors", r.errors},
                          {"timeouts", r.timeouts},
                          {"figures", figs},
                          {"best", best}});
    }
    scenarios.push_back({{"scenario", s.name},
                         {"time_limit_s", s.time_limit_s},
                         {"success_rule", s.success.describe()},
                         {"planners", planners}});
  }
  j["scenarios"] = scenarios;
  writeText(path, j.dump(2) + "\n");
}

void writeBenchMeta(const std::string& path, const BenchConfig& config) {
  json j = configJson(config, true);
  j["version"] = SWARMFORM_VERSION;
  writeText(path, j.dump(2) + "\n");
}

BenchConfig readBenchMeta(const std::string& path) {
  core::checkInputFile(path, "bench.json", core::kMaxDataFileBytes);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read bench.json", "a folder written by swarmform bench");
  BenchConfig c;
  try {
    const json j = json::parse(in);
    c.name = j.at("name").get<std::string>();
    c.file = j.value("file", std::string());
    c.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    c.wall_limit_s = j.at("wall_limit_s").get<double>();
    for (const auto& p : j.at("planners")) {
      BenchPlanner bp;
      bp.id = p.at("id").get<std::string>();
      bp.type = p.at("type").get<std::string>();
      for (const auto& [k, v] : p.at("params").items()) bp.params[k] = v.get<std::string>();
      bp.time_budget_s = p.value("time_budget_s", 0.0);
      if (p.contains("replan")) bp.replan = p.at("replan").get<bool>();
      c.planners.push_back(std::move(bp));
    }
    for (const auto& s : j.at("scenarios")) {
      BenchScenario bs;
      bs.name = s.at("name").get<std::string>();
      bs.file = s.value("file", std::string());
      bs.time_limit_s = s.at("time_limit_s").get<double>();
      const auto& succ = s.at("success");
      bs.success.entering = succ.at("entering").get<double>();
      bs.success.within_s = succ.at("within_s").get<double>();
      if (succ.contains("coverage")) bs.success.coverage = succ.at("coverage").get<double>();
      if (succ.contains("max_collisions")) bs.success.max_collisions = succ.at("max_collisions").get<long>();
      bs.overrides = s.value("set", std::vector<std::string>());
      if (s.contains("axis")) {
        bs.base = s.at("axis").at("base").get<std::string>();
        bs.axis_key = s.at("axis").at("key").get<std::string>();
        bs.axis_value = s.at("axis").at("value").get<std::string>();
      }
      c.scenarios.push_back(std::move(bs));
    }
  } catch (const json::exception& e) {
    throw InputError(path, 0, "malformed bench.json: " + core::jsonErrorText(e));
  }
  return c;
}

void checkBenchOutputFolder(const std::string& out_dir) {
  const fs::path dir(out_dir);
  core::checkOutputEntries(out_dir, {"bench.json", "runs.csv", "progress.csv", "summary.csv", "summary.md", "summary.json",
                                     "summary.html", "results.log", "axis.md", "axis.csv"});
  for (const char* sub : {"plots", "ompl"}) {
    std::error_code ec;
    const fs::path p = dir / sub;
    if (fs::exists(fs::symlink_status(p, ec)) && !fs::is_directory(p, ec))
      throw InputError(p.string(), 0, "is not a folder; swarmform writes its " + std::string(sub) + " there",
                       "a folder or nothing at this path (remove it or choose another --out)");
  }
  core::checkOutputEntries((dir / "plots").string(), {}, {".png", ".svg", ".pdf"});
  core::checkOutputEntries((dir / "ompl").string(), {}, {".log"});
}

void writeReports(const BenchConfig& config, const std::vector<RunRow>& rows, const std::string& out_dir,
                  std::size_t expected_runs, const ReportOptions& options) {
  const fs::path dir(out_dir);
  const std::vector<SummaryRow> summary = summarise(config, rows);
  writeSummaryCsv((dir / "summary.csv").string(), summary);
  writeSummaryMarkdown((dir / "summary.md").string(), config, summary, expected_runs, rows.size());
  writeSummaryJson((dir / "summary.json").string(), config, summary);
  writeBenchMeta((dir / "bench.json").string(), config);
  writeOmplLogs(out_dir, config, rows);
  writeAxisReports(config, summary, out_dir, options.plots);
  if (!options.plots) {
    writeSummaryHtml(out_dir);
    return;
  }

  const fs::path plots = dir / "plots";
  std::error_code ec;
  fs::create_directories(plots, ec);
  const auto& info = sim::runFigures();
  std::vector<RunFigure> boxed;
  for (RunFigure f : runsCsvFigures())
    if (info[f].box_plot) boxed.push_back(f);
  for (const auto& s : config.scenarios) {
    std::vector<std::string> labels;
    std::vector<double> rates;
    std::array<std::vector<std::vector<double>>, kFigureCount> values;
    bool any = false;
    for (const auto& p : config.planners) {
      labels.push_back(p.id);
      std::array<std::vector<double>, kFigureCount> v;
      std::size_t n = 0, ok = 0;
      for (const auto& r : rows) {
        if (r.scenario != s.name || r.planner != p.id) continue;
        ++n;
        ok += r.success ? 1 : 0;
        for (RunFigure f : boxed) v[f].push_back(r.fig[f]);
      }
      any = any || n > 0;
      rates.push_back(n ? static_cast<double>(ok) / static_cast<double>(n) : 0.0);
      for (RunFigure f : boxed) values[f].push_back(std::move(v[f]));
    }
    if (!any) continue;
    const std::string stem = safeFileName(s.name);
    for (const std::string& format : options.plot_formats) {
      const std::string ext = "." + format;
      for (RunFigure f : boxed) {
        std::string column = info[f].column;
        const std::string name = column.substr(0, column.rfind('_'));  // drop the unit suffix
        // Plan times span orders of magnitude (the straight line in microseconds, RRT* in tenths of a
        // second): a log axis when they do, so the fast planners are not a flat line at 0.
        const bool log_y = f == kPlanTime && report::wantsLogAxis(values[f]);
        drawBoxPlot((plots / (stem + "_" + name + ext)).string(), s.name + ": " + info[f].label + " per planner",
                    info[f].label, labels, values[f], log_y);
      }
      drawBarChart((plots / (stem + "_success_rate" + ext)).string(),
                   s.name + ": success rate (" + s.success.describe() + ")", "success rate", labels, rates, 1.0);
    }
  }
  writeSummaryHtml(out_dir);
}

std::vector<RunRow> mergeBenchDirs(const std::vector<std::string>& dirs, const std::string& out_dir,
                                   std::size_t& missing, const ReportOptions& options) {
  if (dirs.empty()) throw InputError("bench merge", 0, "no folders to merge", "one or more bench output folders");
  BenchConfig config;
  std::string signature;
  std::map<std::size_t, RunRow> by_run;
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    const fs::path dir(dirs[d]);
    BenchConfig c = readBenchMeta((dir / "bench.json").string());
    const std::string sig = configJson(c, false).dump();
    if (d == 0) {
      config = c;
      signature = sig;
    } else if (sig != signature) {
      throw InputError((dir / "bench.json").string(), 0,
                       "this folder's bench config differs from that of '" + dirs[0] + "'",
                       "shards of the same config (same scenarios, planners, seeds)");
    }
    std::vector<RunRow> rows = readRunsCsv((dir / "runs.csv").string());
    readProgressCsv((dir / "progress.csv").string(), rows);
    for (auto& r : rows) by_run.emplace(r.run, std::move(r));
  }
  std::vector<RunRow> rows;
  for (auto& [run, r] : by_run) rows.push_back(std::move(r));
  const std::size_t expected = config.scenarios.size() * config.planners.size() * config.seeds.size();
  missing = expected > rows.size() ? expected - rows.size() : 0;
  checkBenchOutputFolder(out_dir);
  ensureWritableDir(out_dir);
  writeRunsCsv((fs::path(out_dir) / "runs.csv").string(), rows);
  writeProgressCsv((fs::path(out_dir) / "progress.csv").string(), rows);
  writeReports(config, rows, out_dir, expected, options);
  return rows;
}

}  // namespace swarmform::benchmark
