// Benchmark tables: quartiles, best-value marking, summary files, and the OMPL log read back by OMPL's
// own ompl_benchmark_statistics into SQLite.
#include "benchmark/sweep_tables.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/ompl_log.h"

namespace swarmform::benchmark {
using namespace swarmform::core;
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_benchrep_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command, returns its stdout (and its exit status in `status`).
std::string capture(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  status = pclose(p);
  return out;
}

// Two scenarios x two planners x two seeds, with hand-picked figures.
BenchConfig smallConfig() {
  BenchConfig c;
  c.name = "small";
  c.file = "small.yaml";
  c.seeds = {1, 2};
  c.wall_limit_s = 60;
  BenchScenario a;
  a.name = "alpha";
  a.file = "alpha.yaml";
  a.time_limit_s = 20;
  a.success.within_s = 15;
  BenchScenario b = a;
  b.name = "beta";
  b.file = "beta.yaml";
  c.scenarios = {a, b};
  BenchPlanner p1;
  p1.id = "astar";
  p1.type = "grid_astar";
  p1.params = {{"resolution", "0.5"}};
  BenchPlanner p2;
  p2.id = "line";
  p2.type = "straight";
  c.planners = {p1, p2};
  return c;
}

std::vector<RunRow> smallRows(const BenchConfig& c) {
  std::vector<RunRow> rows;
  for (const RunSpec& spec : enumerateRuns(c)) {
    RunRow r = blankRow(c, spec);
    const bool astar = spec.planner == 0;
    r.plan_status = astar ? "exact" : (spec.scenario == 1 ? "no_path" : "exact");
    r.success = astar;
    r.fig[kPlanTime] = 0.01 * static_cast<double>(spec.seed);
    if (r.plan_status == "exact") {
      r.fig[kPathLength] = (astar ? 50.0 : 42.0) + static_cast<double>(spec.seed);  // medians 51.5 / 43.5
      r.fig[kClearance] = astar ? 1.5 : -0.5;
      r.fig[kWaypoints] = astar ? 5 : 2;
      r.fig[kSmoothness] = astar ? 1.0 : 0.0;
    }
    r.fig[kTEnter95] = astar ? 8.0 + static_cast<double>(spec.seed) : kNaN;
    r.fig[kFinalEntering] = astar ? 1.0 : 0.2;
    r.fig[kCollisions] = 0;
    r.fig[kSimWall] = 0.1;
    r.progress = {{0.0, 0.0, 0.0}, {0.5, 0.25, 0.125}, {1.0, 0.5, 0.25}};
    rows.push_back(r);
  }
  rows[3].status = "error";  // alpha / line / seed 2
  rows[3].error = "boom";
  return rows;
}

TEST(BenchSummary, QuartilesByLinearInterpolation) {
  const FigureSummary f = summariseValues({4, 1, kNaN, 3, 2});
  EXPECT_EQ(f.n, 4u);
  EXPECT_DOUBLE_EQ(f.median, 2.5);
  EXPECT_DOUBLE_EQ(f.q1, 1.75);
  EXPECT_DOUBLE_EQ(f.q3, 3.25);
  EXPECT_DOUBLE_EQ(f.iqr(), 1.5);
  const FigureSummary one = summariseValues({7});
  EXPECT_DOUBLE_EQ(one.median, 7);
  EXPECT_DOUBLE_EQ(one.iqr(), 0);
  EXPECT_EQ(summariseValues({kNaN}).n, 0u);
}

TEST(BenchSummary, RatesMediansAndBestMarks) {
  const BenchConfig c = smallConfig();
  const auto s = summarise(c, smallRows(c));
  ASSERT_EQ(s.size(), 4u);
  const SummaryRow& alpha_astar = s[0];
  const SummaryRow& alpha_line = s[1];
  const SummaryRow& beta_line = s[3];
  EXPECT_EQ(alpha_astar.scenario, "alpha");
  EXPECT_EQ(alpha_astar.planner, "astar");
  EXPECT_DOUBLE_EQ(alpha_astar.success_rate, 1.0);
  EXPECT_DOUBLE_EQ(alpha_line.success_rate, 0.0);
  EXPECT_EQ(alpha_line.errors, 1u);
  EXPECT_DOUBLE_EQ(alpha_astar.fig[kPathLength].median, 51.5);
  EXPECT_DOUBLE_EQ(alpha_line.fig[kPathLength].median, 43.5);
  EXPECT_DOUBLE_EQ(alpha_astar.fig[kTEnter95].median, 9.5);
  EXPECT_EQ(alpha_line.fig[kTEnter95].n, 0u);
  // Only valid results rank (issue 31): line's path crosses an obstacle (clearance -0.5) and it never
  // succeeds, so its shorter path (43.5 < 51.5) is not the best: A*'s, the shortest collision-free one,
  // is. Larger clearance (A*), higher success (A*); t_enter95 only A* has -> unmarked.
  EXPECT_TRUE(alpha_line.invalid());
  EXPECT_EQ(alpha_line.collided, 2u);
  EXPECT_FALSE(alpha_astar.invalid());
  EXPECT_FALSE(alpha_line.best[kPathLength]);
  EXPECT_TRUE(alpha_astar.best[kPathLength]);
  EXPECT_TRUE(alpha_astar.best[kClearance]);
  EXPECT_TRUE(alpha_astar.best_success);
  EXPECT_FALSE(alpha_line.best_success);
  EXPECT_FALSE(alpha_astar.best[kTEnter95]);
  // Zero collisions everywhere: the tie is marked only where the row is valid.
  EXPECT_TRUE(alpha_astar.best[kCollisions]);
  EXPECT_FALSE(alpha_line.best[kCollisions]);
  for (bool b : alpha_line.best) EXPECT_FALSE(b);
  // Beta: the straight planner found no path: no path figures, solved 0.
  EXPECT_EQ(beta_line.solved, 0u);
  EXPECT_EQ(beta_line.fig[kPathLength].n, 0u);
}

TEST(BenchSummary, FilesMarkTheBest) {
  const fs::path dir = tempDir("files");
  const BenchConfig c = smallConfig();
  const auto rows = smallRows(c);
  writeReports(c, rows, dir.string(), rows.size(), {true});
  const std::string csv = readFile(dir / "summary.csv");
  EXPECT_EQ(csv.rfind("scenario,planner,planner_type,planner_params,runs,successes,success_rate,", 0), 0u);
  // 2/2: Wilson 95% [0.342, 1] (centre (1 + z^2/4) / (1 + z^2/2) = 0.6712, half-width 0.3288).
  EXPECT_NE(csv.find("\nalpha,astar,grid_astar,resolution=0.5,2,2,1,0.342380228,1,2,0,0,2,0,0,"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",success_rate;plan_time_s;path_length_m;path_clearance_m;waypoints;smoothness_rad;"
                     "final_entering;collisions;sim_wall_s,\n"),
            std::string::npos)
      << csv;
  const std::string md = readFile(dir / "summary.md");
  EXPECT_NE(md.find("| astar | **100%** [34%, 100%] n=2 | **100%** [34%, 100%] n=2 |"), std::string::npos) << md;
  // A*'s path (51, 52: median 51.5, bootstrap medians 51, 51.5, 52) is the best; line's shorter one
  // crosses a wall: not bold, and the row is marked.
  EXPECT_NE(md.find("| **51.5** [51, 52] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 43.5 [43, 44] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| line \xe2\x9c\x97 | straight |"), std::string::npos) << md;
  EXPECT_NE(md.find("Methods: success = successes/runs with the Wilson 95% score interval"), std::string::npos);
  const std::string json = readFile(dir / "summary.json");
  EXPECT_NE(json.find("\"success_rate\": 1.0"), std::string::npos);
  for (const char* png : {"alpha_plan_time_by_planner.png", "alpha_path_length_by_planner.png",
                          "alpha_t_enter95_by_planner.png", "alpha_success_by_planner.png",
                          "beta_success_by_planner.png", "success_by_scenario.png", "path_length_by_scenario.png",
                          "t_enter95_by_scenario.png", "plan_time_by_scenario.png"})
    EXPECT_GT(fs::file_size(dir / "plots" / png), 1000u) << png;
  EXPECT_TRUE(fs::exists(dir / "results.log"));
  EXPECT_TRUE(fs::exists(dir / "ompl/alpha.log"));
  EXPECT_TRUE(fs::exists(dir / "bench.json"));
  const BenchConfig back = readBenchMeta((dir / "bench.json").string());
  EXPECT_EQ(back.planners[0].paramsText(), "resolution=0.5");
  EXPECT_EQ(back.scenarios[1].name, "beta");
  EXPECT_DOUBLE_EQ(back.scenarios[0].success.within_s, 15);
  fs::remove_all(dir);
}

// solved needs a collision-free path; the seed token names every seed.
TEST(BenchOmplLog, SolvedOnlyWithACollisionFreePathAndEverySeedStated) {
  RunRow r;
  r.plan_status = "exact";
  r.fig.fill(kNaN);
  EXPECT_TRUE(omplSolved(r));  // no clearance figure (no obstacles): free
  r.fig[kClearance] = 0.0;
  EXPECT_TRUE(omplSolved(r));  // touching, not through
  r.fig[kClearance] = -0.5;
  EXPECT_FALSE(omplSolved(r));  // the straight baseline through a wall
  r.fig[kClearance] = 1.0;
  r.plan_status = "no_path";
  EXPECT_FALSE(omplSolved(r));
  r.plan_status = "approximate";
  EXPECT_TRUE(omplSolved(r));
  EXPECT_EQ(seedListText({1, 2, 3, 4, 5}), "1-5");
  EXPECT_EQ(seedListText({1, 2}), "1,2");
  EXPECT_EQ(seedListText({1, 3, 7, 8, 9}), "1,3,7-9");
  EXPECT_EQ(seedListText({42}), "42");
  BenchConfig c = smallConfig();
  c.seeds = {1, 2, 3, 4, 5};
  const std::string log = omplLogText("alpha", c, smallRows(smallConfig()), false);
  EXPECT_NE(log.find("\n1-5 is the random seed\n"), std::string::npos) << log;
  EXPECT_EQ(log.find("\n1 is the random seed\n"), std::string::npos);
}

TEST(BenchOmplLog, FollowsTheBenchmarkGrammar) {
  const BenchConfig c = smallConfig();
  const auto rows = smallRows(c);
  std::vector<RunRow> alpha(rows.begin(), rows.begin() + 4);
  const std::string log = omplLogText("alpha", c, alpha, false);
  EXPECT_EQ(log.rfind("swarmform version ", 0), 0u);
  EXPECT_NE(log.find("\nExperiment alpha\n"), std::string::npos);
  EXPECT_NE(log.find("\n2 runs per planner\n"), std::string::npos);
  EXPECT_NE(
      log.find("\n2 enum types\nstatus|exact|approximate|timeout|invalid_start|invalid_goal|no_path|cancelled|none\n"),
      std::string::npos);
  EXPECT_NE(log.find("\n2 planners\nastar\n2 common properties\nplanner_type = grid_astar\nresolution = 0.5\n"),
            std::string::npos);
  EXPECT_NE(log.find("\nsolution_length REAL\n"), std::string::npos);
  EXPECT_NE(log.find("\nsolved BOOLEAN\n"), std::string::npos);
  // alpha / astar / seed 1 in property order (sorted names): collisions .. transit_time.
  EXPECT_NE(log.find("\n0; ; 1; ; ; 0; 1; 0.1; 1.5; 51; 1; 5; 1; 0; 1; ; 9; 0.01; ; \n"), std::string::npos) << log;
  EXPECT_NE(log.find("\n3 progress properties for each run\ntime REAL\nentering REAL\ncoverage REAL\n2 runs\n"
                     "0,0,0,;0.5,0.25,0.125,;1,0.5,0.25,;\n"),
            std::string::npos);
}

// OMPL's own script reads the log into SQLite (skipped where ompl-demos is not installed).
TEST(BenchOmplLog, OmplBenchmarkStatisticsReadsIt) {
  const char* script = "/usr/bin/ompl_benchmark_statistics";
  if (!fs::exists(script) || !fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "ompl_benchmark_statistics not installed (Debian package ompl-demos; scripts/install_deps.sh)";
  const fs::path dir = tempDir("ompl");
  const BenchConfig c = smallConfig();
  const auto rows = smallRows(c);
  writeOmplLogs(dir.string(), c, rows);
  int status = 0;
  for (const std::string log : {"results.log", "ompl/alpha.log"}) {
    const fs::path db = dir / (fs::path(log).stem().string() + ".db");
    const std::string out = capture(
        "cd '" + dir.string() + "' && /usr/bin/python3 " + script + " '" + log + "' -d '" + db.string() + "' 2>&1",
        status);
    ASSERT_EQ(status, 0) << out;
    ASSERT_TRUE(fs::exists(db)) << out;
  }
  auto query = [&](const std::string& db, const std::string& sql) {
    int st = 0;
    const std::string out = capture(
        "/usr/bin/python3 -c \"import sqlite3,sys; c=sqlite3.connect(sys.argv[1]); "
        "print('|'.join(str(v) for r in c.execute(sys.argv[2]) for v in r))\" '" +
            (dir / db).string() + "' \"" + sql + "\" 2>&1",
        st);
    EXPECT_EQ(st, 0) << out;
    return out.substr(0, out.find_last_not_of('\n') + 1);
  };
  // The combined log: one experiment, both planners, every run, the scenario as an enum.
  EXPECT_EQ(query("results.db", "SELECT name, runcount FROM experiments"), "small|4");
  EXPECT_EQ(query("results.db", "SELECT name FROM plannerConfigs ORDER BY id"), "astar|line");
  EXPECT_EQ(query("results.db", "SELECT COUNT(*) FROM runs"), "8");
  EXPECT_EQ(query("results.db", "SELECT description FROM enums WHERE name='scenario' ORDER BY value"), "alpha|beta");
  // beta / line / seed 1: no_path (enum 5), not solved, no length (NULL), success false.
  EXPECT_EQ(query("results.db", "SELECT status, solved, solution_length IS NULL, success FROM runs WHERE id=7"),
            "5|0|1|0");
  EXPECT_EQ(query("results.db", "SELECT run_status FROM runs WHERE id=6"), "1");  // alpha / line / seed 2: error
  // alpha / line / seed 1: an exact plan through an obstacle (clearance -0.5) is not solved; astar's
  // (clearance 1.5) is, so Planner Arena's best planner is astar.
  EXPECT_EQ(query("results.db", "SELECT status, solved, success FROM runs WHERE id=5"), "0|0|0");
  EXPECT_EQ(query("results.db", "SELECT solved FROM runs WHERE id=1"), "1");
  // Both seeds stated; total time = the runs' wall times summed (8 runs x 0.1 s).
  EXPECT_EQ(query("results.db", "SELECT seed, totaltime FROM experiments"), "1,2|0.8");
  // The per-scenario log: experiment properties and values typed REAL / INTEGER / BOOLEAN.
  EXPECT_EQ(query("alpha.db", "SELECT name, sim_time_limit, success_within FROM experiments"), "alpha|20.0|15.0");
  EXPECT_EQ(query("alpha.db", "SELECT solution_length, solution_waypoints, seed, time FROM runs WHERE id=2"),
            "52.0|5|2|0.02");
  EXPECT_EQ(query("alpha.db", "SELECT COUNT(*), MAX(entering) FROM progress"), "12|0.5");
  // The views Planner Arena reads (built from `solved` and `time`).
  EXPECT_EQ(query("alpha.db", "SELECT COUNT(*) FROM bestPlannerConfigs"), "2");
  EXPECT_EQ(query("alpha.db",
                  "SELECT (SELECT name FROM plannerConfigs WHERE id = b.plannerid) FROM bestPlannerConfigs b LIMIT 1"),
            "astar");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::benchmark
