// Degenerate cases and size limits through the CLI (issue 7, items 4 and 5; docs/reliability.md).
// Each case has a defined outcome: exit code, one-line message, which outputs exist, hand-checked
// values (docs/reliability.md).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/error.h"
#include "planners/movingai.h"
#include "benchmark/sweep_config.h"
#include "sim/sim_fixtures.h"
#include "test/common/png_bytes.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using swarmform::test::blockRaster;
using swarmform::test::writeText;

using Result = swarmform::test::CliResult;
using swarmform::test::slurp;

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// A small, fast scenario: 30 m x 30 m, no obstacle, 12 agents, a square shape, 6 s at dt = 0.02.
std::string baseScenario(const fs::path& dir) {
  swarmform::formation::writePgm(blockRaster(12, 12, 2, 2, 10, 10), (dir / "square.pgm").string());
  return "name: deg\n"
         "seed: 5\n"
         "map: {bounds: [0, 0, 30, 30]}\n"
         "obstacles: []\n"
         "start: [8, 8]\n"
         "goal: [18, 18]\n"
         "swarm:\n"
         "  n: 12\n"
         "  placement: {type: disc, radius: 2.5}\n"
         "  body_radius: 0.2\n"
         "  r_avoid: 1.5\n"
         "  r_sense: 2.5\n"
         "  v_max: 5.0\n"
         "dt: 0.02\n"
         "duration: 6.0\n"
         "record_every: 5\n"
         "shape: {file: square.pgm}\n"
         "controller: {name: paper, paper: {c1: 50.0, c2: 4.0, c3: 25.0, lambda: 0.4, exp_soft: 0.2, safety: 1.0, "
         "safety_gap: 0.02}}\n"
         "planner: {id: astar, clearance: 0.5}\n";
}

class Degenerate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = swarmform::test::tempDir(std::string("degenerate_") +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    out = dir / "out";
    fs::remove_all(out);
    writeText(dir / "deg.yaml", baseScenario(dir));
  }
  // Runs `swarmform run deg.yaml --no-figures --quiet --out out --force ARGS` (a test's later run
  // replaces its earlier one).
  Result run(const std::string& args, const std::string& scenario = "deg.yaml") const {
    return swarmform::test::runSwarmform(
        "run '" + (dir / scenario).string() + "' --no-figures --force --out '" + out.string() + "' " + args, dir);
  }
  json summary() const { return json::parse(slurp(out / "summary.json")); }
  // Every numeric field of metrics.csv is finite.
  void expectFiniteMetrics() const {
    const std::string m = slurp(out / "metrics.csv");
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(m.find("nan"), std::string::npos) << m.substr(0, 400);
    EXPECT_EQ(m.find("inf"), std::string::npos) << m.substr(0, 400);
  }
  void expectOneLineError(const Result& r, const std::string& pattern) const {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << r.err;
  }
  fs::path dir, out;
};

// --- item 4: degenerate cases -------------------------------------------------------------------

TEST_F(Degenerate, SingleAgentRunsAndFormsItsCell) {
  const Result r = run("--set swarm.n=1");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary();
  EXPECT_EQ(s["agents"], 1);
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["informed_agents"], 1);  // ceil(1 * 0.2)
  // One agent: d_1 = r_sense (no neighbour), mean(d) = d_1, so uniformity = 0 exactly; the minimum
  // separation is capped at r_sense (documented in sim/metrics.h).
  EXPECT_EQ(s["final"]["uniformity"].get<double>(), 0.0);
  EXPECT_EQ(s["min_separation_m"].get<double>(), 2.5);
  EXPECT_EQ(s["final"]["entering"].get<double>(), 1.0);
  expectFiniteMetrics();
}

TEST_F(Degenerate, TwoAgentsHaveZeroUniformityAndNoCollision) {
  const Result r = run("--set swarm.n=2");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary();
  EXPECT_EQ(s["agents"], 2);
  EXPECT_EQ(s["collisions"], 0);
  // Two agents: each one's nearest neighbour is the other (or none for both), so d_1 = d_2 and the
  // sum of squared deviations is 0 up to rounding.
  EXPECT_NEAR(s["final"]["uniformity"].get<double>(), 0.0, 1e-12);
  EXPECT_GE(s["min_separation_m"].get<double>(), 0.4);
  EXPECT_EQ(s["final"]["entering"].get<double>(), 1.0);
  expectFiniteMetrics();
}

TEST_F(Degenerate, StartEqualsGoalIsAZeroLengthPlan) {
  const Result r = run("--set goal=[8,8]");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary();
  EXPECT_EQ(s["plan"]["status"], "exact");
  EXPECT_EQ(s["plan"]["length"].get<double>(), 0.0);
  EXPECT_EQ(s["collisions"], 0);
  // The reference never moves: the path tracking error has nothing to average and stays 0.
  EXPECT_EQ(s["path_tracking_error_m"].get<double>(), 0.0);
  EXPECT_GE(s["final"]["entering"].get<double>(), 0.95);
  expectFiniteMetrics();
  const std::string path = slurp(out / "path.csv");
  EXPECT_GE(lines(path), 2u) << path;  // header + at least the start
}

TEST_F(Degenerate, GoalInsideAnObstacleIsBadInput) {
  const Result r = run("--set 'obstacles=[{type: circle, center: [18, 18], radius: 2}]'");
  expectOneLineError(r, "^error: .*goal \\(18, 18\\) is inside obstacle obstacles\\[0\\]");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(Degenerate, UnreachableGoalIsAFailedRunWithOutputs) {
  // A wall across the whole map between start and goal.
  const Result r = run("--set 'obstacles=[{type: box, center: [13, 15], size: [1, 40]}]'");
  EXPECT_EQ(r.code, 1) << r.err;
  // Why, on stderr: one `failed:` line (issue 31).
  EXPECT_EQ(r.err.rfind("failed: plan no_path", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.out.find("no_path"), std::string::npos) << r.out;
  const json s = summary();
  EXPECT_EQ(s["plan"]["status"], "no_path");
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["steps"], 0);
  // Outputs are still written: the initial state, one recorded row.
  EXPECT_EQ(lines(slurp(out / "metrics.csv")), 2u);
  EXPECT_EQ(lines(slurp(out / "trajectories.csv")), 1u + 12u);
  EXPECT_TRUE(fs::exists(out / "path.csv"));
}

TEST_F(Degenerate, SensingRadiusBelowTheSpacingLeavesADisconnectedGraphThatStillRuns) {
  // Grid spacing 3 m > r_sense 2.5 m: no agent senses another at t = 0 (the graph has no edge).
  // Consensus stays defined (eps = fraction / (d_max + 1) with d_max = 0): every estimate moves only
  // by its own informed tracking, nothing is divided by a degree of 0.
  const Result r = run("--set 'swarm.placement={type: grid, spacing: 3.0}' --set swarm.n=9");
  ASSERT_EQ(r.code, 0) << r.err;
  expectFiniteMetrics();
  // First row (t = 0): every d_i = r_sense, so uniformity = 0 and min_separation = r_sense.
  std::istringstream m(slurp(out / "metrics.csv"));
  std::string header, row;
  std::getline(m, header);
  std::getline(m, row);
  EXPECT_EQ(header, "t,coverage,entering,uniformity,polarisation,min_separation");
  EXPECT_EQ(row, "0.000000,0.000000,0.000000,0.000000,0.000000,2.500000");
  const json s = summary();
  EXPECT_EQ(s["collisions"], 0);
  const double e = s["final"]["entering"].get<double>();
  EXPECT_TRUE(e >= 0.0 && e <= 1.0);
}

// Defined (docs/reliability.md): a time step that lets an agent cross more than
// half its avoidance radius per step is warned about on stderr, and the run goes on.
TEST_F(Degenerate, TooLargeTimeStepIsWarned) {
  // The run goes on; whether it meets its criterion is another matter (a criterion it meets: exit 0).
  const Result r = run("--set dt=0.2 --set success.entering=0 --set success.coverage=0");  // v_max dt = 1 m > 0.75 m
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^warning: .*v_max \\* dt = 1 m exceeds r_avoid / 2 = 0.75 m")))
      << r.err;
  const Result ok = run("--set dt=0.1");  // 0.5 m: no warning
  EXPECT_TRUE(ok.err.empty()) << ok.err;
}

// Defined: a formation larger than the map (eq. 3 sizes it from N and r_avoid)
// is warned about, and the run goes on.
TEST_F(Degenerate, ShapeBiggerThanTheMapIsWarned) {
  const Result r =
      run("--set map.bounds=[0,0,12,12] --set start=[3,3] --set goal=[9,9] --set swarm.n=60 "
          "--set 'swarm.placement={type: grid, spacing: 0.5}' --set success.entering=0 --set success.coverage=0");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^warning: .*formation .* larger than the map"))) << r.err;
}

// Defined: overlapping agents at t = 0 (an explicit min_distance below
// 2 body_radius) are reported (warning + summary.initial_overlaps) and separated by the avoidance.
TEST_F(Degenerate, OverlappingStartIsReportedThenSeparated) {
  const Result r = run("--set 'swarm.placement={type: grid, spacing: 0.3}'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^warning: .*overlap"))) << r.err;
  const json s = summary();
  EXPECT_GT(s["initial_overlaps"].get<int>(), 0);
  EXPECT_EQ(s["max_simultaneous_contacts"].get<int>(), s["initial_overlaps"].get<int>());
  // ... and separated: at the last recorded time no two bodies (radius 0.2 m) overlap.
  std::istringstream csv(slurp(out / "trajectories.csv"));
  std::string line;
  std::getline(csv, line);  // header t,agent,x,y,vx,vy
  std::vector<std::pair<double, std::pair<double, double>>> rows;
  while (std::getline(csv, line)) {
    double t, x, y;
    int agent;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%d,%lf,%lf", &t, &agent, &x, &y), 4) << line;
    rows.push_back({t, {x, y}});
  }
  ASSERT_FALSE(rows.empty());
  const double t_end = rows.back().first;
  std::vector<std::pair<double, double>> last;
  for (const auto& r : rows)
    if (r.first == t_end) last.push_back(r.second);
  ASSERT_EQ(last.size(), 12u);
  for (std::size_t i = 0; i < last.size(); ++i)
    for (std::size_t j = i + 1; j < last.size(); ++j)
      EXPECT_GE(std::hypot(last[i].first - last[j].first, last[i].second - last[j].second), 0.4) << i << " " << j;
}

// --- item 5: limits, refused before allocating --------------------------------------------------

TEST_F(Degenerate, ABillionAgentsAreRefused) {
  expectOneLineError(run("--set swarm.n=1000000000"),
                     "^error: .*swarm.n = 1000000000 is absurdly large \\(expected N <= 10000000\\)");
}

TEST_F(Degenerate, AHundredKilometreMapAtGridResolutionIsRefused) {
  expectOneLineError(run("--set map.bounds=[0,0,100000,100000] --set goal=[90000,90000]"),
                     "^error: .*100000 x 100000 m map at resolution 0.5 m needs 4e\\+10 cells, more than max_cells");
}

TEST_F(Degenerate, AMillionByMillionImageHeaderIsRefused) {
  // A 22-byte PGM whose header claims 10^12 pixels.
  writeText(dir / "huge.pgm", "P5\n1000000 1000000\n255\n");
  expectOneLineError(run("--set shape.file=huge.pgm"), "^error: .*huge.pgm: image too large \\(1000000 x 1000000\\)");
  // The same as a PNG: a valid signature and IHDR chunk (with its CRC), an empty IDAT and IEND.
  writeText(dir / "huge.png", swarmform::test::headerOnlyPng(1000000, 1000000, 8, 0));
  expectOneLineError(run("--set shape.file=huge.png"), "^error: .*huge.png: .*(too large|1000000)");
}

TEST_F(Degenerate, AMovingAiHeaderClaimingABillionCellsIsRefused) {
  // Through the planners' parser (benchmark maps) ...
  std::istringstream in("type octile\nheight 100000\nwidth 10000\nmap\n....\n");
  EXPECT_THROW(swarmform::planners::parseMovingAiMap(in, "huge.map"), swarmform::core::InputError);
  // ... and as an obstacle map in a scenario.
  writeText(dir / "huge.map", "type octile\nheight 31623\nwidth 31623\nmap\n....\n");
  expectOneLineError(run("--set 'obstacles=[{type: movingai_map, file: huge.map}]'"), "^error: .*huge.map:[23]: ");
}

TEST_F(Degenerate, AbsurdStepCountsAndShapeRastersAreRefused) {
  expectOneLineError(run("--set duration=1e12"), "^error: .*steps is too many \\(expected at most 100000000 steps\\)");
  expectOneLineError(run("--set 'shape={polygon: [[[0, 0], [1, 0], [0, 1]]], resolution: 1e-9}'"),
                     "^error: .*shape.resolution makes a raster over .* cells wide");
}

TEST(Limits, SeedListsBeyondTheLimitAreRefused) {
  EXPECT_THROW(swarmform::benchmark::parseSeedList("1-1000000000"), swarmform::core::InputError);
  EXPECT_EQ(swarmform::benchmark::parseSeedList("1-3,7").size(), 4u);
}

}  // namespace
