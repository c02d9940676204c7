// CLI tests: run the built `swarmform` executable and check exit codes, messages and files.
#include <gtest/gtest.h>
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
    writeText(dir / "mini.yaml", base);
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
  writeText(dir / "default_clearance.yaml", text);
  const fs::path out = dir / "plan_vs_run";
  const Result plan = run("plan '" + (dir / "default_clearance.yaml").string() + "' --json");
  ASSERT_EQ(plan.code, 0) << plan.err;
  ASSERT_EQ(
      run("run '" + (dir / "default_clearance.yaml").string() + "' --quiet --no-figures --out '" + out.string() + "'")
          .code,
      0);
  const nlohmann::json planned = nlohmann::json::parse(plan.out);
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_DOUBLE_EQ(planned["length"].get<double>(), summary["plan"]["length"].get<double>());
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
