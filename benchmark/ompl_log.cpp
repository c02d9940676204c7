#include "benchmark/ompl_log.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "benchmark/runs_csv.h"
#include "core/csv.h"

namespace swarmform::benchmark {

namespace {

namespace fs = std::filesystem;
using core::formatNumber;

// Fixed enum orders (the integer stored in SQLite is the position).
const std::vector<std::string> kPlanStatus = {"exact",        "approximate", "timeout",   "invalid_start",
                                              "invalid_goal", "no_path",     "cancelled", "none"};
const std::vector<std::string> kRunStatus = {"ok", "error", "timeout"};

std::string enumIndex(const std::vector<std::string>& values, const std::string& v) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] == v) return std::to_string(i);
  return "";  // unknown -> NULL
}

std::string boolText(bool b) { return b ? "1" : "0"; }

std::string integerText(double v) {
  if (!std::isfinite(v)) return "";
  return std::to_string(static_cast<long long>(std::llround(v)));
}

// Names and values must stay on one line and free of the format's separators.
std::string clean(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == ';' || c == '|') c = ' ';
  return s;
}

struct Property {
  std::string name;  // "time REAL"
  std::function<std::string(const RunRow&)> value;
};

// The figures with an OMPL property (sim/metric_table.h), then the run's other properties, in
// name order as the OMPL log has always listed them; the scenario enum last.
std::vector<Property> runProperties(const std::vector<std::string>& scenario_enum) {
  std::vector<Property> props;
  for (RunFigure f : runsCsvFigures()) {
    const sim::RunFigureInfo& info = sim::runFigures()[f];
    if (!info.ompl_property) continue;
    if (info.kind == sim::FigureKind::kInteger)
      props.push_back(
          {std::string(info.ompl_property) + " INTEGER", [f](const RunRow& r) { return integerText(r.fig[f]); }});
    else
      props.push_back(
          {std::string(info.ompl_property) + " REAL", [f](const RunRow& r) { return formatNumber(r.fig[f]); }});
  }
  props.push_back({"run_status ENUM", [](const RunRow& r) { return enumIndex(kRunStatus, r.status); }});
  props.push_back({"seed INTEGER", [](const RunRow& r) { return std::to_string(r.seed); }});
  // Solved: an exact or approximate plan whose path is collision-free (a path through an obstacle,
  // e.g. the straight baseline's, has a negative clearance and is never solved).
  props.push_back({"solved BOOLEAN", [](const RunRow& r) { return boolText(omplSolved(r)); }});
  props.push_back({"status ENUM", [](const RunRow& r) {
                     return enumIndex(kPlanStatus, r.plan_status.empty() ? "none" : r.plan_status);
                   }});
  props.push_back({"success BOOLEAN", [](const RunRow& r) { return boolText(r.success); }});
  std::sort(props.begin(), props.end(), [](const Property& a, const Property& b) { return a.name < b.name; });
  if (!scenario_enum.empty())
    props.push_back(
        {"scenario ENUM", [scenario_enum](const RunRow& r) { return enumIndex(scenario_enum, r.scenario); }});
  return props;
}

}  // namespace

bool omplSolved(const RunRow& r) {
  const bool planned = r.plan_status == "exact" || r.plan_status == "approximate";
  return planned && !(r.fig[kClearance] < 0.0);  // NaN / inf (no obstacles): nothing to collide with
}

std::string seedListText(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(seeds[i]);
    if (j > i) {
      out += j == i + 1 ? ',' : '-';
      out += std::to_string(seeds[j]);
    }
    i = j + 1;
  }
  return out.empty() ? std::string("0") : out;
}

std::vector<std::string> omplRunPropertyNames(const std::vector<std::string>& scenario_enum) {
  std::vector<std::string> names;
  for (const Property& p : runProperties(scenario_enum)) names.push_back(p.name);
  return names;
}

namespace {

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == 0) return "UNKNOWN";
  std::string s = buf;
  for (char& c : s)
    if (c == ' ') c = '_';
  return s;
}

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

}  // namespace

std::string safeFileName(const std::string& name) {
  std::string s = name.empty() ? std::string("unnamed") : name;
  for (char& c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!ok) c = '_';
  }
  if (s.find_first_not_of('.') == std::string::npos) s.assign(s.size(), '_');
  return s;
}

std::string omplLogText(const std::string& experiment, const BenchConfig& config, const std::vector<RunRow>& rows,
                        bool scenario_property) {
  std::vector<std::string> scenario_enum;
  if (scenario_property)
    for (const auto& s : config.scenarios) scenario_enum.push_back(clean(s.name));
  const std::vector<Property> props = runProperties(scenario_enum);

  // Scenarios present in these rows (for the experiment properties and the setup text).
  std::vector<const BenchScenario*> scenarios;
  for (const auto& s : config.scenarios)
    for (const auto& r : rows)
      if (r.scenario == s.name) {
        scenarios.push_back(&s);
        break;
      }

  double total = 0.0;
  for (const auto& r : rows)
    if (std::isfinite(r.fig[kSimWall])) total += r.fig[kSimWall];

  std::ostringstream out;
  out << "swarmform version " << SWARMFORM_VERSION << "\n";
  out << "Experiment " << clean(experiment) << "\n";
  if (scenarios.size() == 1) {
    const BenchScenario& s = *scenarios.front();
    out << "3 experiment properties\n";
    out << "sim_time_limit REAL = " << formatNumber(s.time_limit_s) << "\n";
    out << "success_within REAL = " << formatNumber(s.success.within_s) << "\n";
    out << "success_entering REAL = " << formatNumber(s.success.entering) << "\n";
  } else {
    out << "0 experiment properties\n";
  }
  out << "Running on " << hostName() << "\n";
  out << "Starting at " << nowIso() << "\n";
  out << "<<<|\n";
  out << "swarmform bench '" << clean(config.name) << "' (config " << clean(config.file) << ")\n";
  for (const BenchScenario* s : scenarios)
    out << "scenario " << clean(s->name) << ": " << clean(s->file) << ", time limit " << formatNumber(s->time_limit_s)
        << " s, success: " << clean(s->success.describe()) << "\n";
  out << "seeds " << seedListText(config.seeds) << ", one per run (each run's seed is its seed property)\n";
  out << "total time: the sum of the runs' wall times (runs may have run in parallel)\n";
  out << "|>>>\n";
  out << "<<<|\n" << std::thread::hardware_concurrency() << " hardware threads\n|>>>\n";
  // The format has one seed token; a sweep states its whole seed list there ("1-5", "1,3,7-9").
  out << seedListText(config.seeds) << " is the random seed\n";
  out << formatNumber(config.wall_limit_s) << " seconds per run\n";
  out << "0 MB per run\n";
  out << config.seeds.size() * (scenario_property ? std::max<std::size_t>(1, scenarios.size()) : 1)
      << " runs per planner\n";
  out << formatNumber(total) << " seconds spent to collect the data\n";
  out << (scenario_property ? 3 : 2) << " enum types\n";
  auto writeEnum = [&](const std::string& name, const std::vector<std::string>& values) {
    out << name;
    for (const auto& v : values) out << "|" << v;
    out << "\n";
  };
  writeEnum("status", kPlanStatus);
  writeEnum("run_status", kRunStatus);
  if (scenario_property) writeEnum("scenario", scenario_enum);

  // Planner blocks in config order, with the planners that have rows.
  std::vector<const BenchPlanner*> planners;
  for (const auto& p : config.planners)
    for (const auto& r : rows)
      if (r.planner == p.id) {
        planners.push_back(&p);
        break;
      }
  out << planners.size() << " planners\n";
  for (const BenchPlanner* p : planners) {
    std::vector<const RunRow*> runs;
    for (const auto& r : rows)
      if (r.planner == p->id) runs.push_back(&r);
    out << clean(p->id) << "\n";
    std::map<std::string, std::string> common;
    common["planner_type"] = p->type;
    for (const auto& [k, v] : p->params) common[k] = v;
    if (p->time_budget_s > 0) common["time_budget_s"] = formatNumber(p->time_budget_s);
    out << common.size() << " common properties\n";
    for (const auto& [k, v] : common) out << clean(k) << " = " << clean(v) << "\n";
    out << props.size() << " properties for each run\n";
    for (const auto& prop : props) out << prop.name << "\n";
    out << runs.size() << " runs\n";
    for (const RunRow* r : runs) {
      for (const auto& prop : props) out << prop.value(*r) << "; ";
      out << "\n";
    }
    bool any_progress = false;
    for (const RunRow* r : runs) any_progress = any_progress || !r->progress.empty();
    if (any_progress) {
      out << 1 + sim::kProgressMetrics.size() << " progress properties for each run\n";
      out << "time REAL\n";
      for (sim::StepMetric m : sim::kProgressMetrics) out << sim::stepMetrics()[m].column << " REAL\n";
      out << runs.size() << " runs\n";
      for (const RunRow* r : runs) {
        for (const ProgressSample& sample : r->progress) {
          for (double v : sample) out << formatNumber(v) << ",";
          out << ";";
        }
        out << "\n";
      }
    }
    out << ".\n";
  }
  return out.str();
}

void writeOmplLogs(const std::string& out_dir, const BenchConfig& config, const std::vector<RunRow>& rows) {
  auto write = [](const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text)) throw std::runtime_error("cannot write '" + path.string() + "'");
  };
  write(fs::path(out_dir) / "results.log", omplLogText(config.name, config, rows, true));
  const fs::path dir = fs::path(out_dir) / "ompl";
  std::error_code ec;
  fs::create_directories(dir, ec);
  for (const auto& s : config.scenarios) {
    std::vector<RunRow> subset;
    for (const auto& r : rows)
      if (r.scenario == s.name) subset.push_back(r);
    if (subset.empty()) continue;
    write(dir / (safeFileName(s.name) + ".log"), omplLogText(s.name, config, subset, false));
  }
}

}  // namespace swarmform::benchmark
