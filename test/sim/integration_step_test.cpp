// One step of the integration by hand: after advance(), every agent is at its old position plus its
// new velocity times dt (explicit Euler on the command), the clock moved by dt, and the safety
// monitor saw the new state.
#include <gtest/gtest.h>

#include <cmath>

#include "collision/world.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

class IntegrationStep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("integration_step");
    scenario =
        loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {"dt=0.05", "obstacles=[]"});
  }
  std::filesystem::path dir;
  Scenario scenario;
  collision::ObstacleWorld world;
  std::vector<Vec2> path{{8, 8}, {20, 20}};
};

TEST_F(IntegrationStep, PositionAdvancesByVelocityTimesDt) {
  Simulation sim(scenario, world, path);
  ASSERT_EQ(sim.stepIndex(), 0u);
  EXPECT_EQ(sim.time(), 0.0);
  for (const Vec2& v : sim.velocities()) EXPECT_EQ(v, (Vec2{}));  // everyone starts at rest
  for (int k = 1; k <= 3; ++k) {
    const std::vector<Vec2> before = sim.positions();
    sim.advance();
    EXPECT_EQ(sim.stepIndex(), static_cast<std::size_t>(k));
    EXPECT_DOUBLE_EQ(sim.time(), 0.05 * k);
    double moved = 0.0;
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const Vec2 expect = before[i] + sim.velocities()[i] * 0.05;
      EXPECT_NEAR(sim.positions()[i].x, expect.x, 1e-12) << "agent " << i << " step " << k;
      EXPECT_NEAR(sim.positions()[i].y, expect.y, 1e-12) << "agent " << i << " step " << k;
      EXPECT_LE(sim.velocities()[i].norm(), scenario.agents.v_max + 1e-9);
      moved += distance(sim.positions()[i], before[i]);
    }
    EXPECT_GT(moved, 1e-3) << "the swarm did not move: the check above would be vacuous";
  }
}

TEST_F(IntegrationStep, TheScenarioDtIsTheStep) {
  // With dt = 0.1 the step is 0.1 s of the new velocity (dt is read from the scenario, not fixed).
  Scenario coarse = scenario;
  coarse.dt = 0.1;
  Simulation sim(coarse, world, path);
  const std::vector<Vec2> start = sim.positions();
  sim.advance();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const Vec2 d = sim.positions()[i] - start[i];
    EXPECT_NEAR(d.x, sim.velocities()[i].x * 0.1, 1e-12);
    EXPECT_NEAR(d.y, sim.velocities()[i].y * 0.1, 1e-12);
  }
  EXPECT_DOUBLE_EQ(sim.time(), 0.1);
}

TEST_F(IntegrationStep, NeighboursAndSafetyDescribeTheNewState) {
  Simulation sim(scenario, world, path);
  sim.advance();
  const auto& p = sim.positions();
  const formation::Neighbours expect = test::bruteForceNeighbours(p, scenario.agents.r_sense);
  EXPECT_EQ(sim.neighbours().offset, expect.offset);
  EXPECT_EQ(sim.neighbours().index, expect.index);
  double min_d = scenario.agents.r_sense;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) min_d = std::min(min_d, distance(p[i], p[j]));
  EXPECT_NEAR(sim.safety().lastMinSeparation(), min_d, 1e-12);
}

}  // namespace
}  // namespace swarmform::sim
