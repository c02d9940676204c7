// Exact ties in the nearest-obstacle query: a point exactly equidistant from two obstacles gets the
// smaller obstacle index, whichever obstacle the broad phase visits first. The expected answers are
// written out here, not taken from the brute-force reference (which shares the comparison).
#include <gtest/gtest.h>

#include "test/common/obstacles.h"
#include "collision/world.h"

namespace swarmform::collision {
namespace {

using core::Vec2;

collision::Obstacle circle(double x, double y, double r) { return test::circleObstacle(x, y, r); }

collision::Obstacle box(double x0, double y0, double x1, double y1) { return test::boxObstacle(x0, y0, x1, y1); }

TEST(NearestTie, EquidistantCirclesGoToTheSmallerIndex) {
  ObstacleWorld w;
  w.add(circle(6, 0, 1));                     // index 0, to the right
  w.add(circle(0, 0, 1));                     // index 1, to the left
  const NearestPoint np = w.nearest({3, 0});  // 2 m from both surfaces, exactly
  EXPECT_EQ(np.distance, 2.0);
  EXPECT_EQ(np.obstacle, 0u);
  EXPECT_EQ(np.point, (Vec2{5, 0}));
}

TEST(NearestTie, TheOrderOfAddingDecides) {
  ObstacleWorld w;
  w.add(circle(0, 0, 1));  // index 0, to the left now
  w.add(circle(6, 0, 1));
  const NearestPoint np = w.nearest({3, 0});
  EXPECT_EQ(np.obstacle, 0u);
  EXPECT_EQ(np.point, (Vec2{1, 0}));
}

TEST(NearestTie, EquidistantBoxesAndManyCandidates) {
  // Four boxes around (10, 10): right and below 2 m away, left and above 1 m away (a tie).
  ObstacleWorld w;
  w.add(circle(40, 40, 1));   // index 0, far away: never the answer
  w.add(box(12, 9, 13, 11));  // 1: right, 2 m
  w.add(box(9, 6, 11, 8));    // 2: below, 2 m
  w.add(box(6, 9, 9, 11));    // 3: left, 1 m
  w.add(box(9, 11, 11, 12));  // 4: above, 1 m
  NearestPoint np = w.nearest({10, 10});
  EXPECT_EQ(np.distance, 1.0);
  EXPECT_EQ(np.obstacle, 3u);
  EXPECT_EQ(np.point, (Vec2{9, 10}));
  // Inside two overlapping boxes at the same depth: the smaller index.
  ObstacleWorld inside;
  inside.add(box(0, 0, 4, 2));  // (2, 1) is 1 m deep
  inside.add(box(0, 0, 4, 2));  // the same box again
  np = inside.nearest({2, 1});
  EXPECT_EQ(np.distance, -1.0);
  EXPECT_EQ(np.obstacle, 0u);
}

TEST(NearestTie, NearestWithinListsEveryTiedObstacleInIndexOrder) {
  ObstacleWorld w;
  w.add(circle(6, 0, 1));
  w.add(circle(0, 0, 1));
  w.add(circle(3, 6, 1));  // 5 m away
  std::vector<NearestPoint> out;
  w.nearestWithin({3, 0}, 2.5, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].obstacle, 0u);
  EXPECT_EQ(out[1].obstacle, 1u);
  EXPECT_EQ(out[0].distance, 2.0);
  EXPECT_EQ(out[1].distance, 2.0);
}

}  // namespace
}  // namespace swarmform::collision
