#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"
#include "core/rng.h"
#include "collision/world.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

class SimulationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("simulation");
    base = test::minimalScenario(dir);
  }
  Scenario load(const std::vector<std::string>& overrides = {}) {
    return loadScenarioFromString(base, "mini.yaml", dir.string(), overrides);
  }
  static collision::ObstacleWorld worldOf(const Scenario& s) {
    collision::ObstacleWorld w;
    for (const auto& o : s.obstacles) w.add(o);
    return w;
  }
  std::filesystem::path dir;
  std::string base;
};

TEST_F(SimulationTest, PlacementKeepsDistancesAndIsDeterministic) {
  const Scenario s = load({"swarm.n=40", "swarm.placement.radius=4", "swarm.placement.center=[15, 12]"});
  const collision::ObstacleWorld world = worldOf(s);
  std::size_t resamples = 0;
  const std::vector<Vec2> p = placeAgents(s, world, &resamples);
  ASSERT_EQ(p.size(), 40u);
  EXPECT_GT(resamples, 0u);  // the obstacle sits at the disc's centre
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(distance(p[i], {15, 12}), 4.0 + 1e-12);
    EXPECT_GE(world.nearest(p[i]).distance, s.placement.min_distance / 2);
    for (std::size_t j = i + 1; j < p.size(); ++j) EXPECT_GE(distance(p[i], p[j]), s.placement.min_distance);
  }
  EXPECT_EQ(placeAgents(s, world), p);
  const Scenario other = load({"swarm.n=40", "swarm.placement.radius=4", "seed=4"});
  EXPECT_NE(placeAgents(other, world), p);
  // 40 agents 0.8 m apart do not fit in a 1 m disc.
  const Scenario tight = load({"swarm.n=40", "swarm.placement.radius=1"});
  try {
    placeAgents(tight, world);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mini.yaml:10: swarm.placement (disc): cannot place 40 agents", 0), 0u)
        << e.what();
  }
  const Scenario grid = load({"swarm.n=10", "swarm.placement.type=grid", "swarm.placement.spacing=1"});
  const std::vector<Vec2> g = placeAgents(grid, world);
  ASSERT_EQ(g.size(), 10u);  // 4 columns x 3 rows centred on the start
  EXPECT_EQ(g[0], (Vec2{6.5, 7.0}));
  EXPECT_EQ(g[9], (Vec2{7.5, 9.0}));
}

TEST_F(SimulationTest, ThreadCountDoesNotChangeResults) {
  for (const char* controller : {"paper", "shape_assembly"}) {
    SCOPED_TRACE(controller);
    const Scenario s = load(
        {"swarm.n=40", "swarm.placement.radius=4", std::string("controller.name=") + controller, "shape.heading=0.4"});
    const collision::ObstacleWorld world = worldOf(s);
    const std::vector<Vec2> path{{8, 8}, {14, 8}, {20, 20}};
    Simulation one(s, world, path, 1), two(s, world, path, 2), three(s, world, path, 3);
    for (int k = 0; k < 80; ++k) {
      one.advance();
      two.advance();
      three.advance();
    }
    EXPECT_GT(distance(one.positions()[0], placeAgents(s, world)[0]), 0.1);  // they did move
    EXPECT_EQ(one.positions(), two.positions());
    EXPECT_EQ(one.positions(), three.positions());
    EXPECT_EQ(one.velocities(), three.velocities());
    EXPECT_EQ(one.estimates(), two.estimates());
    EXPECT_EQ(one.placementMode(), std::string(controller) == "paper" ? "goal" : "travel");
  }
}

TEST_F(SimulationTest, NegotiationTracksTheReference) {
  // Travel mode: the estimates follow the moving reference and the heading converges to shape.heading.
  const Scenario s = load({"swarm.n=20", "obstacles=[]", "shape.placement=travel", "shape.heading=0.5"});
  const collision::ObstacleWorld world = worldOf(s);
  const std::vector<Vec2> path{{8, 8}, {20, 8}};
  Simulation sim(s, world, path, 1);
  // 6 s: the reference (5 m/s) reached the end (12 m) at 2.4 s; the estimates overshoot by about 1 m
  // (velocity estimates lag) and settle within about 3 s.
  for (int k = 0; k < 600; ++k) sim.advance();
  EXPECT_TRUE(sim.referenceArrived());
  EXPECT_EQ(sim.referencePosition(), (Vec2{20, 8}));
  EXPECT_EQ(sim.referenceVelocity(), (Vec2{}));
  const formation::Pose pose = sim.formationPose();
  EXPECT_LT(distance(pose.center, {20, 8}), 0.2);
  for (const Vec2& e : sim.estimates()) EXPECT_LT(distance(e, {20, 8}), 0.3);
  EXPECT_NEAR(pose.heading, 0.5, 0.05);
  for (const Vec2& t : sim.targets()) EXPECT_EQ(t, (Vec2{20, 8}));  // carrots clamp at the goal
}

TEST_F(SimulationTest, InitialHeadingEstimatesFollowTheScenarioKey) {
  // A travelling layer: the layer poses at t = 0 carry each agent's heading estimate.
  const collision::ObstacleWorld none;
  const std::vector<Vec2> path{{8, 8}, {20, 8}};
  auto headings = [&](const std::vector<std::string>& more) {
    std::vector<std::string> o{"swarm.n=12", "obstacles=[]", "shape.placement=travel", "shape.heading=0.7"};
    o.insert(o.end(), more.begin(), more.end());
    const Scenario s = load(o);
    Simulation sim(s, none, path, 1);
    std::vector<double> h;
    for (const formation::Pose& p : sim.layerPoses()) h.push_back(p.heading);
    return h;
  };
  // zero (the default, and the key spelled out): every estimate 0 although shape.heading = 0.7.
  for (double h : headings({})) EXPECT_EQ(h, 0.0);
  EXPECT_EQ(headings({"reference.heading_estimates=zero"}), headings({}));
  // negotiated: already the reference heading.
  for (double h : headings({"reference.heading_estimates=negotiated"})) EXPECT_EQ(h, 0.7);
  // random: agent i's draw pi (2 u - 1) from the heading stream keyed by i (the seed is 1 unless
  // overridden), so in [-pi, pi), different per agent and per seed, the same for the same seed.
  const std::vector<double> r1 = headings({"reference.heading_estimates=random"});
  ASSERT_EQ(r1.size(), 12u);
  for (std::size_t i = 0; i < r1.size(); ++i) {
    const Scenario s = load({"swarm.n=12"});
    const double u = KeyedDraws(streamSeed(s.seed, Stream::kHeading), i).uniform01();
    EXPECT_EQ(r1[i], std::numbers::pi * (2.0 * u - 1.0));
    EXPECT_GE(r1[i], -std::numbers::pi);
    EXPECT_LT(r1[i], std::numbers::pi);
  }
  EXPECT_NE(r1[0], r1[1]);
  EXPECT_EQ(headings({"reference.heading_estimates=random"}), r1);
  EXPECT_NE(headings({"reference.heading_estimates=random", "seed=2"}), r1);
  // The layer waiting at the goal has the scenario's heading whatever the key says.
  const Scenario g = load({"swarm.n=12", "obstacles=[]", "shape.placement=goal", "shape.heading=0.7",
                           "reference.heading_estimates=random"});
  Simulation sim(g, none, path, 1);
  for (const formation::Pose& p : sim.layerPoses()) EXPECT_EQ(p.heading, 0.7);
}

TEST_F(SimulationTest, RandomHeadingEstimatesStillNegotiateToTheReference) {
  const Scenario s = load({"swarm.n=20", "obstacles=[]", "shape.placement=travel", "shape.heading=0.5",
                           "reference.heading_estimates=random"});
  const collision::ObstacleWorld world = worldOf(s);
  Simulation sim(s, world, {{8, 8}, {20, 8}}, 1);
  for (int k = 0; k < 600; ++k) sim.advance();
  EXPECT_NEAR(sim.formationPose().heading, 0.5, 0.05);
}

TEST_F(SimulationTest, UnknownHeadingEstimatesAreAnInputErrorNamingTheKey) {
  try {
    load({"reference.heading_estimates=sideways"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("reference.heading_estimates"), std::string::npos) << m;
    EXPECT_NE(m.find("zero, random or negotiated"), std::string::npos) << m;
  }
}

TEST_F(SimulationTest, NoPathIsAResultNotAnException) {
  // A wall of circles across the whole map: no path.
  std::vector<std::string> o;
  std::string wall = "obstacles=[";
  for (int k = 0; k <= 30; ++k) {
    if (k) wall += ",";  // appended separately: GCC 12 -Wrestrict misfires on (const char*) + std::string&&
    wall += "{type: circle, center: [" + std::to_string(k) + ", 15], radius: 0.8}";
  }
  wall += "]";
  const Scenario s = load({wall});
  const RunResult r = runScenario(s);
  EXPECT_FALSE(planners::solved(r.plan.status));
  EXPECT_EQ(r.summary.steps, 0u);
  ASSERT_EQ(r.metrics.size(), 1u);
  EXPECT_EQ(r.record_t.size(), 1u);
}

TEST_F(SimulationTest, SwarmFormsTheShapeNearTheGoal) {
  // Start close to the goal: the reference arrives quickly and the layer at the goal fills.
  const Scenario s = load({"start=[14, 14]", "duration=8", "obstacles=[]", "swarm.n=20"});
  const RunResult r = runScenario(s);
  EXPECT_EQ(r.summary.collisions, 0u);
  EXPECT_GE(r.summary.final_entering, 0.95);
  EXPECT_GE(r.summary.final_coverage, 0.8);
  EXPECT_TRUE(r.summary.t_enter95_s.has_value());
  EXPECT_EQ(r.summary.placement_mode, "goal");
  EXPECT_EQ(r.summary.informed, 4u);  // ceil(20 * 0.2)
}

}  // namespace
}  // namespace swarmform::sim

namespace swarmform::sim {
namespace {

// The bundled paper scenario (README, "The paper's experiment") with both controllers, one seed each: the targets.
TEST(PaperScenario, FormsTheSnowflakeAfterFollowingThePath) {
  const std::string file = SWARMFORM_SOURCE_DIR "/data/scenarios/paper.yaml";
  for (const char* controller : {"paper", "shape_assembly"}) {
    SCOPED_TRACE(controller);
    const Scenario s = loadScenario(file, {std::string("controller.name=") + controller});
    RunOptions options;
    options.record_trajectories = false;
    const RunResult r = runScenario(s, options);
    ASSERT_EQ(r.plan.status, planners::PlanStatus::kExact);
    EXPECT_GT(r.plan.length, distance(s.start, s.goal) + 0.5);  // the band blocks the straight line
    EXPECT_EQ(r.summary.collisions, 0u);
    EXPECT_GE(r.summary.min_separation_m, 2 * s.agents.body_radius);
    EXPECT_GE(r.summary.min_obstacle_clearance_m, s.agents.body_radius);
    ASSERT_TRUE(r.summary.t_enter95_s.has_value());
    ASSERT_TRUE(r.summary.t_cover95_s.has_value());
    EXPECT_LE(*r.summary.t_enter95_s, 15.0);
    EXPECT_LE(*r.summary.t_cover95_s, 15.0);
    EXPECT_GE(r.summary.final_entering, 0.95);
    EXPECT_LT(r.summary.path_tracking_error_m, 1.0);
    if (std::string(controller) == "paper") {
      // The layer waits at the goal: both rates stay near 0 during the transit (paper Fig. 4).
      for (const MetricsRow& row : r.metrics) {
        if (row.t <= 6.0) {
          EXPECT_LE(row.entering, 0.05) << row.t;
        }
      }
      EXPECT_GE(*r.summary.t_enter95_s, 7.0);
    }
  }
}

}  // namespace
}  // namespace swarmform::sim
