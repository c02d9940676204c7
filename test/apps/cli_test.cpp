// CLI tests: run the built `swarmform` executable and check exit codes, messages and files.
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::blockRaster;
using swarmform::test::writeText;

using Result = swarmform::test::CliResult;
using swarmform::test::slurp;

Result run(const std::string& args) { return swarmform::test::runSwarmform(args, swarmform::test::tempDir("cli_io")); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = swarmform::test::tempDir("cli");
    base = swarmform::test::minimalScenario(dir);
    // The 1 s mini run cannot form the shape, so mini.yaml's criterion is one every run meets (exit 0);
    // `base` keeps the fixture's line numbers for the bad-input tests.
    writeText(dir / "mini.yaml", base + "success: {entering: 0, coverage: 0}\n");
    writeText(dir / "mini_strict.yaml", base);
  }
  // Writes `text` as a scenario and runs it; expects exit 2 and one error line matching `pattern`.
  void expectBadInput(const std::string& text, const std::string& pattern) {
    writeText(dir / "bad.yaml", text);
    const Result r = run("run '" + (dir / "bad.yaml").string() + "' --quiet --no-figures --out '" +
                         (dir / "bad_out").string() + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << r.err;
  }
  static std::string replace(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
  fs::path dir;
  std::string base;
};

TEST_F(Cli, BadInputGivesOneLineAndExitCode2) {
  expectBadInput(replace(base, "  n: 12\n", ""), "^error: .*bad\\.yaml:9: missing key 'swarm\\.n'");
  expectBadInput(replace(base, "n: 12", "n: [12]"), "^error: .*bad\\.yaml:9: swarm\\.n is not an integer");
  expectBadInput(replace(base, "id: astar", "id: teleport"),
                 "^error: .*bad\\.yaml:16: unknown planner 'teleport' \\(expected one of: astar, .*grid_astar");
  expectBadInput(replace(base, "[15, 12]}", "[8.1, 8]}"),
                 "^error: .*bad\\.yaml:6: start \\(8, 8\\) is inside obstacle");
  swarmform::formation::writePgm(blockRaster(6, 6, 0, 0, 0, 0), (dir / "white.pgm").string());
  expectBadInput(replace(base, "file: square.pgm", "file: white.pgm"), "^error: .*bad\\.yaml:14: .*black");
  writeText(dir / "broken.png", "\x89PNG\r\n\x1a\n truncated");
  expectBadInput(replace(base, "file: square.pgm", "file: broken.png"), "^error: .*bad\\.yaml:14: .*broken\\.png");
  expectBadInput(replace(base, "file: square.pgm", "file: absent.pgm"), "^error: .*bad\\.yaml:14: .*absent\\.pgm");
  expectBadInput(base + "colour: blue\n", "^error: .*bad\\.yaml:18: unknown key 'colour'");
  // A bad --set value and a bad flag are bad input too.
  const Result r = run("run '" + (dir / "mini.yaml").string() + "' --set dt=-1 --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--set dt=-1: dt = -1 is not positive"), std::string::npos) << r.err;
  EXPECT_EQ(run("run '" + (dir / "mini.yaml").string() + "' --threads 0").code, 2);
  EXPECT_EQ(run("run /nonexistent.yaml").code, 2);
}

TEST_F(Cli, SameSeedSameBytes) {
  const std::string scenario = "'" + (dir / "mini.yaml").string() + "'";
  const fs::path a = dir / "a", b = dir / "b", c = dir / "c";
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --out '" + a.string() + "'").code, 0);
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --threads 2 --out '" + b.string() + "'").code, 0);
  ASSERT_EQ(run("run " + scenario + " --quiet --no-figures --seed 99 --out '" + c.string() + "'").code, 0);
  for (const char* f : {"metrics.csv", "trajectories.csv", "path.csv"}) {
    const std::string ta = slurp(a / f);
    EXPECT_GT(ta.size(), 20u) << f;
    EXPECT_EQ(ta, slurp(b / f)) << f;
  }
  EXPECT_NE(slurp(a / "trajectories.csv"), slurp(c / "trajectories.csv"));  // another seed, other placement
  const nlohmann::json s = nlohmann::json::parse(slurp(a / "summary.json"));
  EXPECT_EQ(s["seed"], 3);
  EXPECT_EQ(s["scenario"], "mini");
  EXPECT_EQ(s["version"], SWARMFORM_VERSION);
  EXPECT_EQ(s["planner"], "astar");
  EXPECT_EQ(s["controller"], "guided");  // issue 12: the default controller
  EXPECT_EQ(s["plan"]["status"], "exact");
  for (const char* key : {"t_enter95_s", "t_cover95_s", "collisions", "min_separation_m", "min_obstacle_clearance_m",
                          "wall_time_s", "path_tracking_error_m"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  for (const char* key : {"coverage", "entering", "uniformity"}) EXPECT_TRUE(s["final"].contains(key)) << key;
  EXPECT_EQ(nlohmann::json::parse(slurp(c / "summary.json"))["seed"], 99);
  const std::string traj = slurp(a / "trajectories.csv");
  EXPECT_EQ(traj.substr(0, traj.find('\n')), "t,agent,x,y,vx,vy");
  const std::string path = slurp(a / "path.csv");
  EXPECT_EQ(path.substr(0, path.find('\n')), "index,x,y");
}

// `plan SCENARIO` poses the problem `run` poses (both build it with sim::planRequest), here with the
// default clearance (2 r_avoid) and an obstacle it changes the path around.
TEST_F(Cli, PlanGivesThePathOfTheRun) {
  std::string text = base;
  const std::string clearance = "  clearance: 0.5\n";
  ASSERT_NE(text.find(clearance), std::string::npos);
  text.erase(text.find(clearance), clearance.size());  // the default clearance
  const std::string point = "  - {type: point, position: [15, 12]}\n";
  ASSERT_NE(text.find(point), std::string::npos);
  text.replace(text.find(point), point.size(), "  - {type: circle, center: [14, 14], radius: 1.0}\n");
  writeText(dir / "default_clearance.yaml", text + "success: {entering: 0, coverage: 0}\n");
  const fs::path out = dir / "plan_vs_run";
  fs::remove_all(out);
  const Result plan = run("plan '" + (dir / "default_clearance.yaml").string() + "' --json");
  ASSERT_EQ(plan.code, 0) << plan.err;
  ASSERT_EQ(
      run("run '" + (dir / "default_clearance.yaml").string() + "' --quiet --no-figures --out '" + out.string() + "'")
          .code,
      0);
  const nlohmann::json planned = nlohmann::json::parse(plan.out);
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_DOUBLE_EQ(planned["length"].get<double>(), summary["plan"]["length"].get<double>());
  // An obstacle the swarm does not know is not on the map of either (issue 14): both go straight
  // through the circle, |(20, 20) - (8, 8)| = 12 sqrt(2) = 16.9706 m.
  std::string hidden = text;
  hidden.replace(hidden.find("radius: 1.0}"), 12, "radius: 1.0, known: false}");
  writeText(dir / "unknown.yaml", hidden + "success: {entering: 0, coverage: 0}\n");
  const fs::path out2 = dir / "plan_vs_run_unknown";
  fs::remove_all(out2);
  const Result plan2 = run("plan '" + (dir / "unknown.yaml").string() + "' --json");
  ASSERT_EQ(plan2.code, 0) << plan2.err;
  ASSERT_EQ(run("run '" + (dir / "unknown.yaml").string() + "' --quiet --no-figures --out '" + out2.string() + "'").code, 0);
  const double straight = nlohmann::json::parse(plan2.out)["length"].get<double>();
  EXPECT_NEAR(straight, 12.0 * std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(straight, nlohmann::json::parse(slurp(out2 / "summary.json"))["plan"]["length"].get<double>());
}

TEST_F(Cli, NoPathExitsWith1AndStillWritesOutputs) {
  std::string wall = "obstacles=[";
  for (int k = 0; k <= 30; ++k)
    wall += (k ? "," : "") + std::string("{type: circle, center: [") + std::to_string(k) + ", 15], radius: 0.8}";
  wall += "]";
  const fs::path out = dir / "nopath";
  const Result r =
      run("run '" + (dir / "mini.yaml").string() + "' --no-figures --set '" + wall + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 1) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NE(s["plan"]["status"], "exact");
  EXPECT_TRUE(fs::exists(out / "metrics.csv"));
  EXPECT_NE(r.out.find("no_path"), std::string::npos) << r.out;
}

// A run whose swarm misses the scenario's success criterion is a failed run: exit 1, outputs written.
TEST_F(Cli, RunMissingItsSuccessCriterionExitsWith1) {
  const fs::path out = dir / "missed";
  fs::remove_all(out);
  fs::remove_all(dir / "met");
  // The default criterion (entering and coverage >= 0.95 within the duration) cannot be met in 1 s:
  // the swarm starts 17 m from the goal ((8,8) to (20,20): 12 sqrt(2) = 17 m).
  const Result r = run("run '" + (dir / "mini_strict.yaml").string() + "' --no-figures --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 1) << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s["plan"]["status"], "exact");
  EXPECT_EQ(s["success"], false);
  EXPECT_TRUE(fs::exists(out / "metrics.csv"));
  // Why it failed goes to stderr, one `failed:` line (issue 31), not to stdout.
  EXPECT_NE(r.err.find("failed: the swarm missed the scenario's success criterion"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("failed:"), std::string::npos) << r.out;
  // The same run with a criterion it meets exits 0.
  EXPECT_EQ(run("run '" + (dir / "mini.yaml").string() + "' --quiet --no-figures --out '" +
                (dir / "met").string() + "'")
                .code,
            0);
}

// --out: a missing or empty folder is written; an earlier run's folder only with --force; any other
// non-empty folder never (exit 2, one line, nothing touched).
TEST_F(Cli, RunRefusesToOverwriteAFolderItDidNotWrite) {
  const std::string scenario = "'" + (dir / "mini.yaml").string() + "' --quiet --no-figures --out ";
  const fs::path foreign = dir / "foreign";
  for (const char* d : {"foreign", "empty", "earlier"}) fs::remove_all(dir / d);
  fs::create_directories(foreign);
  writeText(foreign / "notes.txt", "mine\n");
  for (const std::string force : {"", " --force"}) {
    const Result r = run("run " + scenario + "'" + foreign.string() + "'" + force);
    EXPECT_EQ(r.code, 2) << force;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("is not empty and was not written by swarmform"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(foreign / "summary.json"));
    EXPECT_EQ(slurp(foreign / "notes.txt"), "mine\n");
  }
  // A summary.json that is not swarmform's (not an object with version, seed, scenario) is foreign too.
  writeText(foreign / "summary.json", "{\"seed\": 1}\n");
  EXPECT_EQ(run("run " + scenario + "'" + foreign.string() + "' --force").code, 2);

  const fs::path empty = dir / "empty", earlier = dir / "earlier";
  fs::create_directories(empty);
  EXPECT_EQ(run("run " + scenario + "'" + empty.string() + "'").code, 0);
  ASSERT_EQ(run("run " + scenario + "'" + earlier.string() + "'").code, 0);
  const Result again = run("run " + scenario + "'" + earlier.string() + "' --seed 5");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("holds an earlier run (swarmform-files.txt); pass --force"), std::string::npos) << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(earlier / "summary.json"))["seed"], 3);  // untouched
  EXPECT_EQ(run("run " + scenario + "'" + earlier.string() + "' --seed 5 --force").code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(earlier / "summary.json"))["seed"], 5);
  writeText(dir / "plain_file", "x\n");
  EXPECT_EQ(run("run " + scenario + "'" + (dir / "plain_file").string() + "'").code, 2);
}

TEST_F(Cli, PlanExitsWith1WhenNoPathAnd0WhenSolved) {
  std::string wall = "obstacles=[";
  for (int k = 0; k <= 30; ++k)
    wall += (k ? "," : "") + std::string("{type: circle, center: [") + std::to_string(k) + ", 15], radius: 0.8}";
  wall += "]";
  const Result blocked = run("plan '" + (dir / "mini.yaml").string() + "' --set '" + wall + "'");
  EXPECT_EQ(blocked.code, 1) << blocked.err;
  EXPECT_NE(blocked.out.find("no_path"), std::string::npos) << blocked.out;
  const Result open = run("plan '" + (dir / "mini.yaml").string() + "'");
  EXPECT_EQ(open.code, 0) << open.err;
}

TEST_F(Cli, ScoreReproducesHandComputedMetricsAndTheRunsFinalValues) {
  // 4 x 2 black block, K = 2, N = 8, r_avoid = 1 (see test/sim/metrics_test.cpp): l = 0.886227.
  swarmform::formation::writePgm(blockRaster(4, 2, 0, 0, 4, 2), (dir / "block.pgm").string());
  const double l = 0.5 * std::sqrt(3.14159265358979323846);
  // Cells (2,2) and (3,2) of the padded 8 x 6 raster: x = (col - 3) l, y = (3 - row) l around the centre.
  std::ostringstream csv;
  csv.precision(17);
  csv << "id,x,y\n0," << 10 - l << "," << 5 + l << "\n1," << 10.0 << "," << 5 + l << "\n";
  writeText(dir / "pos.csv", csv.str());
  Result r = run("score --shape '" + (dir / "block.pgm").string() + "' --positions '" + (dir / "pos.csv").string() +
                 "' --center 10,5 --agents 8 --r-avoid 1 --K 2");
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["coverage"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["entering"].get<double>(), 1.0);
  EXPECT_NEAR(j["uniformity"].get<double>(), 0.0, 1e-9);  // both nearest distances are l
  EXPECT_NEAR(j["cell_size_m"].get<double>(), l, 1e-12);

  // Scoring a run's trajectories.csv at its last time gives the run's final metrics.
  const fs::path out = dir / "scored";
  ASSERT_EQ(run("run '" + (dir / "mini.yaml").string() + "' --quiet --no-figures --set duration=3 --out '" +
                out.string() + "'")
                .code,
            0);
  r = run("score --shape '" + (dir / "square.pgm").string() + "' --positions '" + (out / "trajectories.csv").string() +
          "' --center 20,20");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NEAR(j["coverage"].get<double>(), s["final"]["coverage"].get<double>(), 1e-9);
  EXPECT_NEAR(j["entering"].get<double>(), s["final"]["entering"].get<double>(), 1e-9);
  EXPECT_NEAR(j["uniformity"].get<double>(), s["final"]["uniformity"].get<double>(), 1e-4);  // CSV has 6 decimals

  writeText(dir / "badpos.csv", "x,y\n1,2\n3,oops\n");
  r = run("score --shape '" + (dir / "block.pgm").string() + "' --positions '" + (dir / "badpos.csv").string() +
          "' --center 0,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("badpos\\.csv:3: y = 'oops' is not a number"))) << r.err;
  writeText(dir / "nox.csv", "a,b\n1,2\n");
  EXPECT_EQ(run("score --shape '" + (dir / "block.pgm").string() + "' --positions '" + (dir / "nox.csv").string() +
                "' --center 0,0")
                .code,
            2);
  EXPECT_EQ(run("score --shape '" + (dir / "block.pgm").string() + "' --positions '" + (dir / "pos.csv").string() +
                "' --center 0")
                .code,
            2);
}

TEST(CliHelp, EveryOptionIsExplained) {
  const Result run_help = run("run --help");
  EXPECT_EQ(run_help.code, 0);
  for (const char* opt : {"--seed", "--planner", "--controller", "--out", "--set", "--threads", "--quiet"}) {
    EXPECT_NE(run_help.out.find(opt), std::string::npos) << opt;
  }
  const Result score_help = run("score --help");
  EXPECT_EQ(score_help.code, 0);
  for (const char* opt :
       {"--shape", "--positions", "--center", "--heading", "--agents", "--r-avoid", "--r-sense", "--K"}) {
    EXPECT_NE(score_help.out.find(opt), std::string::npos) << opt;
  }
}

}  // namespace
