#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <regex>

#include "core/error.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

using core::InputError;

class ScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("scenario");
    base = test::minimalScenario(dir);
  }
  Scenario load(const std::string& text, const std::vector<std::string>& overrides = {}) {
    return loadScenarioFromString(text, "test.yaml", dir.string(), overrides);
  }
  // The one-line message of the error thrown by loading `text`.
  std::string error(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      load(text, overrides);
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
  std::string base;
};

TEST_F(ScenarioTest, MinimalScenarioGetsDocumentedDefaults) {
  const Scenario s = load(base);
  EXPECT_EQ(s.name, "mini");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.n, 12u);
  EXPECT_EQ(s.start, (Vec2{8, 8}));
  EXPECT_EQ(s.placement.center, (Vec2{8, 8}));
  EXPECT_DOUBLE_EQ(s.agents.body_radius, 0.2);
  EXPECT_DOUBLE_EQ(s.agents.r_avoid, 1.5);
  EXPECT_DOUBLE_EQ(s.agents.r_sense, 2.5);
  EXPECT_DOUBLE_EQ(s.agents.v_max, 5.0);
  EXPECT_EQ(s.steps(), 100u);
  EXPECT_EQ(s.record_every, 10);
  EXPECT_EQ(s.shape.K, 30);
  EXPECT_EQ(s.shape.raster.blackCount(), 16u * 16u);
  EXPECT_EQ(s.controller, "guided");  // issue 12: the default controller
  EXPECT_EQ(s.planner.id, "astar");
  EXPECT_EQ(s.planner.type, "grid_astar");
  ASSERT_EQ(s.obstacles.size(), 1u);
}

// Regression: a scenario without swarm.placement threw yaml-cpp's InvalidNode ("invalid node")
// instead of taking the documented default (a disc around the start).
TEST_F(ScenarioTest, PlacementKeyIsOptional) {
  const Scenario s = load(replace(base, "  placement: {type: disc, radius: 3}\n", ""));
  EXPECT_EQ(s.placement.center, (Vec2{8, 8}));
}

TEST_F(ScenarioTest, OverridesUseDottedKeysAndTheSameValidation) {
  const Scenario s =
      load(base, {"swarm.n=50", "controller.gains.c1=3", "start=[5, 6]", "obstacles.0.position=[1,2]", "shape.K=12"});
  EXPECT_EQ(s.n, 50u);
  EXPECT_DOUBLE_EQ(s.gains.at("c1"), 3.0);
  EXPECT_EQ(s.start, (Vec2{5, 6}));
  EXPECT_EQ(s.obstacles[0].circles[0].center, (Vec2{1, 2}));
  EXPECT_EQ(s.shape.K, 12);
  const std::string e = error(base, {"swarm.n=abc"});
  EXPECT_NE(e.find("--set swarm.n=abc"), std::string::npos) << e;
  EXPECT_NE(error(base, {"swarm.nn=3"}).find("unknown key 'swarm.nn'"), std::string::npos);
  EXPECT_NE(error(base, {"novalue"}).find("expected key.path=value"), std::string::npos);
}

TEST_F(ScenarioTest, MissingKeyNamesFileLineAndKey) {
  const std::string text = replace(base, "swarm:\n  n: 12\n  placement: {type: disc, radius: 3}\n", "");
  EXPECT_EQ(error(text), "test.yaml:1: missing key 'swarm' (expected swarm: {n: ...})");
  const std::string no_n = replace(base, "  n: 12\n", "");
  EXPECT_TRUE(std::regex_search(error(no_n), std::regex("^test\\.yaml:9: missing key 'swarm\\.n'"))) << error(no_n);
}

TEST_F(ScenarioTest, WrongTypeNamesTheLine) {
  EXPECT_EQ(error(replace(base, "n: 12", "n: twelve")),
            "test.yaml:9: swarm.n = 'twelve' is not an integer (expected a whole number)");
  EXPECT_TRUE(std::regex_search(error(replace(base, "start: [8, 8]", "start: 8")),
                                std::regex("^test\\.yaml:6: start is not a point")));
  EXPECT_TRUE(std::regex_search(error(replace(base, "dt: 0.01", "dt: [1]")),
                                std::regex("^test\\.yaml:11: dt is not a number")));
}

TEST_F(ScenarioTest, UnknownKeyPlannerAndController) {
  EXPECT_TRUE(std::regex_search(error(replace(base, "seed: 3", "sead: 3")),
                                std::regex("^test\\.yaml:2: unknown key 'sead' \\(expected one of: name, seed")));
  const std::string e = error(replace(base, "id: astar", "id: warp_drive"));
  EXPECT_TRUE(std::regex_search(
      e, std::regex("^test\\.yaml:16: unknown planner 'warp_drive' \\(expected one of: astar,.*grid_astar")))
      << e;
  const std::string c = error(base, {"controller.name=magic"});
  EXPECT_NE(c.find("unknown controller 'magic'"), std::string::npos) << c;
  EXPECT_NE(c.find("paper, shape_assembly"), std::string::npos) << c;
  EXPECT_NE(error(base, {"controller.gains.c9=1"}).find("unknown key 'controller.gains.c9'"), std::string::npos);
}

TEST_F(ScenarioTest, StartOrGoalInsideAnObstacleOrOutsideTheMap) {
  const std::string inside =
      replace(base, "  - {type: point, position: [15, 12]}\n", "  - {type: circle, center: [8.5, 8], radius: 1.0}\n");
  EXPECT_TRUE(std::regex_search(error(inside), std::regex("^test\\.yaml:6: start \\(8, 8\\) is inside obstacle")))
      << error(inside);
  EXPECT_TRUE(std::regex_search(error(replace(base, "goal: [20, 20]", "goal: [20, 40]")),
                                std::regex("^test\\.yaml:7: goal \\(20, 40\\) is outside the map")));
  // An obstacle's name: labels it in the error; without one, its key path does.
  const std::string named = replace(base, "  - {type: point, position: [15, 12]}\n",
                                    "  - {type: circle, center: [8.5, 8], radius: 1.0, name: door}\n");
  EXPECT_NE(error(named).find("start (8, 8) is inside obstacle 'door' (distance"), std::string::npos) << error(named);
  EXPECT_NE(error(inside).find("start (8, 8) is inside obstacle obstacles[0] (distance"), std::string::npos)
      << error(inside);
}

TEST_F(ScenarioTest, ShapeWithoutBlackPixelsOrUnreadable) {
  formation::writePgm(test::blockRaster(8, 8, 0, 0, 0, 0), (dir / "white.pgm").string());
  const std::string white = error(replace(base, "file: square.pgm", "file: white.pgm"));
  EXPECT_TRUE(std::regex_search(white, std::regex("^test\\.yaml:14: .*black"))) << white;
  const std::string missing = error(replace(base, "file: square.pgm", "file: nowhere.pgm"));
  EXPECT_TRUE(std::regex_search(missing, std::regex("^test\\.yaml:14: .*nowhere\\.pgm"))) << missing;
  test::writeText(dir / "garbage.pgm", "this is not an image");
  const std::string garbage = error(replace(base, "file: square.pgm", "file: garbage.pgm"));
  EXPECT_TRUE(std::regex_search(garbage, std::regex("^test\\.yaml:14: .*garbage\\.pgm"))) << garbage;
}

TEST_F(ScenarioTest, NumericRangesAreRefusedBeforeAllocating) {
  EXPECT_NE(error(base, {"swarm.n=0"}).find("expected N >= 1"), std::string::npos);
  EXPECT_NE(error(base, {"swarm.n=20000000"}).find("absurdly large"), std::string::npos);
  EXPECT_NE(error(base, {"dt=0"}).find("dt = 0 is not positive"), std::string::npos);
  EXPECT_NE(error(base, {"duration=-1"}).find("is not positive"), std::string::npos);
  EXPECT_NE(error(base, {"dt=1e-9", "duration=1e9"}).find("too many"), std::string::npos);
  EXPECT_NE(error(base, {"swarm.r_avoid=0.3"}).find("body diameter"), std::string::npos);
  EXPECT_NE(error(base, {"swarm.placement.type=spiral"}).find("unknown placement type"), std::string::npos);
  EXPECT_NE(error(base, {"shape.placement=sideways"}).find("unknown shape placement"), std::string::npos);
  EXPECT_NE(error(base, {"map.bounds=[0, 0, -1, 5]"}).find("map.bounds is empty"), std::string::npos);
}

TEST_F(ScenarioTest, PolygonShapeAndPlannerInstances) {
  std::string text =
      replace(base, "  file: square.pgm\n", "  polygon: [[0, 0], [4, 0], [4, 2], [0, 2]]\n  resolution: 0.5\n");
  text =
      replace(text, "  id: astar\n", "  id: coarse\n  instances:\n    coarse: {type: grid_astar, resolution: 1.0}\n");
  const Scenario s = load(text);
  EXPECT_EQ(s.shape.raster.blackCount(), 32u);  // 8 x 4 cells of 0.5
  EXPECT_EQ(s.planner.id, "coarse");
  EXPECT_EQ(s.planner.type, "grid_astar");
  EXPECT_EQ(s.planner.params.at("resolution"), "1.0");
  const std::string bad = error(replace(text, "resolution: 1.0}", "resolution: -3}"));
  EXPECT_NE(bad.find("planner.instances.coarse"), std::string::npos) << bad;
  EXPECT_NE(bad.find("resolution"), std::string::npos) << bad;
}

TEST_F(ScenarioTest, ControllerGainRangesAreCheckedAtLoad) {
  const std::string e = error(base, {"controller.gains.c1=-1"});
  EXPECT_NE(e.find("--set controller.gains.c1=-1: controller.gains.c1 = -1 is out of range"), std::string::npos) << e;
  // Per-controller gain sets: the selected one is used, every one is validated.
  const std::string both = base + "controller:\n  name: shape_assembly\n  paper: {c1: 7}\n  shape_assembly: {c_e: 3}\n";
  const Scenario s = load(both);
  EXPECT_EQ(s.controller, "shape_assembly");
  EXPECT_EQ(s.gains.size(), 1u);
  EXPECT_DOUBLE_EQ(s.gains.at("c_e"), 3.0);
  EXPECT_DOUBLE_EQ(load(both, {"controller.name=paper"}).gains.at("c1"), 7.0);
  EXPECT_NE(error(both, {"controller.paper.c_e=1"}).find("unknown key 'controller.paper.c_e'"), std::string::npos);
}

TEST(ScenarioFile, MissingFileIsAnInputError) { EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml"), InputError); }

}  // namespace
}  // namespace swarmform::sim
