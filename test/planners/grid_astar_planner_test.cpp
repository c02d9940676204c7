// The grid_astar and straight planner types on worlds and given grids.
#include "planners/grid_astar_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "collision/world.h"
#include "test/common/obstacles.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

using collision::Circle;
using collision::ConvexPolygon;
using collision::Obstacle;
using collision::ObstacleWorld;

collision::Obstacle box(double x0, double y0, double x1, double y1) { return test::boxObstacle(x0, y0, x1, y1); }

collision::Obstacle circle(double x, double y, double r) { return test::circleObstacle(x, y, r); }

std::unique_ptr<Planner> make(const PlanningSpace& space, ParamValues v = {}) {
  return PlannerRegistry::instance().create("grid_astar", v, space);
}

PlanRequest request(Vec2 s, Vec2 g, double clearance) {
  PlanRequest r;
  r.start = s;
  r.goal = g;
  r.clearance = clearance;
  r.time_budget_s = 5.0;
  return r;
}

TEST(GridAStarPlanner, OpenWorldIsOneSegment) {
  ObstacleWorld world;
  PlanningSpace space{&world, nullptr, {0, 0, 10, 10}};
  auto p = make(space);
  const PlanResult r = p->plan(request({1.1, 1.2}, {8.7, 9.3}, 0.3));
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
  ASSERT_EQ(r.path.size(), 2u);  // smoothing collapses it to the straight segment
  EXPECT_EQ(r.path.front(), (Vec2{1.1, 1.2}));
  EXPECT_EQ(r.path.back(), (Vec2{8.7, 9.3}));
  EXPECT_NEAR(r.length, std::hypot(7.6, 8.1), 1e-12);
  EXPECT_GT(r.expansions, 0u);
}

TEST(GridAStarPlanner, DetoursAroundAWallKeepingClearance) {
  ObstacleWorld world;
  world.add(box(4, 0, 5, 8));  // wall from the bottom, gap above y = 8
  PlanningSpace space{&world, nullptr, {0, 0, 10, 10}};
  const double clearance = 0.4;
  auto smooth = make(space);
  auto raw = make(space, {{"smooth", "false"}});
  const PlanRequest req = request({1, 1}, {9, 1}, clearance);
  const PlanResult a = smooth->plan(req), b = raw->plan(req);
  ASSERT_EQ(a.status, PlanStatus::kExact) << a.message;
  ASSERT_EQ(b.status, PlanStatus::kExact) << b.message;
  for (const PlanResult* r : {&a, &b})
    for (std::size_t i = 1; i < r->path.size(); ++i)
      EXPECT_TRUE(world.segmentFree(r->path[i - 1], r->path[i], clearance));
  EXPECT_LE(a.length, b.length + 1e-9);
  EXPECT_LT(a.path.size(), b.path.size());
  // Any path goes over the wall's top corners (4, 8) and (5, 8): at least 7.616 + 1 + 8.062.
  // The 0.5 m raster (cells within 0.4 m of the wall are blocked) costs ~2 m over that here.
  const double lower = std::hypot(3.0, 7.0) + 1.0 + std::hypot(4.0, 7.0);
  EXPECT_GT(a.length, lower);
  EXPECT_LT(a.length, lower + 2.5);
  // The path really goes over the wall.
  double top = 0.0;
  for (const Vec2& q : a.path) top = std::max(top, q.y);
  EXPECT_GE(top, 8.0 + clearance);
}

TEST(GridAStarPlanner, InvalidEndpointsAndNoPath) {
  ObstacleWorld world;
  world.add(circle(5, 5, 1.0));
  // A closed ring of four walls around (15, 15).
  world.add(box(12, 12, 18, 12.5));
  world.add(box(12, 17.5, 18, 18));
  world.add(box(12, 12, 12.5, 18));
  world.add(box(17.5, 12, 18, 18));
  PlanningSpace space{&world, nullptr, {0, 0, 20, 20}};
  auto p = make(space);
  EXPECT_EQ(p->plan(request({5, 5.5}, {1, 1}, 0.2)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(p->plan(request({5, 6.1}, {1, 1}, 0.2)).status, PlanStatus::kInvalidStart);  // free but within clearance
  EXPECT_EQ(p->plan(request({1, 1}, {5.2, 4.6}, 0.2)).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(p->plan(request({-1, 1}, {1, 1}, 0.2)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(p->plan(request({1, 1}, {1, 21}, 0.2)).status, PlanStatus::kInvalidGoal);
  const PlanResult none = p->plan(request({1, 1}, {15, 15}, 0.2));
  EXPECT_EQ(none.status, PlanStatus::kNoPath);
  EXPECT_TRUE(none.path.empty());
  EXPECT_FALSE(none.message.empty());
  // Reachable target beside the ring.
  EXPECT_EQ(p->plan(request({1, 1}, {19, 15}, 0.2)).status, PlanStatus::kExact);
}

TEST(GridAStarPlanner, CachesRasterPerClearanceAndClears) {
  ObstacleWorld world;
  world.add(circle(5, 5, 1.0));
  PlanningSpace space{&world, nullptr, {0, 0, 10, 10}};
  GridAStarPlanner p(space, GridAStarPlannerOptions{});
  const OccupancyGrid& g1 = p.gridFor(0.5);
  EXPECT_EQ(&g1, &p.gridFor(0.5));
  EXPECT_EQ(g1.width, 20);
  EXPECT_EQ(g1.height, 20);
  const OccupancyGrid& g2 = p.gridFor(1.0);
  int blocked1 = 0, blocked2 = 0;
  for (auto c : p.gridFor(0.5).blocked) blocked1 += c;
  for (auto c : g2.blocked) blocked2 += c;
  EXPECT_LT(blocked1, blocked2);  // more inflation, more blocked cells
  const PlanResult before = p.plan(request({1, 1}, {9, 9}, 0.5));
  p.clear();
  const PlanResult after = p.plan(request({1, 1}, {9, 9}, 0.5));
  ASSERT_EQ(after.status, PlanStatus::kExact);
  EXPECT_EQ(before.path, after.path);
  EXPECT_EQ(before.expansions, after.expansions);
}

TEST(GridAStarPlanner, GivenGridInCellUnits) {
  // The grid (rows top first):   y=2: . . .
  //                              y=1: . # .
  //                              y=0: . . .
  OccupancyGrid g;
  g.width = 3;
  g.height = 3;
  g.blocked = {0, 0, 0, 0, 1, 0, 0, 0, 0};
  PlanningSpace space{nullptr, &g, {0, 0, 3, 3}};
  auto raw = make(space, {{"smooth", "false"}});
  const PlanResult r = raw->plan(request({0.5, 0.5}, {2.5, 2.5}, 0.0));
  ASSERT_EQ(r.status, PlanStatus::kExact);
  // No corner cutting around the centre block: 2 straight + ... = 4 cells of length 1.
  EXPECT_DOUBLE_EQ(r.length, 4.0);
  auto cut = make(space, {{"smooth", "false"}, {"corner_cutting", "true"}});
  EXPECT_NEAR(cut->plan(request({0.5, 0.5}, {2.5, 2.5}, 0.0)).length, 1.0 + std::sqrt(2.0) + 1.0, 1e-12);
  auto four = make(space, {{"smooth", "false"}, {"connectivity", "4"}});
  EXPECT_DOUBLE_EQ(four->plan(request({0.5, 0.5}, {2.5, 2.5}, 0.0)).length, 4.0);
  EXPECT_EQ(raw->plan(request({1.5, 1.5}, {0.5, 0.5}, 0.0)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(raw->plan(request({0.5, 0.5}, {1.2, 1.7}, 0.0)).status, PlanStatus::kInvalidGoal);
  // The far edge belongs to the last cell.
  EXPECT_EQ(raw->plan(request({0.0, 0.0}, {3.0, 3.0}, 0.0)).status, PlanStatus::kExact);
}

int countBlocked(const OccupancyGrid& g) {
  int n = 0;
  for (auto c : g.blocked) n += c;
  return n;
}

TEST(GridAStarPlanner, GivenGridInflatedByClearance) {
  OccupancyGrid g;
  g.width = g.height = 7;
  g.blocked.assign(49, 0);
  g.blocked[3 * 7 + 3] = 1;  // one blocked cell in the middle
  EXPECT_EQ(countBlocked(inflateGrid(g, 0.0)), 1);
  EXPECT_EQ(countBlocked(inflateGrid(g, 0.5)), 9);    // the 8 touching cells (gap 0)
  EXPECT_EQ(countBlocked(inflateGrid(g, 1.0)), 9);    // gap exactly 1 keeps the clearance
  EXPECT_EQ(countBlocked(inflateGrid(g, 1.01)), 21);  // + the 12 cells one cell away (5x5 minus corners)
  OccupancyGrid coarse = g;
  coarse.resolution = 2.0;  // clearance is in the grid's units: 1.01 m is half a cell here
  EXPECT_EQ(countBlocked(inflateGrid(coarse, 1.01)), 9);

  PlanningSpace space{nullptr, &g, {0, 0, 7, 7}};
  auto p = make(space, {{"smooth", "false"}});
  // (0,3) -> (6,3) passes the block: straight at clearance 0, around it at clearance 1.
  PlanRequest req = request({0.5, 3.5}, {6.5, 3.5}, 0.0);
  // No corner cutting past the block: 4 axis moves and 2 diagonals, e.g. (1,3) (2,2) ... (5,3).
  EXPECT_NEAR(p->plan(req).length, 4.0 + 2.0 * std::sqrt(2.0), 1e-12);
  req.clearance = 1.0;
  const PlanResult r = p->plan(req);
  ASSERT_EQ(r.status, PlanStatus::kExact);
  for (const Vec2& q : r.path) EXPECT_GE(std::max(std::abs(q.x - 3.5), std::abs(q.y - 3.5)), 2.0 - 1e-12);
  req.start = {2.5, 3.5};  // touching the blocked cell: not clear at 1
  EXPECT_EQ(p->plan(req).status, PlanStatus::kInvalidStart);
}

TEST(GridAStarPlanner, TimeoutAndCancel) {
  ObstacleWorld world;
  world.add(box(50, 0, 51, 99.5));
  world.add(box(50, 99.6, 51, 100));  // a slit too narrow for the clearance: no path, large search
  PlanningSpace space{&world, nullptr, {0, 0, 100, 100}};
  auto p = make(space, {{"resolution", "0.1"}});
  PlanRequest req = request({1, 1}, {99, 1}, 0.2);
  req.time_budget_s = 1e-9;
  EXPECT_EQ(p->plan(req).status, PlanStatus::kTimeout);
  std::atomic<bool> cancel{true};
  req.time_budget_s = 10.0;
  req.cancel = &cancel;
  EXPECT_EQ(p->plan(req).status, PlanStatus::kCancelled);
}

TEST(GridAStarPlanner, PathStaysInsideBoundsNotMultipleOfResolution) {
  // 10.2 m at 0.5 m: 21 cells, the last one reaches 10.5 and its centre (10.25) lies outside.
  ObstacleWorld world;
  world.add(box(4, 0, 5, 9.5));  // forces the path up to the top row
  PlanningSpace space{&world, nullptr, {0, 0, 10.2, 10.2}};
  auto p = make(space, {{"smooth", "false"}});
  const PlanResult r = p->plan(request({0.3, 10.1}, {10.1, 10.1}, 0.1));
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
  double top = 0.0;
  for (const Vec2& q : r.path) {
    EXPECT_TRUE(space.bounds.contains(q)) << q.x << ", " << q.y;
    top = std::max(top, q.y);
  }
  EXPECT_DOUBLE_EQ(top, 10.2);  // a top-row centre, pulled back onto the boundary
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(world.segmentFree(r.path[i - 1], r.path[i], 0.1));
}

TEST(GridAStarPlanner, RefusesHugeRasters) {
  ObstacleWorld world;
  PlanningSpace space{&world, nullptr, {0, 0, 1000, 1000}};
  EXPECT_THROW(make(space, {{"resolution", "0.01"}}), std::invalid_argument);  // 1e10 cells
  EXPECT_NO_THROW(make(space, {{"resolution", "1"}}));
}

TEST(StraightPlanner, SegmentAndBounds) {
  ObstacleWorld world;
  world.add(circle(5, 5, 1.0));
  PlanningSpace space{&world, nullptr, {0, 0, 10, 10}};
  auto p = PlannerRegistry::instance().create("straight", {}, space);
  const PlanResult r = p->plan(request({1, 1}, {9, 9}, 0.5));
  ASSERT_EQ(r.status, PlanStatus::kExact);  // straight through the obstacle, by design
  EXPECT_EQ(r.path, (std::vector<Vec2>{{1, 1}, {9, 9}}));
  EXPECT_DOUBLE_EQ(r.length, std::sqrt(128.0));
  EXPECT_EQ(p->plan(request({11, 1}, {9, 9}, 0.5)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(p->plan(request({1, 1}, {9, -9}, 0.5)).status, PlanStatus::kInvalidGoal);
}

}  // namespace
}  // namespace swarmform::planners
