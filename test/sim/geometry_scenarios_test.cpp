// The bundled scenarios of every obstacle geometry family (data/scenarios/geo_*.yaml, issue 4): with
// grid A* and with RRT*, the plan goes around the obstacles (the straight line is blocked), the swarm
// reaches the goal with zero collisions and forms the snowflake (entering >= 0.95).
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "test/common/ompl_available.h"
#include "collision/world.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

using Param = std::tuple<std::string, std::string>;  // scenario name, planner instance id

class GeometryScenario : public ::testing::TestWithParam<Param> {};

TEST_P(GeometryScenario, PlansAroundObstaclesAndFormsShapeWithoutCollisions) {
  const auto& [name, planner] = GetParam();
  const std::string file = std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml";
  if (!test::omplPlannersRegistered() && test::declaresOmplPlanner(file)) GTEST_SKIP() << test::kNoOmplReason;
  const Scenario s = loadScenario(file, {"planner.id=" + planner});
  ASSERT_EQ(s.name, name);
  ASSERT_EQ(s.planner.id, planner);
  ASSERT_EQ(s.n, 30u);
  ASSERT_FALSE(s.obstacles.empty());

  collision::ObstacleWorld world;
  for (const auto& o : s.obstacles) world.add(o);
  // The scenario is meaningful only if the straight line start -> goal is blocked.
  ASSERT_FALSE(world.segmentFree(s.start, s.goal, 0.0)) << "the straight line is free";

  RunOptions options;
  options.record_trajectories = false;
  const RunResult r = runScenario(s, options);

  ASSERT_EQ(r.plan.status, planners::PlanStatus::kExact) << r.plan.message;
  ASSERT_GE(r.plan.path.size(), 3u);  // at least one turn
  EXPECT_EQ(r.plan.path.front(), s.start);
  EXPECT_EQ(r.plan.path.back(), s.goal);
  // A detour: longer than the straight 42.43 m, but not absurdly so.
  EXPECT_GT(r.plan.length, distance(s.start, s.goal) + 1.0);
  EXPECT_LT(r.plan.length, 2.0 * distance(s.start, s.goal));
  for (std::size_t i = 0; i + 1 < r.plan.path.size(); ++i)
    EXPECT_TRUE(world.segmentFree(r.plan.path[i], r.plan.path[i + 1], s.agents.body_radius)) << "segment " << i;

  EXPECT_EQ(r.summary.collisions, 0u);
  EXPECT_EQ(r.summary.obstacle_collisions, 0u);
  EXPECT_EQ(r.summary.agent_collisions, 0u);
  EXPECT_GT(r.summary.min_obstacle_clearance_m, s.agents.body_radius);
  EXPECT_GE(r.summary.final_entering, 0.95);
  EXPECT_GE(r.summary.final_coverage, 0.9);
}

INSTANTIATE_TEST_SUITE_P(Bundled, GeometryScenario,
                         ::testing::Combine(::testing::Values("geo_primitives", "geo_polygons", "geo_geojson",
                                                              "geo_rosmap", "geo_movingai"),
                                            ::testing::Values("astar", "rrtstar")),
                         [](const ::testing::TestParamInfo<Param>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

}  // namespace
}  // namespace swarmform::sim
