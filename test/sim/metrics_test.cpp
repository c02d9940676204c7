#include "sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "collision/world.h"
#include "sim/spatial_index.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

using formation::Pose;
using formation::ShapeLayers;

// 4 x 2 black block, K = 2 -> padded 8 x 6 raster, black at cols 2..5, rows 2..3.
// N = 8, r_avoid = 1: l = 0.5 sqrt(pi * 8 / 8) = 0.886, so floor(r_avoid / l) = 1 (3 x 3 marks).
class SmallLayout : public ::testing::Test {
 protected:
  SmallLayout() : layers(test::blockRaster(4, 2, 0, 0, 4, 2), 2, 8, 1.0) {}
  Vec2 at(int col, int row) const { return layers.cellCenter(pose, col, row); }
  ShapeLayers layers;
  Pose pose{{10.0, -3.0}, 0.0};
};

TEST_F(SmallLayout, GeometryIsAsHandComputed) {
  ASSERT_EQ(layers.width(), 8);
  ASSERT_EQ(layers.height(), 6);
  EXPECT_NEAR(layers.cellSide(), 0.5 * std::sqrt(std::numbers::pi), 1e-12);
  ShapeScorer scorer(layers, 1.0);
  EXPECT_EQ(scorer.markHalfWidth(), 1);
}

TEST_F(SmallLayout, CoverageMarksSquaresAroundAgents) {
  ShapeScorer scorer(layers, 1.0);
  // One agent at the top-left black cell marks cols 1..3 x rows 1..3: black {2,3} x {2,3} = 4 of 8.
  std::vector<Vec2> one{at(2, 2)};
  EXPECT_DOUBLE_EQ(scorer.coverage(pose, one), 0.5);
  // A second at (3, 2) adds col 4: {2,3,4} x {2,3} = 6 of 8 (overlaps are counted once).
  std::vector<Vec2> two{at(2, 2), at(3, 2)};
  EXPECT_DOUBLE_EQ(scorer.coverage(pose, two), 0.75);
  // Plus one at (5, 3): all 8.
  std::vector<Vec2> three{at(2, 2), at(3, 2), at(5, 3)};
  EXPECT_DOUBLE_EQ(scorer.coverage(pose, three), 1.0);
  // An agent outside the raster marks nothing, even if its square would reach in.
  std::vector<Vec2> outside{at(-1, 2)};
  EXPECT_DOUBLE_EQ(scorer.coverage(pose, outside), 0.0);
  // A white padding cell next to the black block still marks the black cells in its square.
  std::vector<Vec2> ring{at(1, 1)};
  EXPECT_DOUBLE_EQ(scorer.coverage(pose, ring), 1.0 / 8.0);
}

TEST_F(SmallLayout, EnteringCountsBlackAndFirstRing) {
  ShapeScorer scorer(layers, 1.0);
  // black (delta 0), first ring (delta 1/2), second ring (delta 1), outside the raster.
  std::vector<Vec2> p{at(2, 2), at(1, 2), at(0, 2), at(-3, 2)};
  EXPECT_DOUBLE_EQ(scorer.entering(pose, p), 0.5);
  std::vector<Vec2> q{at(6, 4), at(5, 3)};  // ring corner + black
  EXPECT_DOUBLE_EQ(scorer.entering(pose, q), 1.0);
}

TEST_F(SmallLayout, RotatedPoseUsesTheLayerFrame) {
  const Pose turned{{10.0, -3.0}, std::numbers::pi / 2};
  ShapeScorer scorer(layers, 1.0);
  const Vec2 local = at(5, 3) - pose.center;
  // The same cell seen through a layer turned by 90 degrees sits at the rotated offset.
  std::vector<Vec2> p{turned.center + core::rotate(local, std::numbers::pi / 2)};
  EXPECT_DOUBLE_EQ(scorer.coverage(turned, p), 0.5);
  EXPECT_DOUBLE_EQ(scorer.entering(turned, p), 1.0);
  // Unrotated position under the turned layer is not in the black block any more.
  std::vector<Vec2> q{at(5, 3)};  // lands on cell (3, 5) of the turned layer, delta 1
  EXPECT_LT(scorer.entering(turned, q), 1.0);
}

TEST(Uniformity, SumOfSquaredDeviationsOfNearestNeighbourDistance) {
  std::vector<Vec2> p{{0, 0}, {1, 0}, {3, 0}};
  formation::Neighbours nb;
  SpatialIndex index;
  index.build(p, 2.5, nb);
  // d = 1, 1, 2; mean 4/3; sum of squares = 1/9 + 1/9 + 4/9.
  EXPECT_NEAR(uniformity(p, nb, 2.5), 6.0 / 9.0, 1e-12);
  // An isolated agent counts r_sense: d = 1, 1, 2, 2.5; mean 1.625.
  p.push_back({100, 0});
  index.build(p, 2.5, nb);
  EXPECT_NEAR(uniformity(p, nb, 2.5), 2 * 0.625 * 0.625 + 0.375 * 0.375 + 0.875 * 0.875, 1e-12);
  // A perfect lattice is perfectly uniform.
  std::vector<Vec2> grid;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) grid.push_back({1.0 * i, 1.0 * j});
  index.build(grid, 2.5, nb);
  EXPECT_NEAR(uniformity(grid, nb, 2.5), 0.0, 1e-12);
}

TEST(Polarisation, NormOfSumOverSumOfNorms) {
  std::vector<Vec2> v{{1, 0}, {1, 0}, {-1, 0}};
  EXPECT_NEAR(polarisation(v), 1.0 / 3.0, 1e-12);
  std::vector<Vec2> w{{3, 4}, {0, 0}};
  EXPECT_NEAR(polarisation(w), 1.0, 1e-12);
  std::vector<Vec2> still{{0, 0}, {0, 0}};
  EXPECT_EQ(polarisation(still), 0.0);
}

TEST(MeanPose, ArithmeticCentreCircularHeading) {
  std::vector<Pose> p{{{0, 0}, 0.1}, {{2, 4}, -0.1}};
  const Pose m = meanPose(p);
  EXPECT_NEAR(m.center.x, 1.0, 1e-12);
  EXPECT_NEAR(m.center.y, 2.0, 1e-12);
  EXPECT_NEAR(m.heading, 0.0, 1e-12);
  // Across the +-pi seam the circular mean is pi, not 0.
  std::vector<Pose> q{{{0, 0}, 3.1}, {{0, 0}, -3.1}};
  EXPECT_NEAR(std::abs(meanPose(q).heading), std::numbers::pi, 1e-9);
  std::vector<Pose> same{{{0.1, 0.7}, 0.3}, {{0.1, 0.7}, 0.3}, {{0.1, 0.7}, 0.3}};
  EXPECT_EQ(meanPose(same).center, (Vec2{0.1, 0.7}));
  EXPECT_EQ(meanPose(same).heading, 0.3);
}

TEST(SafetyMonitor, CountsContactEventsOnceAndTracksMinima) {
  collision::ObstacleWorld world;
  collision::Obstacle o;
  o.type = "point";
  o.circles.push_back({{10.0, 0.0}, 0.0});
  world.add(o);
  SafetyMonitor mon(&world, 0.2);
  SpatialIndex index;
  formation::Neighbours nb;
  auto step = [&](std::vector<Vec2> p) {
    index.build(p, 2.5, nb);
    mon.update(p, nb, 2.5);
  };
  step({{0, 0}, {1, 0}, {5, 0}});
  EXPECT_EQ(mon.collisions(), 0u);
  EXPECT_NEAR(mon.minSeparation(), 1.0, 1e-12);
  EXPECT_NEAR(mon.minObstacleClearance(), 5.0, 1e-9);
  step({{0, 0}, {0.3, 0}, {5, 0}});  // overlap begins (0.3 < 0.4)
  EXPECT_EQ(mon.agentCollisions(), 1u);
  step({{0, 0}, {0.35, 0}, {5, 0}});  // still the same contact
  EXPECT_EQ(mon.agentCollisions(), 1u);
  step({{0, 0}, {0.4, 0}, {5, 0}});  // exactly touching is not an overlap
  EXPECT_EQ(mon.currentContacts(), 0u);
  step({{0, 0}, {0.1, 0}, {9.9, 0}});  // a new agent contact and an obstacle contact
  EXPECT_EQ(mon.agentCollisions(), 2u);
  EXPECT_EQ(mon.obstacleCollisions(), 1u);
  EXPECT_EQ(mon.collisions(), 3u);
  EXPECT_EQ(mon.maxSimultaneous(), 2u);
  EXPECT_NEAR(mon.minSeparation(), 0.1, 1e-12);
  EXPECT_NEAR(mon.minObstacleClearance(), 0.1, 1e-9);
  step({{0, 0}, {3, 0}, {7, 0}});
  EXPECT_EQ(mon.currentContacts(), 0u);
  EXPECT_NEAR(mon.lastMinSeparation(), 2.5, 1e-12);  // capped at r_sense
  EXPECT_EQ(mon.collisions(), 3u);
}

}  // namespace
}  // namespace swarmform::sim
