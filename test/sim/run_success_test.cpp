// The run's own success flag (summary.json "success"): both of the scenario's thresholds, entering
// and coverage, reached by success.within_s, on a real run of the small scenario.
#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

class RunSuccess : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::tempDir("run_success"); }
  RunSummary run(const std::vector<std::string>& overrides) {
    std::vector<std::string> all = {"duration=0.2"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    const Scenario s = loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), all);
    RunOptions o;
    o.record_trajectories = false;
    return runScenario(s, o).summary;
  }
  std::filesystem::path dir;
};

TEST_F(RunSuccess, BothThresholdsAreNeeded) {
  // In the first 0.2 s the swarm is still at the start, far from the shape at the goal: coverage 0.
  // entering >= 0 holds from t = 0, so only the coverage condition can fail.
  EXPECT_TRUE(run({"success.entering=0.0", "success.coverage=0.0"}).success);
  EXPECT_FALSE(run({"success.entering=0.0", "success.coverage=0.5"}).success);
  EXPECT_FALSE(run({"success.entering=0.5", "success.coverage=0.0"}).success);
}

TEST_F(RunSuccess, TheWindowEndsAtWithin) {
  EXPECT_TRUE(run({"success.entering=0.0", "success.coverage=0.0", "success.within_s=0.1"}).success);
}

TEST_F(RunSuccess, ACollisionFailsTheRunUnlessTheScenarioAllowsIt) {
  // Issue 29: a box 1 x 12 m sweeping through the swarm at 30 m/s (the agents fly at most 5 m/s), so
  // bodies are hit; thresholds 0 so that only the collision rule can fail the run.
  const std::string sweep = "  - {type: box, center: [1, 8], size: [1, 12], motion: {velocity: [30, 0]}}\n";
  std::string text = test::minimalScenario(dir);
  text.insert(text.find("start:"), sweep);
  auto go = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> all = {"duration=0.6", "success.entering=0.0", "success.coverage=0.0"};
    all.insert(all.end(), extra.begin(), extra.end());
    RunOptions o;
    o.record_trajectories = false;
    return runScenario(loadScenarioFromString(text, "mini.yaml", dir.string(), all), o).summary;
  };
  const RunSummary hit = go({});
  ASSERT_GT(hit.collisions, hit.initial_overlaps);
  EXPECT_FALSE(hit.success);
  EXPECT_TRUE(go({"success.allow_collisions=true"}).success);
  // Without the sweeping box the same thresholds succeed (no collision in 0.2 s).
  EXPECT_TRUE(run({"success.entering=0.0", "success.coverage=0.0"}).success);
}

}  // namespace
}  // namespace swarmform::sim
