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

}  // namespace
}  // namespace swarmform::sim
