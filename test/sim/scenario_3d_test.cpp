// 3D scenarios (docs/3d.md): six numbers in map.bounds make a scenario 3D; start and goal then have
// three; mixing the two forms, a 3D geometry in a 2D scenario, a 2D-only planner in a 3D one, and a
// run of a 3D scenario are each one line.
#include <gtest/gtest.h>

#include "collision/solid_world.h"
#include "planners/registry.h"
#include "core/error.h"
#include "sim/plan_request.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

using core::InputError;

class Scenario3dTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("scenario3d");
    base2d = test::minimalScenario(dir);
    base3d = "name: mini3d\n"
             "map: {bounds: [0, 0, 0, 30, 30, 12]}\n"
             "obstacles:\n"
             "  - {type: circle, center: [15, 15], radius: 2, heights: [0, 8]}\n"
             "  - {type: sphere, center: [22, 8, 6], radius: 2}\n"
             "start: [8, 8, 1]\n"
             "goal: [20, 20, 3]\n"
             "swarm: {n: 12}\n"
             "shape: {file: square.pgm}\n"
             "planner:\n"
             "  id: rrt\n"
             "  clearance: 0.5\n"
             "  instances:\n"
             "    rrt: {type: ompl_rrtconnect}\n";
  }
  Scenario load(const std::string& text, ScenarioParts* parts = nullptr) {
    return loadScenarioFromString(text, "test.yaml", dir.string(), {}, parts);
  }
  std::string error(const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      return msg;
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  static std::string replace(std::string s, const std::string& from, const std::string& to) {
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
  std::filesystem::path dir;
  std::string base2d, base3d;
};

TEST_F(Scenario3dTest, SixBoundsMakeIt3d) {
  ScenarioParts parts;
  const Scenario s = load(base3d, &parts);
  EXPECT_EQ(s.dimensions, 3);
  EXPECT_EQ(s.bounds.max_x, 30.0);
  EXPECT_EQ(s.bounds.max_y, 30.0);
  EXPECT_EQ(s.min_z, 0.0);
  EXPECT_EQ(s.max_z, 12.0);
  EXPECT_EQ(start3(s), core::Vec3(8, 8, 1));
  EXPECT_EQ(goal3(s), core::Vec3(20, 20, 3));
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].z_max, 8.0);
  ASSERT_NE(parts.solids, nullptr);
  EXPECT_EQ(parts.solids->size(), 2u);
  EXPECT_EQ(parts.world, nullptr);  // nothing of the 2D world is built
  // Over the extruded disc (top at z = 8) is free, beside the sphere's centre is not.
  EXPECT_TRUE(parts.solids->sphereFree({15, 15, 9}, 0.5));
  EXPECT_FALSE(parts.solids->sphereFree({22, 8, 7}, 0.5));
  const planners::PlanRequest3 req = planRequest3(s, s.seed);
  EXPECT_EQ(req.start, core::Vec3(8, 8, 1));
  EXPECT_EQ(req.clearance, 0.5);
}

TEST_F(Scenario3dTest, TwoDStaysTwoD) {
  const Scenario s = load(base2d);
  EXPECT_EQ(s.dimensions, 2);
  EXPECT_EQ(s.max_z, 0.0);
  EXPECT_EQ(s.start_z, 0.0);
}

TEST_F(Scenario3dTest, MixingIsOneLine) {
  EXPECT_NE(error(replace(base2d, "start: [8, 8]", "start: [8, 8, 1]"))
                .find("test.yaml:6: start has 3 numbers, the scenario is 2D (map.bounds has 4)"),
            std::string::npos);
  EXPECT_NE(error(replace(base3d, "goal: [20, 20, 3]", "goal: [20, 20]"))
                .find("test.yaml:7: goal has 2 numbers, the scenario is 3D (map.bounds has 6)"),
            std::string::npos);
  EXPECT_NE(error(replace(base2d, "{type: point, position: [15, 12]}", "{type: sphere, center: [15, 12, 1], radius: 1}"))
                .find("'sphere' is a 3D geometry, the scenario is 2D"),
            std::string::npos);
  EXPECT_NE(error(replace(base2d, "{type: point, position: [15, 12]}", "{type: point, position: [15, 12], heights: [0, 1]}"))
                .find("'heights' is for 3D scenarios"),
            std::string::npos);
  EXPECT_NE(error(replace(base3d, "[0, 0, 0, 30, 30, 12]", "[0, 0, 0, 30, 30]")).find("not a list of 4 or 6 numbers"),
            std::string::npos);
  EXPECT_NE(error(replace(base3d, "[0, 0, 0, 30, 30, 12]", "[0, 0, 5, 30, 30, 5]")).find("map.bounds is empty"),
            std::string::npos);
}

TEST_F(Scenario3dTest, StartAndGoalInsideTheBoxAndClear) {
  EXPECT_NE(error(replace(base3d, "start: [8, 8, 1]", "start: [8, 8, 13]")).find("start (8, 8, 13) is outside the map"),
            std::string::npos);
  EXPECT_NE(error(replace(base3d, "goal: [20, 20, 3]", "goal: [22, 8, 6]")).find("goal (22, 8, 6) is inside an obstacle"),
            std::string::npos);
}

TEST_F(Scenario3dTest, TwoDOnlyPlannerIsRefused) {
  const std::string m = error(replace(base3d, "rrt: {type: ompl_rrtconnect}", "rrt: {type: grid_astar}"));
  EXPECT_NE(m.find("test.yaml:11: planner 'rrt' (grid_astar) plans in 2D only, the scenario is 3D"), std::string::npos) << m;
}

TEST_F(Scenario3dTest, MovingObstaclesAreTwoDOnlyForNow) {
  EXPECT_NE(error(replace(base3d, "radius: 2, heights: [0, 8]}", "radius: 2, motion: {velocity: [1, 0]}}"))
                .find("moving and unknown obstacles are 2D only for now"),
            std::string::npos);
}

TEST_F(Scenario3dTest, RunRefusesA3dScenario) {
  const Scenario s = load(base3d);
  try {
    requirePlanarRun(s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the scenario is 3D (map.bounds has 6 numbers); the swarm flies in 2D only"),
              std::string::npos);
  }
  EXPECT_NO_THROW(requirePlanarRun(load(base2d)));
}

// The bundled 3D scenario (extruded footprints, an STL mesh, an OctoMap, primitives) planned by RRT*,
// PRM and BIT*: every path inside the box and collision-free against the FCL world at the clearance.
TEST(City3d, SamplingPlannersFindCollisionFreePaths) {
  ScenarioParts parts;
  Scenario s = loadScenario(SWARMFORM_SOURCE_DIR "/data/scenarios/city3d.yaml", {}, &parts);
  ASSERT_EQ(s.dimensions, 3);
  ASSERT_NE(parts.solids, nullptr);
  bool mesh = false, octomap = false, extruded = false;
  for (const collision::Obstacle& o : s.obstacles) {
    mesh = mesh || o.type == "mesh";
    octomap = octomap || o.type == "octomap";
    extruded = extruded || (o.solids.empty() && o.z_max > o.z_min);
  }
  EXPECT_TRUE(mesh && octomap && extruded);
  // The straight line is blocked, so a path has to go around or over.
  EXPECT_FALSE(parts.solids->segmentFree(start3(s), goal3(s), planClearance(s)));
  planners::PlanningSpace space;
  space.dimensions = 3;
  space.solids = parts.solids.get();
  space.bounds = s.bounds;
  space.bounds3 = bounds3(s);
  for (const char* id : {"rrtstar", "prm", "bitstar"}) {
    selectPlanner(s, id);
    const auto planner = planners::PlannerRegistry::instance().create(s.planner.type, s.planner.params, space);
    const planners::PlanRequest3 req = planRequest3(s, s.seed);
    const planners::PlanResult3 r = planner->plan3(req);
    ASSERT_EQ(r.status, planners::PlanStatus::kExact) << id << ": " << r.message;
    EXPECT_EQ(r.path.front(), req.start) << id;
    EXPECT_EQ(r.path.back(), req.goal) << id;
    for (const core::Vec3& q : r.path) EXPECT_TRUE(space.bounds3.contains(q)) << id;
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(parts.solids->segmentFree(r.path[i - 1], r.path[i], req.clearance)) << id << " segment " << i;
    EXPECT_GT(r.length, distance(req.start, req.goal)) << id;
  }
}

}  // namespace
}  // namespace swarmform::sim
