// What the Python API's step-by-step simulation and scenarios rest on (issue 26): an agent failed
// between steps, a setup built from YAML text, a scenario's YAML with its --set overrides applied.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "collision/world.h"
#include "core/error.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

class StepByStepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("step_by_step");
    text = test::minimalScenario(dir);
  }
  std::filesystem::path dir;
  std::string text;
};

TEST_F(StepByStepTest, FailedAgentStopsFromTheNextStepAndTheOthersGoOn) {
  const RunSetup setup = loadRunSetupFromString(text, "mini.yaml", dir.string());
  const Scenario& s = setup.scenario;
  ASSERT_FALSE(s.uncertainty.on());  // a perfect simulation: failAgent switches it over
  Simulation sim(s, *setup.world, {s.start, s.goal});
  for (int k = 0; k < 20; ++k) sim.advance();
  sim.failAgent(2, FaultKind::kStop);
  EXPECT_EQ(sim.health()[2], FaultKind::kHealthy);  // takes effect at the next advance()
  sim.advance();
  ASSERT_EQ(sim.health()[2], FaultKind::kStop);
  EXPECT_EQ(sim.healthyCount(), s.n - 1);
  ASSERT_EQ(sim.faultsSoFar().size(), 1u);
  EXPECT_DOUBLE_EQ(sim.faultsSoFar()[0].at_s, 20 * s.dt);  // failed as of the time it was called
  const Vec2 at = sim.positions()[2];
  const Vec2 other = sim.positions()[3];
  for (int k = 0; k < 20; ++k) sim.advance();
  EXPECT_EQ(sim.positions()[2].x, at.x);
  EXPECT_EQ(sim.positions()[2].y, at.y);
  EXPECT_NE(sim.positions()[3].x, other.x);  // the healthy ones still move
  EXPECT_THROW(sim.failAgent(s.n, FaultKind::kStop), std::out_of_range);
  EXPECT_THROW(sim.failAgent(0, FaultKind::kHealthy), std::invalid_argument);
}

TEST_F(StepByStepTest, SetupFromTextIsTheSetupFromTheFile) {
  test::writeText(dir / "mini.yaml", text);
  const RunSetup a = loadRunSetup((dir / "mini.yaml").string(), {"swarm.n=12"});
  const RunSetup b = loadRunSetupFromString(text, (dir / "mini.yaml").string(), dir.string(), {"swarm.n=12"});
  EXPECT_EQ(b.scenario.n, 12u);
  const RunResult ra = runScenario(a), rb = runScenario(b);
  ASSERT_EQ(ra.record_pos.size(), rb.record_pos.size());
  for (std::size_t i = 0; i < ra.record_pos.size(); ++i) {
    EXPECT_EQ(ra.record_pos[i].x, rb.record_pos[i].x);
    EXPECT_EQ(ra.record_pos[i].y, rb.record_pos[i].y);
  }
  try {
    loadRunSetupFromString(text, "from_python", dir.string(), {"swarm.n=0"});
    FAIL() << "swarm.n=0 accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "--set swarm.n=0");
  }
}

TEST_F(StepByStepTest, OverridesAppliedToTheYamlText) {
  const std::string out = applyOverridesToYaml(text, "mini.yaml", {"swarm.n=7", "planner.id=straight"});
  const Scenario s = loadScenarioFromString(out, "mini.yaml", dir.string());
  EXPECT_EQ(s.n, 7u);
  EXPECT_EQ(s.planner.id, "straight");
  EXPECT_EQ(s.name, "mini");
  EXPECT_EQ(applyOverridesToYaml(text, "mini.yaml", {}).find("swarm.n"), std::string::npos);
  EXPECT_THROW(applyOverridesToYaml(text, "mini.yaml", {"swarm.n"}), core::InputError);  // no '='
  EXPECT_THROW(applyOverridesToYaml("a: [1, 2", "bad.yaml", {}), core::InputError);
}

// A quoted scalar stays quoted: a name "007" read back as the number 7 would be another value.
TEST_F(StepByStepTest, OverridesKeepQuotedScalarsQuoted) {
  const std::string out = applyOverridesToYaml("name: \"007\"\nseed: 3\nxs: [1, \"2\"]\n", "q.yaml", {});
  const YAML::Node root = YAML::Load(out);
  EXPECT_EQ(root["name"].Tag(), "!") << out;
  EXPECT_EQ(root["name"].Scalar(), "007");
  EXPECT_EQ(root["seed"].Tag(), "?") << out;
  EXPECT_EQ(root["xs"][1].Tag(), "!") << out;
  EXPECT_EQ(root["xs"].Style(), YAML::EmitterStyle::Flow) << out;
}

}  // namespace
}  // namespace swarmform::sim
