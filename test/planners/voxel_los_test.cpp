// 3D line of sight (an exact voxel traversal with a supercover at edges and corners) and voxel path
// smoothing. Hand-worked cases in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planners/grid_astar.h"
#include "planners/los_smoothing.h"

namespace swarmform::planners {
namespace {

using collision::VoxelCell;
using collision::VoxelGrid;

void block(VoxelGrid& g, int x, int y, int z) { g.blocked[g.index(x, y, z)] = 1; }

TEST(VoxelLineOfSight, ThroughTheCentreOfABlockedVoxel) {
  VoxelGrid g = collision::makeVoxelGrid(5, 5, 5);
  EXPECT_TRUE(voxelLineOfSight(g, {0, 0, 0}, {4, 4, 4}, false));
  block(g, 2, 2, 2);
  EXPECT_FALSE(voxelLineOfSight(g, {0, 0, 0}, {4, 4, 4}, false));
  EXPECT_FALSE(voxelLineOfSight(g, {2, 2, 2}, {2, 2, 2}, false));  // a blocked end
  EXPECT_TRUE(voxelLineOfSight(g, {0, 0, 0}, {4, 0, 0}, false));
}

// (0,0,0) -> (2,1,0): the segment from centre (0.5, 0.5) to (2.5, 1.5) crosses x = 1 at t = 1/4,
// y = 1 at t = 1/2, x = 2 at t = 3/4, so it visits (0,0), (1,0), (1,1), (2,1) and never (0,1).
TEST(VoxelLineOfSight, VisitsExactlyTheVoxelsItCrosses) {
  VoxelGrid g = collision::makeVoxelGrid(3, 2, 1);
  block(g, 0, 1, 0);
  EXPECT_TRUE(voxelLineOfSight(g, {0, 0, 0}, {2, 1, 0}, false));
  g = collision::makeVoxelGrid(3, 2, 1);
  block(g, 1, 0, 0);
  EXPECT_FALSE(voxelLineOfSight(g, {0, 0, 0}, {2, 1, 0}, false));
}

// Through a corner (all three boundaries at once) every voxel touching it must be free: (0,0,0) ->
// (1,1,1) with (1,0,0) blocked is refused, as voxel A* refuses the move; along an edge the same.
TEST(VoxelLineOfSight, SupercoverAtCornersAndEdges) {
  VoxelGrid g = collision::makeVoxelGrid(2, 2, 2);
  block(g, 1, 0, 0);
  EXPECT_FALSE(voxelLineOfSight(g, {0, 0, 0}, {1, 1, 1}, false));
  EXPECT_TRUE(voxelLineOfSight(g, {0, 0, 0}, {1, 1, 1}, true));
  VoxelGrid flat = collision::makeVoxelGrid(2, 2, 1);
  block(flat, 1, 0, 0);
  EXPECT_FALSE(voxelLineOfSight(flat, {0, 0, 0}, {1, 1, 0}, false));
  EXPECT_TRUE(voxelLineOfSight(flat, {0, 0, 0}, {1, 1, 0}, true));
  // (0,0,0) -> (2,2,1) crosses the edge x = y = 1 at t = 1/4 with z still inside its voxel:
  // (1,0,0) blocked beside that edge refuses it.
  VoxelGrid g3 = collision::makeVoxelGrid(3, 3, 2);
  block(g3, 1, 0, 0);
  EXPECT_FALSE(voxelLineOfSight(g3, {0, 0, 0}, {2, 2, 1}, false));
  g3.blocked[g3.index(1, 0, 0)] = 0;
  // (1,0,1) touches neither edge crossing (t = 1/4 at z = 0; t = 3/4 between (1,1,1) and (2,2,1)).
  block(g3, 1, 0, 1);
  EXPECT_TRUE(voxelLineOfSight(g3, {0, 0, 0}, {2, 2, 1}, false));
}

TEST(VoxelLineOfSight, GenericTraversalAgreesWithTheTwoDOne) {
  std::mt19937 rng(9);
  std::bernoulli_distribution wall(0.25);
  OccupancyGrid g;
  g.width = 17;
  g.height = 13;
  g.blocked.resize(17 * 13);
  for (auto& b : g.blocked) b = wall(rng) ? 1 : 0;
  std::uniform_int_distribution<int> px(0, 16), py(0, 12);
  for (int k = 0; k < 3000; ++k) {
    const GridCell a{px(rng), py(rng)}, b{px(rng), py(rng)};
    for (bool cut : {false, true})
      ASSERT_EQ(gridLineOfSight(g, a, b, cut), gridLineOfSightGeneric(g, a, b, cut))
          << a.x << "," << a.y << " -> " << b.x << "," << b.y << " cut " << cut;
  }
}

// Independent check: points sampled densely along the segment (off the lattice) lie in free voxels.
bool sampledFree(const VoxelGrid& g, VoxelCell a, VoxelCell b) {
  for (int s = 0; s <= 4000; ++s) {
    const double t = s / 4000.0;
    const double x = a.x + 0.5 + t * (b.x - a.x), y = a.y + 0.5 + t * (b.y - a.y), z = a.z + 0.5 + t * (b.z - a.z);
    if (std::fmod(x, 1.0) == 0.0 || std::fmod(y, 1.0) == 0.0 || std::fmod(z, 1.0) == 0.0) continue;  // on a face
    if (g.isBlocked(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)), static_cast<int>(std::floor(z))))
      return false;
  }
  return true;
}

TEST(VoxelSmoothing, NeverLongerNeverThroughABlockedVoxel) {
  std::mt19937 rng(4);
  for (int world = 0; world < 5; ++world) {
    VoxelGrid g = collision::makeVoxelGrid(20, 16, 12);
    std::bernoulli_distribution wall(0.2);
    for (auto& b : g.blocked) b = wall(rng) ? 1 : 0;
    g.blocked[0] = g.blocked.back() = 0;
    VoxelAStar astar;
    const VoxelSearchResult r = astar.search(g, {0, 0, 0}, {19, 15, 11});
    if (r.status != GridSearchStatus::kFound) continue;
    const std::vector<VoxelCell> smooth = smoothVoxels(g, r.cells, false);
    EXPECT_LE(voxelPathLength(smooth), r.cost + 1e-9);
    EXPECT_EQ(smooth.front(), r.cells.front());
    EXPECT_EQ(smooth.back(), r.cells.back());
    for (std::size_t k = 1; k < smooth.size(); ++k) {
      EXPECT_TRUE(voxelLineOfSight(g, smooth[k - 1], smooth[k], false));
      EXPECT_TRUE(sampledFree(g, smooth[k - 1], smooth[k]));
    }
  }
  // A staircase on an empty grid becomes one segment: length sqrt(4^2 + 4^2 + 2^2) = 6.
  const VoxelGrid empty = collision::makeVoxelGrid(5, 5, 5);
  const std::vector<VoxelCell> stairs{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 2}, {4, 4, 2}};
  const std::vector<VoxelCell> line = smoothVoxels(empty, stairs, false);
  ASSERT_EQ(line.size(), 2u);
  EXPECT_NEAR(voxelPathLength(line), 6.0, 1e-12);
}

}  // namespace
}  // namespace swarmform::planners
