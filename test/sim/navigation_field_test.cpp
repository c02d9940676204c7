// The navigation field on the swarm's map (sim/navigation_field.h, issue 29): distances around an
// obstacle, the direction an agent behind a wall is sent, and the cell beside a blocked one.
#include "sim/navigation_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "collision/world.h"

namespace swarmform::sim {
namespace {

collision::Obstacle box(Vec2 lo, Vec2 hi) {
  collision::Obstacle o;
  o.convex_pieces.push_back({{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}});
  return o;
}

TEST(NavigationField, DistancesOnAnOpenGridAreOctileLengths) {
  // 10 x 10 m, 1 m cells, goal in cell (5, 5) (centre (5.5, 5.5)). From cell (1, 5): 4 straight steps;
  // from cell (1, 1): 4 diagonal steps, 4 sqrt(2).
  collision::ObstacleWorld empty;
  NavigationField f({0, 0, 10, 10}, 1.0);
  f.build(empty, {5.5, 5.5}, 0.3);
  EXPECT_DOUBLE_EQ(f.distanceToGoal({1.5, 5.5}), 4.0);
  EXPECT_NEAR(f.distanceToGoal({1.5, 1.5}), 4.0 * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isinf(f.distanceToGoal({-1, 5})));  // off the grid
  const Vec2 d = f.direction({1.5, 5.5}, 2);  // two cells on: (3.5, 5.5), straight +x
  EXPECT_NEAR(d.x, 1.0, 1e-12);
  EXPECT_NEAR(d.y, 0.0, 1e-12);
}

TEST(NavigationField, AnAgentBehindAWallIsSentAroundItsEnd) {
  // A wall x 4..5, y 0..8 between the agent at (2.5, 4.5) and the goal (7.5, 4.5); the only way is
  // over its top (y > 8 + clearance). The straight pull (+x) runs into the wall; the field points up.
  collision::ObstacleWorld w;
  w.add(box({4, 0}, {5, 8}));
  NavigationField f({0, 0, 10, 10}, 0.5);
  f.build(w, {7.5, 4.5}, 0.3);
  const Vec2 d = f.direction({2.5, 4.5});
  EXPECT_GT(d.y, 0.7);
  EXPECT_LT(std::abs(d.x), 0.7);
  // Around the top: at least up to y = 8.3 and back down, longer than the straight 5 m.
  EXPECT_GT(f.distanceToGoal({2.5, 4.5}), 2.0 * (8.3 - 4.5));
  // Hidden (not yet on the swarm's map), the wall is not there for the field.
  w.setHidden(0, true);
  f.build(w, {7.5, 4.5}, 0.3);
  EXPECT_GT(f.direction({2.5, 4.5}).x, 0.99);
}

TEST(NavigationField, AnAgentInsideTheClearanceUsesTheNearestReachableCell) {
  // The agent 0.1 m from the wall (its own cell within the 0.3 m clearance): a direction still comes.
  collision::ObstacleWorld w;
  w.add(box({4, 0}, {5, 8}));
  NavigationField f({0, 0, 10, 10}, 0.5);
  f.build(w, {7.5, 4.5}, 0.3);
  EXPECT_TRUE(std::isinf(f.distanceToGoal({3.9, 4.5})));
  const Vec2 d = f.direction({3.9, 4.5});
  EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  EXPECT_GT(d.y, 0.0);
}

TEST(NavigationField, ALineIsClearOnlyOverReachableCells) {
  // The wall x 4..5, y 0..8 with 0.3 m clearance blocks the 0.5 m cells whose centres lie within 0.3 m
  // of it: x 3.5..5.5 below y 8, and x 4..5 from y 8 to 8.5 (the corner cells' centres are 0.35 m off).
  // (2.5, 4.5) -> (7.5, 4.5) crosses it; (2.5, 9.5) -> (7.5, 9.5) passes above it; a line off the grid
  // is not clear; an unbuilt field has no clear line.
  collision::ObstacleWorld w;
  w.add(box({4, 0}, {5, 8}));
  NavigationField f({0, 0, 10, 10}, 0.5);
  EXPECT_FALSE(f.lineClear({2.5, 9.5}, {7.5, 9.5}));
  f.build(w, {7.5, 4.5}, 0.3);
  EXPECT_FALSE(f.lineClear({2.5, 4.5}, {7.5, 4.5}));
  EXPECT_TRUE(f.lineClear({2.5, 9.5}, {7.5, 9.5}));
  EXPECT_TRUE(f.lineClear({7.5, 4.5}, {7.5, 4.5}));  // a point on a reachable cell
  // Only the last sample (5.3, 4.5) lies in a blocked cell (x 5..5.5); samples at 6.0, 5.77, 5.53 do not.
  EXPECT_FALSE(f.lineClear({6.0, 4.5}, {5.3, 4.5}));
  EXPECT_FALSE(f.lineClear({5.3, 4.5}, {6.0, 4.5}));
  EXPECT_FALSE(f.lineClear({2.5, 9.5}, {12.5, 9.5}));
  // Just over the blocked cells' top (y 8.5): clear at y = 8.6, not at 8.4.
  EXPECT_TRUE(f.lineClear({2.5, 8.6}, {7.5, 8.6}));
  EXPECT_FALSE(f.lineClear({2.5, 8.4}, {7.5, 8.4}));
  EXPECT_EQ(f.goal(), (Vec2{7.5, 4.5}));
}

TEST(NavigationField, ADiagonalStepNeverCutsBetweenTwoBlockedCells) {
  // 3 x 3 m, 1 m cells, goal in cell (0, 0). Small boxes block cells (1, 0) and (0, 1) (their centres
  // within the 0.1 m clearance; every other centre is 0.8 m or more from both). The goal's only free
  // neighbour is the diagonal (1, 1), between the two blocked cells: that step would cut past both
  // obstacles' corners, so nothing reaches the goal. Cutting it, cell (1, 1) would be sqrt(2) away.
  collision::ObstacleWorld w;
  w.add(box({1.3, 0.3}, {1.7, 0.7}));
  w.add(box({0.3, 1.3}, {0.7, 1.7}));
  NavigationField f({0, 0, 3, 3}, 1.0);
  f.build(w, {0.5, 0.5}, 0.1);
  EXPECT_DOUBLE_EQ(f.distanceToGoal({0.5, 0.5}), 0.0);
  EXPECT_TRUE(std::isinf(f.distanceToGoal({1.5, 1.5})));
  EXPECT_TRUE(std::isinf(f.distanceToGoal({2.5, 2.5})));
  // One box gone: cell (1, 1) is reached straight through (1, 0), then up: 2 m, not sqrt(2) past the
  // remaining box's corner.
  collision::ObstacleWorld one;
  one.add(box({0.3, 1.3}, {0.7, 1.7}));
  f.build(one, {0.5, 0.5}, 0.1);
  EXPECT_DOUBLE_EQ(f.distanceToGoal({1.5, 1.5}), 2.0);
}

}  // namespace
}  // namespace swarmform::sim
