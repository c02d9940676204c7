#include "benchmark/sweep_tables.h"
#include "benchmark/sweep_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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
#include "sim/metric_registry.h"
#include "report/stat_charts.h"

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
    if (!s.axis_key.empty()) {
      js["axis"] = {{"base", s.base}, {"key", s.axis_key}, {"value", s.axis_value}};
      if (!s.axis_unit.empty()) js["axis"]["unit"] = s.axis_unit;
    }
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

bool pathCollides(const RunRow& r) { return r.fig[kClearance] < 0.0; }  // NaN (no path): false

bool validRun(const RunRow& r) { return r.success && !pathCollides(r); }

const std::vector<RunFigure>& comparedFigures() {
  static const std::vector<RunFigure> figures{kTEnter95, kPathLength};
  return figures;
}

namespace {

// A fixed bootstrap seed per table cell (FNV-1a of its names), so a cell's interval does not depend
// on which other rows the table has.
std::uint64_t cellSeed(const std::string& scenario, const std::string& planner, const std::string& column) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const std::string* part : {&scenario, &planner, &column}) {
    for (unsigned char ch : *part) h = (h ^ ch) * 0x100000001b3ULL;
    h = (h ^ 0x1f) * 0x100000001b3ULL;
  }
  return h;
}

// Pairwise tests within one scenario's rows [first, end): per column every pair once, Holm over them.
void comparePlanners(std::vector<SummaryRow>& out, std::size_t first,
                     const std::vector<std::array<std::vector<double>, kFigureCount>>& compared) {
  const auto& info = sim::runFigures();
  const std::size_t end = out.size();
  struct Pair {
    std::size_t a, b;
    double p;
    int direction;  // for a
  };
  auto record = [&](const std::string& column, std::vector<Pair>& pairs) {
    std::vector<double> p;
    for (const Pair& x : pairs) p.push_back(x.p);
    const std::vector<double> adjusted = holmAdjust(p);
    // An invalid row (no valid run) is never "better" than another (issue 31.3): its counts and
    // figures come from runs through obstacles or runs that missed the rule. The test stays recorded.
    // Nor is a row with a path through an obstacle on any seed: its rate counts those runs.
    auto seen = [&](std::size_t row, int direction) { return out[row].ranks() ? direction : std::min(direction, 0); };
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Pair& x = pairs[k];
      out[x.a].tests.push_back({column, out[x.b].planner, x.p, adjusted[k], seen(x.a, x.direction)});
      out[x.b].tests.push_back({column, out[x.a].planner, x.p, adjusted[k], seen(x.b, -x.direction)});
    }
  };
  std::vector<Pair> success;
  for (std::size_t a = first; a < end; ++a)
    for (std::size_t b = a + 1; b < end; ++b) {
      const SummaryRow &ra = out[a], &rb = out[b];
      if (ra.runs == 0 || rb.runs == 0) continue;
      const double p = fisherExactTwoSided(ra.successes, ra.runs - ra.successes, rb.successes, rb.runs - rb.successes);
      const int dir = ra.success_rate > rb.success_rate ? 1 : ra.success_rate < rb.success_rate ? -1 : 0;
      success.push_back({a, b, p, dir});
    }
  record("success_rate", success);
  for (RunFigure f : comparedFigures()) {
    std::vector<Pair> pairs;
    for (std::size_t a = first; a < end; ++a)
      for (std::size_t b = a + 1; b < end; ++b) {
        const auto &x = compared[a - first][f], &y = compared[b - first][f];
        if (x.empty() || y.empty()) continue;
        const MannWhitney m = mannWhitneyU(x, y);
        const double half = static_cast<double>(x.size() * y.size()) / 2.0;
        // U1 counts pairs with x > y: below half, a's values tend to be the smaller ones.
        int dir = m.u1 < half ? 1 : m.u1 > half ? -1 : 0;
        if (info[f].better == sim::Better::kHigher) dir = -dir;
        pairs.push_back({a, b, m.p, dir});
      }
    record(info[f].column, pairs);
  }
}

}  // namespace

std::vector<SummaryRow> summarise(const BenchConfig& config, const std::vector<RunRow>& rows) {
  std::vector<SummaryRow> out;
  const auto& info = sim::runFigures();
  for (const auto& s : config.scenarios) {
    const std::size_t first = out.size();
    // Per row: the values the pairwise tests use (path figures over collision-free paths only).
    std::vector<std::array<std::vector<double>, kFigureCount>> compared;
    for (const auto& p : config.planners) {
      SummaryRow row;
      row.scenario = s.name;
      row.planner = p.id;
      row.planner_type = p.type;
      row.planner_params = p.paramsText();
      std::array<std::vector<double>, kFigureCount> values, tested;
      const auto& plugin_metrics = sim::MetricRegistry::instance().all();
      std::vector<std::vector<double>> plugin_values(plugin_metrics.size());
      for (const auto& r : rows) {
        if (r.scenario != s.name || r.planner != p.id) continue;
        ++row.runs;
        row.successes += r.success ? 1 : 0;
        row.errors += r.status == "error" ? 1 : 0;
        row.timeouts += r.status == "timeout" ? 1 : 0;
        row.solved += (r.plan_status == "exact" || r.plan_status == "approximate") ? 1 : 0;
        row.valid += validRun(r) ? 1 : 0;
        row.collided += pathCollides(r) ? 1 : 0;
        for (RunFigure f : runsCsvFigures()) {
          if (!std::isfinite(r.fig[f])) continue;
          values[f].push_back(r.fig[f]);
          if (!pathCollides(r)) tested[f].push_back(r.fig[f]);
        }
        for (std::size_t k = 0; k < plugin_values.size() && k < r.plugin.size(); ++k)
          if (std::isfinite(r.plugin[k])) plugin_values[k].push_back(r.plugin[k]);
      }
      for (std::vector<double>& v : plugin_values) row.plugin.push_back(summariseValues(std::move(v)));
      if (row.runs > 0) {
        row.success_rate = static_cast<double>(row.successes) / static_cast<double>(row.runs);
        row.success_ci = wilsonInterval(row.successes, row.runs);
      }
      for (RunFigure f : runsCsvFigures()) {
        row.fig[f] = summariseValues(values[f]);
        row.median_ci[f] = bootstrapMedianInterval(values[f], cellSeed(s.name, p.id, info[f].column));
      }
      compared.push_back(std::move(tested));
      out.push_back(std::move(row));
    }
    // Best per column within the scenario, among the rows allowed to rank in it.
    auto mark = [&](auto get, bool higher, auto eligible, auto set) {
      std::size_t candidates = 0;
      bool any_eligible = false;
      double best = higher ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      for (std::size_t i = first; i < out.size(); ++i) {
        const double v = get(out[i]);
        if (std::isnan(v)) continue;
        ++candidates;
        if (!eligible(out[i])) continue;
        any_eligible = true;
        best = higher ? std::max(best, v) : std::min(best, v);
      }
      if (candidates < 2 || !any_eligible) return;
      for (std::size_t i = first; i < out.size(); ++i) {
        const double v = get(out[i]);
        if (eligible(out[i]) && !std::isnan(v) && std::abs(v - best) <= 1e-12 * std::max(1.0, std::abs(best)))
          set(out[i]);
      }
    };
    // A row's rate and medians count every run, so a row with a path through an obstacle on any seed
    // ranks in no column (the best path length is the shortest collision-free one, and a t_enter95
    // or a rate made of runs through walls is not a result).
    auto ranks = [](const SummaryRow& r) { return r.ranks(); };
    mark([](const SummaryRow& r) { return r.success_rate; }, true,
         [](const SummaryRow& r) { return r.ranks() && r.success_rate > 0.0; },
         [](SummaryRow& r) { r.best_success = true; });
    for (RunFigure f : runsCsvFigures()) {
      auto set = [f](SummaryRow& r) { r.best[f] = true; };
      auto get = [f](const SummaryRow& r) { return r.fig[f].median; };
      mark(get, info[f].better == sim::Better::kHigher, ranks, set);
    }
    comparePlanners(out, first, compared);
  }
  return out;
}

namespace {

// "success_rate:straight,ompl_prm;t_enter95_s:straight": the planners this row is significantly
// better than, per compared column.
std::string betterThanText(const SummaryRow& r, const char* column_sep, const char* list_sep, bool short_names) {
  const auto& info = sim::runFigures();
  std::vector<std::pair<std::string, std::string>> columns{{"success_rate", "success"}};
  for (RunFigure f : comparedFigures()) {
    std::string c = info[f].column;
    columns.push_back({c, c.substr(0, c.rfind('_'))});
  }
  std::string out;
  for (const auto& [column, name] : columns) {
    std::string list;
    for (const PairTest& t : r.tests)
      if (t.column == column && t.significantlyBetter()) list += (list.empty() ? "" : list_sep) + t.other;
    if (list.empty()) continue;
    if (!out.empty()) out += column_sep;
    out += (short_names ? name : column) + ": " + list;
  }
  return out;
}

std::string interval(const Interval& i, bool integer) {
  if (std::isnan(i.lo)) return "";
  return "[" + shortNumber(i.lo, integer) + ", " + shortNumber(i.hi, integer) + "]";
}

// A rate interval in whole percent, as the rates themselves.
std::string percentInterval(const Interval& i) {
  if (std::isnan(i.lo)) return "";
  return "[" + percent(i.lo) + ", " + percent(i.hi) + "]";
}

}  // namespace

void writeSummaryCsv(const std::string& path, const std::vector<SummaryRow>& summary) {
  const auto& info = sim::runFigures();
  std::ostringstream out;
  out << "scenario,planner,planner_type,planner_params,runs,successes,success_rate,success_ci_lo,success_ci_hi,"
         "solved,errors,timeouts,valid,path_collisions,invalid";
  for (RunFigure f : runsCsvFigures())
    out << "," << info[f].column << "_median," << info[f].column << "_iqr," << info[f].column << "_n,"
        << info[f].column << "_median_ci_lo," << info[f].column << "_median_ci_hi";
  for (const sim::MetricType& m : sim::MetricRegistry::instance().all()) {
    const std::string c = sim::finalColumn(m);
    out << "," << c << "_median," << c << "_iqr," << c << "_n";
  }
  out << ",best,better_than\n";
  for (const auto& r : summary) {
    out << csvField(r.scenario) << "," << csvField(r.planner) << "," << csvField(r.planner_type) << ","
        << csvField(r.planner_params) << "," << r.runs << "," << r.successes << "," << formatNumber(r.success_rate)
        << "," << formatNumber(r.success_ci.lo) << "," << formatNumber(r.success_ci.hi) << "," << r.solved << ","
        << r.errors << "," << r.timeouts << "," << r.valid << "," << r.collided << "," << (r.invalid() ? 1 : 0);
    std::string best = r.best_success ? "success_rate" : "";
    for (RunFigure f : runsCsvFigures()) {
      out << "," << formatNumber(r.fig[f].median) << "," << formatNumber(r.fig[f].iqr()) << "," << r.fig[f].n << ","
          << formatNumber(r.median_ci[f].lo) << "," << formatNumber(r.median_ci[f].hi);
      if (r.best[f]) {
        if (!best.empty()) best += ';';
        best += info[f].column;
      }
    }
    for (const FigureSummary& fs : r.plugin)
      out << "," << formatNumber(fs.median) << "," << formatNumber(fs.iqr()) << "," << fs.n;
    out << "," << best << "," << csvField(betterThanText(r, ";", " ", false)) << "\n";
  }
  writeText(path, out.str());
}

// The statistics and the marks, stated under every table.
const char* const kMethods =
    "Methods: success = successes/runs with the Wilson 95% score interval in brackets; figures = median over "
    "the runs where the figure exists, [percentile-bootstrap 95% interval of the median: 2000 resamples, "
    "seeded per cell]. *Better than*: two-sided Fisher's exact test (success) and Mann-Whitney U test "
    "(t_enter95 and path length, over the runs with collision-free paths), Holm-corrected over the scenario's "
    "planner pairs per column, adjusted p < 0.05. **Bold** and *better than*: only for a planner with a valid "
    "run none of whose paths crosses an obstacle. "
    "\xe2\x9c\x97 invalid: no run met the success rule with a collision-free path (never bold).";

void writeSummaryMarkdown(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary,
                          std::size_t expected_runs, std::size_t present_runs) {
  const auto& info = sim::runFigures();
  const std::string kInvalid = " \xe2\x9c\x97";  // U+2717 ballot x
  std::ostringstream out;
  out << "# Benchmark `" << config.name << "` (swarmform " << SWARMFORM_VERSION << ")\n\n";
  out << present_runs << " of " << expected_runs << " runs: " << config.scenarios.size()
      << (config.scenarios.size() == 1 ? " scenario x " : " scenarios x ") << config.planners.size() << " planners x "
      << config.seeds.size() << (config.seeds.size() == 1 ? " seed. " : " seeds. ");
  out << "Cells: median [bootstrap 95% interval] over the runs where the figure exists; **bold**: best of the "
         "scenario; \xe2\x9c\x97: invalid (below each table). Wall-clock columns (plan time, wall) depend on the "
         "machine.\n\n";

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
          std::string cell = percent(r.success_rate);
          if (r.best_success) cell = "**" + cell + "**";
          if (r.runs > 0) cell += " " + percentInterval(r.success_ci) + " n=" + std::to_string(r.runs);
          if (r.invalid()) cell += kInvalid;
          out << " " << cell << " |";
        }
    out << "\n";
  }
  out << "\nSuccess rate [Wilson 95% interval] of n runs. " << kMethods << "\n\n";

  for (const auto& s : config.scenarios) {
    out << "## " << s.name << "\n\n";
    out << "`" << fs::path(s.file).filename().string() << "`, simulated " << formatNumber(s.time_limit_s)
        << " s, success: " << s.success.describe() << ".\n\n";
    out << "| planner | type | success |";
    for (RunFigure f : runsCsvFigures()) out << " " << info[f].label << " |";
    const auto& plugin_metrics = sim::MetricRegistry::instance().all();
    for (const sim::MetricType& m : plugin_metrics)
      out << " " << m.name << (m.unit.empty() ? "" : " (" + m.unit + ")") << " |";
    out << " better than |\n|---|---|---|";
    for (std::size_t i = 0; i < runsCsvFigures().size() + plugin_metrics.size(); ++i) out << "---|";
    out << "---|\n";
    for (const auto& r : summary) {
      if (r.scenario != s.name) continue;
      std::string succ =
          percent(r.success_rate) + " (" + std::to_string(r.successes) + "/" + std::to_string(r.runs) + ")";
      if (r.best_success) succ = "**" + succ + "**";
      if (r.runs > 0) succ += " " + percentInterval(r.success_ci);
      if (r.errors + r.timeouts > 0)
        succ += ", " + std::to_string(r.errors) + " err, " + std::to_string(r.timeouts) + " t/o";
      if (r.collided > 0) succ += ", " + std::to_string(r.collided) + " paths collide";
      out << "| " << r.planner << (r.invalid() ? kInvalid : "") << " | " << r.planner_type << " | " << succ << " |";
      for (RunFigure f : runsCsvFigures()) {
        const FigureSummary& fs = r.fig[f];
        const bool integer = info[f].kind == sim::FigureKind::kInteger;
        std::string cell = fs.n == 0 ? "-" : shortNumber(fs.median, integer);
        if (r.best[f]) cell = "**" + cell + "**";
        const Interval& ci = r.median_ci[f];
        // An interval at rounding-noise width (1e-16 between identical runs) is a point: not printed.
        if (fs.n > 1 && std::abs(ci.hi - ci.lo) > 1e-9 * std::max(1.0, std::abs(fs.median)))
          cell += " " + interval(ci, integer);
        out << " " << cell << " |";
      }
      for (std::size_t k = 0; k < plugin_metrics.size(); ++k) {
        const bool have = k < r.plugin.size() && r.plugin[k].n > 0;
        out << " " << (have ? shortNumber(r.plugin[k].median, false) : std::string("-")) << " |";
      }
      const std::string better = betterThanText(r, "; ", ", ", true);
      out << " " << (better.empty() ? "-" : better) << " |\n";
    }
    out << "\n" << kMethods << "\n\n";
  }
  writeText(path, out.str());
}

void writeSummaryJson(const std::string& path, const BenchConfig& config, const std::vector<SummaryRow>& summary) {
  const auto& info = sim::runFigures();
  auto ci = [](const Interval& i) { return json::array({i.lo, i.hi}); };
  json j;
  j["version"] = SWARMFORM_VERSION;
  j["bench"] = config.name;
  j["config"] = configJson(config, true);
  j["methods"] = {{"success_ci", "Wilson score 95%"},
                  {"median_ci", "percentile bootstrap 95%, 2000 resamples, seeded per cell"},
                  {"success_test", "Fisher exact, two-sided"},
                  {"figure_test", "Mann-Whitney U, two-sided (exact without ties and a sample <= 8, else normal "
                                  "with tie and continuity correction)"},
                  {"correction", "Holm over the scenario's planner pairs per column"},
                  {"alpha", 0.05},
                  {"valid_run", "met the success rule and its path does not cross an obstacle"}};
  json scenarios = json::array();
  for (const auto& s : config.scenarios) {
    json planners = json::array();
    for (const auto& r : summary) {
      if (r.scenario != s.name) continue;
      json figs = json::object();
      json best = json::array();
      if (r.best_success) best.push_back("success_rate");
      for (RunFigure f : runsCsvFigures()) {
        json fj = figureJson(r.fig[f]);
        fj["median_ci"] = ci(r.median_ci[f]);
        figs[info[f].column] = fj;
        if (r.best[f]) best.push_back(info[f].column);
      }
      const auto& plugin_metrics = sim::MetricRegistry::instance().all();
      for (std::size_t k = 0; k < plugin_metrics.size() && k < r.plugin.size(); ++k)
        figs[sim::finalColumn(plugin_metrics[k])] = figureJson(r.plugin[k]);
      json tests = json::array();
      for (const PairTest& t : r.tests)
        tests.push_back({{"column", t.column},
                         {"other", t.other},
                         {"p", t.p},
                         {"p_holm", t.p_holm},
                         {"better", t.direction > 0},
                         {"significant", t.p_holm < 0.05}});
      planners.push_back({{"planner", r.planner},
                          {"type", r.planner_type},
                          {"params", r.planner_params},
                          {"runs", r.runs},
                          {"successes", r.successes},
                          {"success_rate", r.success_rate},
                          {"success_ci", ci(r.success_ci)},
                          {"solved", r.solved},
                          {"errors", r.errors},
                          {"timeouts", r.timeouts},
                          {"valid", r.valid},
                          {"path_collisions", r.collided},
                          {"invalid", r.invalid()},
                          {"figures", figs},
                          {"best", best},
                          {"comparisons", tests}});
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
        bs.axis_unit = s.at("axis").value("unit", std::string());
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
  writeAxisReports(config, summary, out_dir, options.plots ? options.plot_formats : std::vector<std::string>{});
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
  auto stemOf = [&](RunFigure f) {
    const std::string column = info[f].column;
    return column.substr(0, column.rfind('_'));  // drop the unit suffix
  };
  auto summaryOf = [&](const std::string& scenario, const std::string& planner) -> const SummaryRow* {
    for (const SummaryRow& r : summary)
      if (r.scenario == scenario && r.planner == planner) return &r;
    return nullptr;
  };
  const std::string invalid_note = "\xe2\x9c\x97 invalid: no run met the success rule with a collision-free path";
  // Scenarios of a sweep axis are drawn against the axis (sweep_axis.h), not one by one.
  std::vector<const BenchScenario*> drawn;
  for (const auto& s : config.scenarios)
    if (s.axis_key.empty()) drawn.push_back(&s);
  for (const BenchScenario* sp : drawn) {
    const BenchScenario& s = *sp;
    std::vector<std::string> labels;
    std::vector<double> rates;
    report::CategoryMarks marks;
    marks.invalid_note = invalid_note;
    marks.caption = "error bars: Wilson 95% interval; n = runs";
    std::array<std::vector<std::vector<double>>, kFigureCount> values;
    bool any = false;
    for (const auto& p : config.planners) {
      const SummaryRow* sr = summaryOf(s.name, p.id);
      // A planner with a valid run whose path crosses an obstacle on other seeds is not invalid (no
      // ✗), but those runs are in its boxes and bar: said on its label, as the table says it.
      if (sr && !sr->invalid() && sr->collided > 0)
        labels.push_back(p.id + " (" + std::to_string(sr->collided) + "/" + std::to_string(sr->runs) +
                         " paths collide)");
      else
        labels.push_back(p.id);
      std::array<std::vector<double>, kFigureCount> v;
      for (const auto& r : rows) {
        if (r.scenario != s.name || r.planner != p.id) continue;
        for (RunFigure f : boxed) v[f].push_back(r.fig[f]);
      }
      const std::size_t n = sr ? sr->runs : 0;
      any = any || n > 0;
      rates.push_back(n ? sr->success_rate : 0.0);
      marks.lo.push_back(n ? sr->success_ci.lo : kNaN);
      marks.hi.push_back(n ? sr->success_ci.hi : kNaN);
      marks.n.push_back(n);
      marks.invalid.push_back(sr && sr->invalid());
      for (RunFigure f : boxed) values[f].push_back(std::move(v[f]));
    }
    if (!any) continue;
    const std::string stem = safeFileName(s.name);
    report::CategoryMarks box_marks;
    box_marks.invalid = marks.invalid;
    box_marks.invalid_note = invalid_note;
    box_marks.caption = "box: quartiles, line: median, whiskers: 1.5 IQR; n = runs with the figure";
    for (const std::string& format : options.plot_formats) {
      const std::string ext = "." + format;
      for (RunFigure f : boxed) {
        // Plan times span orders of magnitude (the straight line in microseconds, RRT* in tenths of a
        // second): a log axis when they do, so the fast planners are not a flat line at 0.
        const bool log_y = f == kPlanTime && report::wantsLogAxis(values[f]);
        drawBoxPlot((plots / (stem + "_" + stemOf(f) + "_by_planner" + ext)).string(),
                    s.name + ": " + info[f].label + " per planner", info[f].label, labels, values[f], log_y, box_marks);
      }
      drawBarChart((plots / (stem + "_success_by_planner" + ext)).string(),
                   s.name + ": success rate (" + s.success.describe() + ")", "success rate", labels, rates, 1.0, marks);
    }
  }
  // Overviews: every drawn scenario x planner in one figure per metric, planners in the palette's order.
  if (!drawn.empty()) {
    report::GroupedChart success;
    success.title = config.name + ": success rate by scenario and planner";
    success.caption = "bars: success rate, error bars: Wilson 95% interval, n = " +
                      std::to_string(config.seeds.size()) + " seeds per bar";
    success.y_label = "success rate";
    success.bars = true;
    success.y_min = 0.0;
    success.y_max = 1.0;
    success.invalid_note = invalid_note;
    for (const auto& p : config.planners) success.series.push_back(p.id);
    std::array<report::GroupedChart, kFigureCount> medians;
    for (RunFigure f : boxed) {
      medians[f] = success;
      medians[f].title = config.name + ": " + info[f].label + " by scenario and planner";
      medians[f].caption = "markers: median over the runs with the figure, error bars: bootstrap 95% interval";
      medians[f].y_label = info[f].label;
      medians[f].bars = false;
      medians[f].y_min = medians[f].y_max = kNaN;
    }
    for (const BenchScenario* s : drawn) {
      success.groups.push_back(s->name);
      success.points.emplace_back();
      for (RunFigure f : boxed) {
        medians[f].groups.push_back(s->name);
        medians[f].points.emplace_back();
      }
      std::vector<double> plan_times;
      for (const auto& p : config.planners) {
        const SummaryRow* r = summaryOf(s->name, p.id);
        report::IntervalPoint pt;
        if (r && r->runs > 0) pt = {r->success_rate, r->success_ci.lo, r->success_ci.hi, r->runs, r->invalid()};
        success.points.back().push_back(pt);
        for (RunFigure f : boxed) {
          report::IntervalPoint m;
          if (r && r->fig[f].n > 0)
            m = {r->fig[f].median, r->median_ci[f].lo, r->median_ci[f].hi, r->fig[f].n, r->invalid()};
          medians[f].points.back().push_back(m);
        }
      }
    }
    for (RunFigure f : boxed) {
      if (f != kPlanTime) continue;
      std::vector<std::vector<double>> all{{}};
      for (const auto& row : medians[f].points)
        for (const auto& m : row) all[0].push_back(m.value);
      medians[f].log_y = report::wantsLogAxis(all);
    }
    for (const std::string& format : options.plot_formats) {
      const std::string ext = "." + format;
      report::drawGroupedChart((plots / ("success_by_scenario" + ext)).string(), success);
      for (RunFigure f : boxed)
        report::drawGroupedChart((plots / (stemOf(f) + "_by_scenario" + ext)).string(), medians[f]);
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
