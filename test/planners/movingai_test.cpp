// MovingAI .map/.scen parsing and the grid A* reproducing the octile optima of this project's own
// fixtures (test/fixtures/movingai, optima from an independent Dijkstra written for the fixtures).
#include "planners/movingai.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "planners/grid_astar.h"
#include "planners/registry.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

const std::string kDir = std::string(SWARMFORM_TEST_DATA) + "/movingai/";

std::string mapError(const std::string& text) {
  std::istringstream in(text);
  try {
    parseMovingAiMap(in, "m.map");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::string scenError(const std::string& text) {
  std::istringstream in(text);
  try {
    parseMovingAiScenario(in, "s.scen");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(MovingAi, ParsesMapWithRowsFromTheTop) {
  const OccupancyGrid g = loadMovingAiMap(kDir + "maze16.map");
  EXPECT_EQ(g.width, 16);
  EXPECT_EQ(g.height, 10);
  EXPECT_EQ(g.resolution, 1.0);
  EXPECT_EQ(g.origin, (Vec2{0, 0}));
  auto blockedAt = [&](int x, int y) {  // MovingAI coordinates
    const GridCell c = fromMovingAi(g, x, y);
    return g.isBlocked(c.x, c.y);
  };
  EXPECT_TRUE(blockedAt(0, 0));    // '@'
  EXPECT_FALSE(blockedAt(1, 1));   // '.'
  EXPECT_TRUE(blockedAt(5, 1));    // 'T'
  EXPECT_FALSE(blockedAt(11, 1));  // 'S'
  EXPECT_FALSE(blockedAt(3, 3));   // 'G'
  EXPECT_TRUE(blockedAt(5, 4));    // 'O'
  EXPECT_TRUE(blockedAt(9, 6));    // 'W'
  EXPECT_FALSE(blockedAt(14, 8));  // the walled-off pocket
  // Row 1 from the top is grid y = 8; MovingAI (4, 2) is grid (4, 7).
  EXPECT_EQ(fromMovingAi(g, 4, 2), (GridCell{4, 7}));
  EXPECT_EQ(toMovingAi(g, GridCell{4, 7}), (GridCell{4, 2}));
  int blocked = 0;
  for (auto c : g.blocked) blocked += c;
  EXPECT_EQ(blocked, 88);  // the @ O T W characters of the file (tr -cd '@OTW' | wc -c)
}

TEST(MovingAi, ParsesScenario) {
  const auto problems = loadMovingAiScenario(kDir + "maze16.map.scen");
  ASSERT_EQ(problems.size(), 20u);
  const MovingAiProblem& p = problems[1];
  EXPECT_EQ(p.bucket, 0);
  EXPECT_EQ(p.map, "maze16.map");
  EXPECT_EQ(p.map_width, 16);
  EXPECT_EQ(p.map_height, 10);
  EXPECT_EQ(p.start_x, 3);
  EXPECT_EQ(p.start_y, 3);
  EXPECT_EQ(p.goal_x, 14);
  EXPECT_EQ(p.goal_y, 5);
  EXPECT_DOUBLE_EQ(p.optimal, 21.24264069);
  EXPECT_EQ(p.line, 3);
  EXPECT_EQ(problems[19].bucket, 1);
}

void expectOptimaReproduced(const std::string& map) {
  const OccupancyGrid g = loadMovingAiMap(kDir + map);
  const auto problems = loadMovingAiScenario(kDir + map + ".scen");
  ASSERT_FALSE(problems.empty());
  GridAStar astar({8, false});
  auto planner = PlannerRegistry::instance().create(
      "grid_astar", {{"smooth", "false"}}, PlanningSpace{nullptr, &g, {0, 0, double(g.width), double(g.height)}});
  int unreachable = 0;
  for (const MovingAiProblem& p : problems) {
    const GridCell s = fromMovingAi(g, p.start_x, p.start_y), t = fromMovingAi(g, p.goal_x, p.goal_y);
    const GridSearchResult r = astar.search(g, s, t);
    PlanRequest req;
    req.start = g.cellCenter(s);
    req.goal = g.cellCenter(t);
    const PlanResult pr = planner->plan(req);
    if (p.optimal == 0.0 && !(s == t)) {
      EXPECT_EQ(r.status, GridSearchStatus::kNoPath) << map << ":" << p.line;
      EXPECT_EQ(pr.status, PlanStatus::kNoPath) << map << ":" << p.line;
      ++unreachable;
      continue;
    }
    ASSERT_EQ(r.status, GridSearchStatus::kFound) << map << ":" << p.line;
    EXPECT_NEAR(r.cost, p.optimal, 1e-4 + 1e-5 * p.optimal) << map << ":" << p.line;
    ASSERT_EQ(pr.status, PlanStatus::kExact) << map << ":" << p.line;
    EXPECT_NEAR(pr.length, p.optimal, 1e-4 + 1e-5 * p.optimal) << map << ":" << p.line;
  }
  EXPECT_GT(unreachable, 0) << map << " has no unreachable problem to test";
}

TEST(MovingAi, GridAStarReproducesFixtureOptima) {
  expectOptimaReproduced("maze16.map");
  expectOptimaReproduced("random40.map");
}

TEST(MovingAi, MapErrorsNameTheLine) {
  EXPECT_EQ(mapError("type tile\nheight 2\nwidth 2\nmap\n..\n..\n"),
            "m.map:1: map type 'tile' is not supported (expected 'type octile')");
  EXPECT_EQ(mapError("type octile\nwidth 2\nheight 2\nmap\n..\n..\n"),
            "m.map:2: 'width 2' is not a 'height' line (expected 'height <value>')");
  EXPECT_EQ(mapError("type octile\nheight two\nwidth 2\nmap\n"), "m.map:2: height 'two' is not an integer");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 0\nmap\n"), "m.map:3: width 0 is not positive");
  EXPECT_EQ(mapError("type octile\nheight 0\nwidth 2\nmap\n"), "m.map:2: height 0 is not positive");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 2\n..\n"),
            "m.map:4: missing the 'map' line after the header (expected 'map')");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
            "m.map:6: row of 2 characters (expected 3 characters)");
  EXPECT_EQ(mapError("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"),
            "m.map:6: unknown map character 'x' in column 2 (expected one of . G S @ O T W)");
  EXPECT_EQ(mapError("type octile\nheight 3\nwidth 3\nmap\n...\n...\n"),
            "m.map:7: the map ends after 2 rows (expected 3 rows)");
  EXPECT_EQ(mapError("type octile\nheight 1\nwidth 1\nmap\n.\n@\n"), "m.map:6: extra text after the last map row");
  // Refused before allocating 10^12 cells.
  EXPECT_NE(mapError("type octile\nheight 1000000\nwidth 1000000\nmap\n").find("is too large"), std::string::npos);
  EXPECT_EQ(mapError(""), "m.map:1: the file ends before the 'type' line (expected 'type ...')");
  EXPECT_THROW(loadMovingAiMap(kDir + "no_such.map"), core::InputError);
}

TEST(MovingAi, CrLfAccepted) {
  std::istringstream in("type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n");
  const OccupancyGrid g = parseMovingAiMap(in, "crlf.map");
  EXPECT_EQ(g.blocked, (std::vector<std::uint8_t>{0, 1}));
}

TEST(MovingAi, ScenarioErrorsNameTheLine) {
  const std::string v = "version 1\n";
  EXPECT_EQ(scenError("version 2\n"), "s.scen:1: 'version 2' is not a supported version line (expected 'version 1')");
  EXPECT_EQ(scenError(v + "0\tm.map\t4\t4\t0\t0\t1\n"),
            "s.scen:2: 7 tab-separated fields (expected 9: bucket, map, width, height, start x, start y, goal x, goal "
            "y, optimal)");
  EXPECT_EQ(scenError(v + "0\tm.map\t4\t4\t0\t0\t1\t1\t1.4\n0\tm.map\t4\t4\t0\t4\t1\t1\t1.4\n"),
            "s.scen:3: start y 4 is outside the map (expected 0..3)");
  EXPECT_EQ(scenError(v + "0\tm.map\t4\t4\t0\t0\t1\t1\tlong\n"), "s.scen:2: optimal length 'long' is not a number");
  EXPECT_EQ(scenError(v + "0\tm.map\t4\t4\tx\t0\t1\t1\t1\n"), "s.scen:2: start x 'x' is not an integer");
  EXPECT_EQ(scenError(v + "0\tm.map\t4\t4\t0\t0\t1\t1\t-1\n"), "s.scen:2: optimal length -1 is negative");
  std::istringstream ok(v + "\n3\tm.map\t4\t4\t0\t0\t1\t1\t1.41421356\n");
  const auto problems = parseMovingAiScenario(ok, "s.scen");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, 3);
  EXPECT_EQ(problems[0].bucket, 3);
}

}  // namespace
}  // namespace swarmform::planners
