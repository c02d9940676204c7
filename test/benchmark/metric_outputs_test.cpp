// Adding a run figure is one table entry and its compute function (sim/metric_table.h): runs.csv,
// the OMPL log's run properties, summary.csv / summary.md / summary.json all take their metric
// columns from the table, in its order. Each output is rebuilt here from the table alone and compared;
// the literal headers pin today's bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "benchmark/ompl_log.h"
#include "benchmark/runs_csv.h"
#include "benchmark/sweep_tables.h"
#include "core/csv.h"
#include "core/error.h"
#include "sim/metric_table.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> tableColumns() {
  std::vector<std::string> out;
  for (const sim::RunFigureInfo& f : sim::runFigures())
    if (f.column) out.push_back(f.column);
  return out;
}

std::string firstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

BenchConfig oneByOne() {
  BenchConfig c;
  c.name = "t";
  c.seeds = {1};
  BenchScenario s;
  s.name = "s";
  s.file = "s.yaml";
  c.scenarios = {s};
  BenchPlanner p;
  p.id = "p";
  p.type = "grid_astar";
  c.planners = {p};
  return c;
}

TEST(MetricOutputs, RunsCsvColumnsAreTheTable) {
  EXPECT_EQ(runsCsvFigures().size(), tableColumns().size());
  std::vector<std::string> expected = {"run",      "seed",    "planner", "planner_type", "planner_params",
                                       "scenario", "version", "status",  "plan_status"};
  for (RunFigure f : runsCsvFigures()) {
    expected.push_back(sim::runFigures()[f].column);
    if (f == kSmoothness) expected.push_back("success");
  }
  expected.push_back("error");
  EXPECT_EQ(runColumns(), expected);
  EXPECT_EQ(runCsvHeader(),
            "run,seed,planner,planner_type,planner_params,scenario,version,status,plan_status,plan_time_s,"
            "path_length_m,path_clearance_m,waypoints,smoothness_rad,success,t_enter95_s,t_cover95_s,final_coverage,"
            "final_entering,final_uniformity,collisions,min_separation_m,transit_s,sim_wall_s,error");
  // A row has one field per column, and each figure lands in its own column.
  RunRow r;
  for (RunFigure f : runsCsvFigures()) r.fig[f] = 100.0 + static_cast<double>(f);
  std::vector<std::string> fields;
  ASSERT_TRUE(core::splitCsvLine(toCsvLine(r), fields));
  ASSERT_EQ(fields.size(), expected.size());
  for (RunFigure f : runsCsvFigures()) {
    const auto at = std::find(expected.begin(), expected.end(), sim::runFigures()[f].column) - expected.begin();
    EXPECT_EQ(fields[static_cast<std::size_t>(at)], core::formatNumber(100.0 + static_cast<double>(f)));
  }
}

TEST(MetricOutputs, OmplRunPropertiesAreTheTableAndTheFixedOnes) {
  std::vector<std::string> expected = {"run_status ENUM", "seed INTEGER", "solved BOOLEAN", "status ENUM",
                                       "success BOOLEAN"};
  for (const sim::RunFigureInfo& f : sim::runFigures())
    if (f.ompl_property)
      expected.push_back(std::string(f.ompl_property) + (f.kind == sim::FigureKind::kInteger ? " INTEGER" : " REAL"));
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(omplRunPropertyNames({}), expected);
  expected.push_back("scenario ENUM");
  EXPECT_EQ(omplRunPropertyNames({"a", "b"}), expected);
  EXPECT_EQ(core::joined(omplRunPropertyNames({}), "|"),
            "collisions INTEGER|final_coverage REAL|final_entering REAL|final_uniformity REAL|min_separation REAL|"
            "run_status ENUM|seed INTEGER|sim_wall_time REAL|solution_clearance REAL|solution_length REAL|"
            "solution_smoothness REAL|solution_waypoints INTEGER|solved BOOLEAN|status ENUM|success BOOLEAN|"
            "t_cover95 REAL|t_enter95 REAL|time REAL|transit_time REAL");
  // The log lists them, and every run line has one value per property.
  const BenchConfig c = oneByOne();
  RunRow r;
  r.scenario = "s";
  r.planner = "p";
  const std::string log = omplLogText("t", c, {r}, false);
  std::ostringstream block;
  block << omplRunPropertyNames({}).size() << " properties for each run\n";
  for (const auto& name : omplRunPropertyNames({})) block << name << "\n";
  EXPECT_NE(log.find(block.str()), std::string::npos) << log;
}

TEST(MetricOutputs, SweepTablesHaveOneColumnPerTableFigure) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_metric_outputs_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const BenchConfig c = oneByOne();
  RunRow r;
  r.scenario = "s";
  r.planner = "p";
  const std::vector<SummaryRow> summary = summarise(c, {r});

  writeSummaryCsv((dir / "summary.csv").string(), summary);
  std::string csv = "scenario,planner,planner_type,planner_params,runs,successes,success_rate,success_ci_lo,"
                    "success_ci_hi,solved,errors,timeouts,valid,path_collisions,invalid";
  for (const auto& col : tableColumns())
    csv += "," + col + "_median," + col + "_iqr," + col + "_n," + col + "_median_ci_lo," + col + "_median_ci_hi";
  EXPECT_EQ(firstLine(dir / "summary.csv"), csv + ",best,better_than");

  writeSummaryMarkdown((dir / "summary.md").string(), c, summary, 1, 1);
  std::string md = "| planner | type | success |";
  for (RunFigure f : runsCsvFigures()) md += std::string(" ") + sim::runFigures()[f].label + " |";
  md += " better than |";
  std::ifstream in(dir / "summary.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(md + "\n"), std::string::npos) << text.str();

  writeSummaryJson((dir / "summary.json").string(), c, summary);
  std::ifstream js(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j["scenarios"][0]["planners"][0]["figures"].items()) keys.push_back(k);
  std::vector<std::string> columns = tableColumns();
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(keys, columns);
  fs::remove_all(dir);
}

// The tables are the only place that names a run figure: no writer in sim/, report/ or benchmark/
// spells a figure's column, summary key or OMPL property as a string literal of its own.
TEST(MetricOutputs, OnlyTheTableNamesRunFigures) {
  const fs::path root(SWARMFORM_SOURCE_DIR);
  std::vector<std::string> names;
  for (const sim::RunFigureInfo& f : sim::runFigures()) {
    if (f.column) names.push_back(f.column);
    if (f.ompl_property) names.push_back(f.ompl_property);
    // Top-level summary keys (a nested key's leaf, e.g. final's "coverage", is also a success-rule key).
    if (f.summary_key && std::string(f.summary_key).rfind('/') == 0) names.push_back(f.summary_key + 1);
  }
  // summary.json's plan.waypoints is the plan record's vertex count, written with the plan.
  const std::set<std::pair<std::string, std::string>> allowed = {{"report/outputs.cpp", "waypoints"}};
  std::size_t scanned = 0;
  for (const char* dir : {"sim", "report", "benchmark"}) {
    for (const auto& entry : fs::directory_iterator(root / dir)) {
      const std::string rel = std::string(dir) + "/" + entry.path().filename().string();
      const std::string ext = entry.path().extension().string();
      if ((ext != ".cpp" && ext != ".h") || rel == "sim/metric_table.cpp") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      ++scanned;
      for (const auto& name : names) {
        if (allowed.count({rel, name})) continue;
        EXPECT_EQ(text.str().find("\"" + name + "\""), std::string::npos) << rel << " names \"" << name << "\"";
      }
    }
  }
  EXPECT_GT(scanned, 20u);
}

TEST(MetricOutputs, ProgressColumnsAreTheTables) {
  std::string header = "run,t";
  for (sim::StepMetric m : sim::kProgressMetrics) header += std::string(",") + sim::stepMetrics()[m].column;
  EXPECT_EQ(progressCsvHeader(), header);
  EXPECT_EQ(progressCsvHeader(), "run,t,entering,coverage");
  RunRow r;
  r.run = 7;
  r.progress = {{0.5, 0.25, 0.125}};
  EXPECT_EQ(progressCsvLines(r), "7,0.5,0.25,0.125\n");
  r.scenario = "s";
  r.planner = "p";
  const std::string log = omplLogText("t", oneByOne(), {r}, false);
  EXPECT_NE(log.find("3 progress properties for each run\ntime REAL\nentering REAL\ncoverage REAL\n1 runs\n"
                     "0.5,0.25,0.125,;\n"),
            std::string::npos)
      << log;
}

// A runs.csv written with a plugin metric, read (bench merge, --resume) without that plugin: refused
// with the column's name, not read on with the plugin's values dropped from the rewritten tables.
TEST(MetricOutputs, UnknownPluginMetricColumnIsRefused) {
  std::string header = runCsvHeader();
  const std::string tail = ",error";
  ASSERT_EQ(header.substr(header.size() - tail.size()), tail);
  header.insert(header.size() - tail.size(), ",final_spread");
  try {
    parseRunsCsv(header + "\n", "d/runs.csv");
    FAIL() << "a runs.csv with an unknown final_spread column was read";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("d/runs.csv:1"), std::string::npos) << what;
    EXPECT_NE(what.find("final_spread"), std::string::npos) << what;
    EXPECT_NE(what.find("--plugin"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(parseRunsCsv(runCsvHeader() + "\n", "d/runs.csv"));
}

}  // namespace
}  // namespace swarmform::benchmark
