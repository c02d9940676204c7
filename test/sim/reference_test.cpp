#include "sim/reference.h"

#include <gtest/gtest.h>

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

// (0,0) -> (3,0) -> (3,4): length 7, a corner at s = 3.
TEST(PathReference, ArcLengthLookups) {
  const PathReference path({{0, 0}, {3, 0}, {3, 0}, {3, 4}});  // the repeated point is dropped
  EXPECT_DOUBLE_EQ(path.length(), 7.0);
  EXPECT_EQ(path.points().size(), 3u);
  EXPECT_EQ(path.pointAt(1.5), (Vec2{1.5, 0}));
  EXPECT_EQ(path.pointAt(5.0), (Vec2{3, 2}));
  EXPECT_EQ(path.pointAt(-1.0), (Vec2{0, 0}));
  EXPECT_EQ(path.pointAt(99.0), (Vec2{3, 4}));
  EXPECT_EQ(path.tangentAt(1.0), (Vec2{1, 0}));
  EXPECT_EQ(path.tangentAt(3.0), (Vec2{0, 1}));  // the later segment at a vertex
  EXPECT_DOUBLE_EQ(path.project({4, 1}), 4.0);   // nearest point (3, 1)
  EXPECT_DOUBLE_EQ(path.project({-2, -2}), 0.0);
  EXPECT_DOUBLE_EQ(path.project({3, 9}), 7.0);
  EXPECT_DOUBLE_EQ(path.distanceTo({1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(path.distanceTo({5, 5}), std::sqrt(5.0));
}

TEST(PathReference, CarrotIsLookaheadAheadOfTheProjectedEstimate) {
  const PathReference path({{0, 0}, {3, 0}, {3, 4}});
  EXPECT_EQ(carrot(path, {1, -1}, 3.0), (Vec2{3, 1}));  // s = 1 + 3 = 4
  EXPECT_EQ(carrot(path, {2, 3}, 10.0), (Vec2{3, 4}));  // clamped at the goal
  EXPECT_EQ(carrot(path, {0.5, 0.2}, 0.0), (Vec2{0.5, 0}));
  // Motion: s(t) = min(speed t, L).
  const ReferenceMotion m{2.0};
  EXPECT_DOUBLE_EQ(m.arcAt(1.5, path.length()), 3.0);
  EXPECT_DOUBLE_EQ(m.arcAt(10.0, path.length()), 7.0);
}

TEST(PathReference, SinglePointAndErrors) {
  const PathReference point({{2, 2}});
  EXPECT_EQ(point.length(), 0.0);
  EXPECT_EQ(point.pointAt(3.0), (Vec2{2, 2}));
  EXPECT_EQ(point.tangentAt(0.0), (Vec2{}));
  EXPECT_EQ(point.project({9, 9}), 0.0);
  EXPECT_THROW(PathReference(std::vector<Vec2>{}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmform::sim
