// The validated setup (loadRunSetup), the plugin hook of the loader, and a Simulation built by hand
// from explicit parts without any scenario.
#include "sim/run_setup.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "collision/world.h"
#include "core/error.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

class RunSetupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("run_setup");
    test::writeText(dir / "mini.yaml", test::minimalScenario(dir));
  }
  void TearDown() override { setPluginLoader({}); }
  std::string file() const { return (dir / "mini.yaml").string(); }
  std::filesystem::path dir;
};

TEST_F(RunSetupTest, HoldsTheBuiltPartsOfTheScenario) {
  const RunSetup setup = loadRunSetup(file(), {"swarm.n=20"});
  ASSERT_TRUE(setup.world && setup.layers && setup.controller);
  EXPECT_EQ(setup.world->size(), setup.scenario.obstacles.size());
  EXPECT_EQ(setup.scenario.n, 20u);
  // The layers are the ones eq. 3 gives for the scenario's N and r_avoid.
  const formation::ShapeLayers direct(setup.scenario.shape.raster, setup.scenario.shape.K, 20,
                                      setup.scenario.agents.r_avoid);
  EXPECT_EQ(setup.layers->cellSide(), direct.cellSide());
  EXPECT_EQ(setup.layers->deltas(), direct.deltas());
  EXPECT_EQ(setup.controller->name(), "guided");  // issue 12: the default controller
  // Validated once with the defaults filled in: every declared parameter of grid_astar is present.
  const planners::PlannerType* type = planners::PlannerRegistry::instance().find("grid_astar");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(setup.planner_params.values().size(), type->params.size());
}

TEST_F(RunSetupTest, ADeclaredInstanceIsValidatedByTheLoaderOnly) {
  const RunSetup setup =
      loadRunSetup(file(), {"planner.instances={fine: {type: grid_astar, resolution: 0.25}}", "planner.id=fine"});
  const auto& validated = setup.scenario.planner.validated;
  ASSERT_EQ(validated.count("fine"), 1u);
  EXPECT_EQ(validated.at("fine").text("resolution"), "0.25");
  EXPECT_EQ(setup.planner_params.values(), validated.at("fine").values());
  // Not validated again: a marked entry in the loader's table is what the setup takes.
  Scenario marked = setup.scenario;
  marked.planner.validated["fine"] = planners::Params(planners::ParamValues{{"marker", "1"}});
  EXPECT_EQ(makeRunSetup(marked).planner_params.values().count("marker"), 1u);
  // Another planner chosen by an edit is validated (the table is for the declared values only).
  marked.planner.params["resolution"] = "0.5";
  EXPECT_EQ(makeRunSetup(marked).planner_params.values().count("marker"), 0u);
  // The built-in `astar` instance was not declared: the setup validates it (defaults).
  const RunSetup plain = loadRunSetup(file());
  EXPECT_EQ(plain.scenario.planner.validated.count("astar"), 0u);
  EXPECT_FALSE(plain.planner_params.values().empty());
}

TEST_F(RunSetupTest, AnEditChoosesThePlannerBeforeItIsValidated) {
  const RunSetup setup = loadRunSetup(file(), {}, [](Scenario& s) { selectPlanner(s, "straight"); });
  EXPECT_EQ(setup.scenario.planner.type, "straight");
  try {
    loadRunSetup(file(), {}, [](Scenario& s) {
      s.planner.type = "grid_astar";
      s.planner.params = {{"connectivity", "6"}};
    });
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file() + ": planner 'astar': planner type 'grid_astar': parameter", 0), 0u)
        << e.what();
  }
  // An edit may not change what the parts were built from.
  EXPECT_THROW(loadRunSetup(file(), {}, [](Scenario& s) { s.n = 5; }), std::logic_error);
}

TEST_F(RunSetupTest, RunningTheSetupGivesTheBytesOfTheScenarioRun) {
  const RunSetup setup = loadRunSetup(file());
  const RunResult a = runScenario(setup), b = runScenario(setup.scenario);
  EXPECT_EQ(a.record_pos, b.record_pos);
  EXPECT_EQ(a.record_vel, b.record_vel);
  EXPECT_EQ(a.plan.path, b.plan.path);
  EXPECT_EQ(a.summary.placement_resamples, b.summary.placement_resamples);
  EXPECT_EQ(a.summary.placement_mode, "goal");
  EXPECT_GT(a.summary.steps, 0u);
}

TEST_F(RunSetupTest, TheLoaderRecordsPluginPathsAndHandsThemToTheHook) {
  const std::string text = test::minimalScenario(dir) + "plugins: [libs/one.so, /abs/two.so]\n";
  // No hook: the paths (resolved against the scenario's folder) are recorded, nothing is loaded.
  const Scenario plain = loadScenarioFromString(text, "p.yaml", dir.string());
  ASSERT_EQ(plain.plugins.size(), 2u);
  EXPECT_EQ(plain.plugins[0], (dir / "libs/one.so").string());
  EXPECT_EQ(plain.plugins[1], "/abs/two.so");
  std::vector<std::string> seen;
  setPluginLoader([&seen](const std::string& path) { seen.push_back(path); });
  EXPECT_EQ(loadScenarioFromString(text, "p.yaml", dir.string()).plugins, plain.plugins);
  EXPECT_EQ(seen, plain.plugins);
  // What the hook throws is the entry's file:line error.
  setPluginLoader([](const std::string& path) { throw std::runtime_error("plugin " + path + ": cannot load"); });
  try {
    loadScenarioFromString(text, "p.yaml", dir.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.yaml:18: plugin " + plain.plugins[0] + ": cannot load (expected a swarmform plugin library)");
  }
}

// An empty entry is refused as one, not resolved to the scenario's folder and handed to dlopen
// ("plugin dir/: cannot load: ... Is a directory").
TEST_F(RunSetupTest, AnEmptyPluginEntryIsRefusedAsEmpty) {
  const std::string text = test::minimalScenario(dir) + "plugins: [\"\"]\n";
  std::vector<std::string> seen;
  setPluginLoader([&seen](const std::string& path) { seen.push_back(path); });
  try {
    loadScenarioFromString(text, "p.yaml", dir.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "p.yaml:18: plugins[0] is empty (expected path/to/plugin.so)");
  }
  EXPECT_TRUE(seen.empty());
  setPluginLoader({});
}

// A Simulation from parts, as a library user builds it: no scenario, no YAML.
TEST(SimulationFromParts, FliesAStraightPathAroundAnObstacleAndForms) {
  formation::AgentParams agents;  // body 0.2, r_avoid 1.5, r_sense 2.5, v_max 5
  agents.dt = 0.01;
  std::vector<Vec2> start;
  for (int k = 0; k < 9; ++k) start.push_back(Vec2{3.0 + (k % 3) * 1.6, 8.4 + (k / 3) * 1.6});
  collision::ObstacleWorld world;
  collision::Obstacle rock;
  rock.type = "circle";
  rock.name = "rock";
  rock.circles.push_back({Vec2{14, 13}, 1.0});
  world.add(rock);
  const std::vector<Vec2> path{{4.6, 10}, {25, 10}};
  auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(8, 8, 2, 2, 6, 6), 5, 9, 1.5);
  std::shared_ptr<const formation::Controller> controller = formation::makeController("paper", {}, *layers, agents);
  SwarmOptions options;
  options.reference_speed = 4.0;
  options.goal = path.back();
  Simulation sim(agents, start, world, path, layers, controller, options);
  ASSERT_EQ(sim.size(), 9u);
  EXPECT_EQ(sim.placementMode(), "goal");
  EXPECT_EQ(sim.informed(), std::vector<std::uint8_t>(9, 1));  // empty `informed`: everyone knows the path
  StateMetrics m = sim.evaluate();
  EXPECT_LT(m.entering, 0.5);
  for (int k = 0; k < 1200; ++k) sim.advance();  // 12 s: 20 m at 4 m/s, then time to form
  m = sim.evaluate();
  EXPECT_TRUE(sim.referenceArrived());
  EXPECT_LT(distance(sim.centroid(), path.back()), 1.5);
  EXPECT_GE(m.entering, 0.9);
  EXPECT_EQ(sim.safety().obstacleCollisions(), 0u);
  EXPECT_EQ(sim.safety().agentCollisions(), 0u);
  EXPECT_GT(sim.safety().minObstacleClearance(), agents.body_radius);
}

// The scenario constructor is the parts constructor with the scenario's parts: same states.
TEST_F(RunSetupTest, TheScenarioConstructorIsTheSameAsItsParts) {
  const RunSetup setup = loadRunSetup(file(), {"controller.name=shape_assembly"});
  const Scenario& s = setup.scenario;
  const std::vector<Vec2> path{{8, 8}, {14, 8}, {20, 20}};
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  Simulation by_scenario(s, *setup.world, path);
  Simulation by_parts(agents, placeAgents(s, *setup.world), *setup.world, path, setup.layers, setup.controller,
                      swarmOptions(s));
  for (int k = 0; k < 50; ++k) {
    by_scenario.advance();
    by_parts.advance();
  }
  EXPECT_EQ(by_scenario.positions(), by_parts.positions());
  EXPECT_EQ(by_scenario.estimates(), by_parts.estimates());
  EXPECT_EQ(by_scenario.layerPoses().front().heading, by_parts.layerPoses().front().heading);
  EXPECT_EQ(by_parts.placementMode(), "travel");
}

}  // namespace
}  // namespace swarmform::sim
