// Hostile scenarios of issue 32, each refused at load with one line naming the file, line and key:
// far-away coordinates (FCL crashed on them), alias bombs (they hung), and the budgets and limits
// that refuse them. The random property over every key is far_values_property_test.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/world_limits.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

class HostileScenario : public ::testing::Test {
 protected:
  void SetUp() override { dir = test::tempDir("hostile"); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  // A 50 x 50 m map: the margin is max(50, 1000) = 1000 m, so positions must lie in [-1000, 1050]^2.
  std::string base(const std::string& obstacles, const std::string& placement = "{type: disc, radius: 2}") const {
    return "name: h\nmap: {bounds: [0, 0, 50, 50]}\nstart: [10, 10]\ngoal: [40, 40]\n"
           "swarm: {n: 3, placement: " + placement + "}\ndt: 0.05\nduration: 0.1\n"
           "shape: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\n" + obstacles;
  }
  std::string error(const std::string& text) const {
    try {
      Scenario s = loadScenarioFromString(text, "h.yaml", dir.string());
      runScenario(s);
    } catch (const core::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      return m;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return "";
  }
  std::filesystem::path dir;
};

// The crashes: exit 139 before (a static circle at [-1e200, 4] beside another obstacle, a
// trajectory row at x = -1e308, a waypoint at -1e200), now refused naming the key and the line.
TEST_F(HostileScenario, FarStaticObstacleIsRefusedBeforeTheWorld) {
  const std::string m = error(base("obstacles:\n  - {type: circle, center: [-1e200, 4], radius: 1}\n"
                                   "  - {type: circle, center: [20, 30], radius: 1}\n"));
  EXPECT_EQ(m, "h.yaml:10: obstacles[0] circle centre (-1e+200, 4) is far outside the map [0, 0, 50, 50] "
               "(expected positions within 1000 m of map.bounds: the margin is the larger map side, at least 1000 m)");
}

TEST_F(HostileScenario, FarTrajectoryRowNamesItsFileAndLine) {
  test::writeText(dir / "traj.csv", "t,x,y,theta\n0,20,3,0\n# far\n1,-1e308,3,0\n");
  const std::string m = error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {trajectory: traj.csv}}\n"
                                   "  - {type: circle, center: [25, 30], radius: 1}\n"));
  EXPECT_NE(m.find("traj.csv:4: trajectory position (-1e+308, 3) is far outside the map"), std::string::npos) << m;
  EXPECT_NE(m.find("(referenced from h.yaml:10)"), std::string::npos) << m;
}

TEST_F(HostileScenario, FarWaypointVelocityAndSpeedAreRefusedByKey) {
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {waypoints: [[5, 5], [-1e200, 3]], speed: 1}}\n"))
                .find("h.yaml:10: obstacles[0].motion.waypoints[1] (-1e+200, 3) is far outside the map"),
            std::string::npos);
  // 1.7e308 m/s (the issue: "spatial index: agent 1 has a non-finite position" mid-run).
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {velocity: [1.7e308, 0]}}\n"))
                .find("obstacles[0].motion (circle): motion 'velocity' is faster than 1e+06 m/s"),
            std::string::npos);
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {waypoints: [[5, 5]], speed: 2e6}}\n"))
                .find("obstacles[0].motion (circle): motion 'speed' 2e6 is faster than 1e+06 m/s"),
            std::string::npos);
  // A trajectory that jumps 10 km in 1 ms is 1e7 m/s.
  test::writeText(dir / "jump.csv", "0,20,3,0\n0.001,10020,3,0\n");
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {trajectory: jump.csv}}\n"))
                .find("jump.csv:2: trajectory position (10020, 3) is far outside the map"),
            std::string::npos);
  test::writeText(dir / "fast.csv", "0,20,3,0\n0.000001,30,3,0\n");  // 10 m in 1 us = 1e7 m/s
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [20, 30], radius: 1, motion: {trajectory: fast.csv}}\n"))
                .find("fast.csv:2: trajectory speed 1e+07 m/s is above the limit"),
            std::string::npos);
}

// The margin's edge, one step either side: 1000 m beyond x = 0 is accepted, 1000.5 m is not; a
// circle whose disc (not centre) reaches past it is refused as well.
TEST_F(HostileScenario, TheMarginIsTheLargerMapSideAtLeast1000m) {
  EXPECT_NO_THROW(loadScenarioFromString(base("obstacles:\n  - {type: point, position: [-1000, 4]}\n"), "h.yaml", dir.string()));
  EXPECT_NE(error(base("obstacles:\n  - {type: point, position: [-1000.5, 4]}\n")).find("is far outside the map"),
            std::string::npos);
  EXPECT_NE(error(base("obstacles:\n  - {type: circle, center: [-900, 4], radius: 101}\n"))
                .find("obstacles[0] circle of radius 101 m reaches far outside the map"),
            std::string::npos);
  // A 3000 m map: the margin is 3000 m, so -2999 is inside it.
  const std::string big = "name: h\nmap: {bounds: [0, 0, 3000, 50]}\nstart: [10, 10]\ngoal: [40, 40]\n"
                          "swarm: {n: 3, placement: {type: disc, radius: 2}}\ndt: 0.05\nduration: 0.1\n"
                          "shape: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\n"
                          "obstacles:\n  - {type: point, position: [-2999, 4]}\n";
  EXPECT_NO_THROW(loadScenarioFromString(big, "h.yaml", dir.string()));
  EXPECT_DOUBLE_EQ(reachMargin({0, 0, 3000, 50}), 3000.0);
  EXPECT_DOUBLE_EQ(reachMargin({0, 0, 50, 50}), 1000.0);
}

TEST_F(HostileScenario, FarMapPlacementAndLengthsAreRefusedByKey) {
  EXPECT_NE(error("name: h\nmap: {bounds: [0, 0, 1e200, 50]}\nstart: [10, 10]\ngoal: [40, 40]\n"
                  "swarm: {n: 3}\nshape: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\n")
                .find("h.yaml:2: map.bounds value 1e+200 is beyond +-1e+09 m"),
            std::string::npos);
  EXPECT_NE(error(base("", "{type: disc, center: [1e300, 0], radius: 2}")).find("swarm.placement.center (1e+300, 0) is far outside"),
            std::string::npos);
  EXPECT_NE(error(base("", "{type: disc, radius: 1e300}"))
                .find("swarm.placement.radius = 1e+300 m is larger than the map with its margin (expected at most 2050 m"),
            std::string::npos);
  EXPECT_NE(error(base("sensing: {position_noise: 1e308}\n")).find("sensing.position_noise = 1e+308 m is larger than the map"),
            std::string::npos);
  EXPECT_NE(error(base("actuation: {velocity_noise: 1e308}\n")).find("actuation.velocity_noise = 1e+308 m/s is above the speed limit"),
            std::string::npos);
  test::writeText(dir / "place.csv", "x,y\n1,1\n# far\n1e200,3\n5,5\n");
  EXPECT_NE(error(base("", "{type: file, path: place.csv}")).find("place.csv:4: agent 1 at (1e+200, 3) is far outside the map"),
            std::string::npos);
}

// The alias bombs: one 5,000-vertex ring and 5,000 `*ring` aliases in shape.polygon (25
// million vertices), and 3,001 aliased 3,000-vertex obstacle polygons (9 million); they hung. Now the
// node budget refuses them as soon as the walk passes 1,000,000 nodes.
TEST_F(HostileScenario, AliasBombsAreRefusedByTheNodeBudget) {
  std::string ring = "[";
  for (int k = 0; k < 5000; ++k) ring += (k ? ", [" : "[") + std::to_string(k % 7) + ", " + std::to_string(k % 5) + "]";
  ring += "]";
  std::string bomb = "name: h\nmap: {bounds: [0, 0, 50, 50]}\nstart: [10, 10]\ngoal: [40, 40]\nswarm: {n: 3}\n"
                     "shape:\n  polygon:\n    - &ring " + ring + "\n";
  for (int k = 0; k < 5000; ++k) bomb += "    - *ring\n";
  const std::string expected =
      "h.yaml: the YAML document expands to more than 1000000 nodes after its aliases are expanded (the budget of "
      "one YAML input) (expected at most 1000000 nodes; write fewer `*alias` copies)";
  EXPECT_EQ(error(bomb), expected);
  std::string poly = "[";
  for (int k = 0; k < 3000; ++k) poly += (k ? ", [" : "[") + std::to_string(20 + k % 3) + ", " + std::to_string(30 + k % 2) + "]";
  std::string bomb2 = base("obstacles:\n  - &p {type: polygon, vertices: " + poly + "]}\n");
  for (int k = 0; k < 3000; ++k) bomb2 += "  - *p\n";
  EXPECT_EQ(error(bomb2), expected);
  // A self-referencing alias (yaml-cpp builds a cycle) is refused, not walked forever.
  EXPECT_EQ(error(base("obstacles: &a [*a]\n")), expected);
}

// Below the node budget, the entry and vertex budgets: 100,001 aliased point entries are 700,007
// nodes (a mapping, two keys, a scalar, a list of two: 7 each) but one entry too many.
TEST_F(HostileScenario, ObstacleEntryAndShapeVertexBudgets) {
  std::string many = base("obstacles:\n  - &o {type: point, position: [30, 3]}\n");
  for (int k = 0; k < 100000; ++k) many += "  - *o\n";
  EXPECT_NE(error(many).find("h.yaml:10: obstacles has 100001 entries, over the budget of 100000"), std::string::npos);
  std::string verts = "name: h\nmap: {bounds: [0, 0, 50, 50]}\nstart: [10, 10]\ngoal: [40, 40]\nswarm: {n: 3}\n"
                      "shape:\n  polygon:\n    - &v [0, 0]\n";
  for (int k = 0; k < 100000; ++k) verts += "    - *v\n";
  EXPECT_NE(error(verts).find("shape.polygon has 100001 vertices, over the budget of 100000"), std::string::npos);
}

}  // namespace
}  // namespace swarmform::sim
