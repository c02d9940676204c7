// The voxel grid: layout (x fastest, then y, z), its planning memory refused before allocating, and
// clearance inflation in metres. Hand-worked counts in the comments.
#include <gtest/gtest.h>

#include <stdexcept>

#include "collision/occupancy_grid.h"

namespace swarmform::collision {
namespace {

void block(VoxelGrid& g, int x, int y, int z) { g.blocked[g.index(x, y, z)] = 1; }

TEST(VoxelGridMemory, RefusedBeforeAllocating) {
  // 896 x 390 x 255 = 89,107,200 voxels x 14 bytes = 1.25 GB: plannable.
  EXPECT_EQ(voxelGridSizeProblem(896, 390, 255), "");
  // Ten times deeper: 12.48 GB, refused with the size and the limit.
  EXPECT_EQ(voxelGridSizeProblem(896, 390, 2550),
            "voxel grid of 896 x 390 x 2550 = 891072000 voxels needs 12.48 GB to plan (limit 2.00 GB)");
  // No overflow on absurd sizes.
  EXPECT_NE(voxelGridSizeProblem(2'000'000'000, 2'000'000'000, 2'000'000'000), "");
  EXPECT_NE(voxelGridSizeProblem(0, 5, 5), "");
  EXPECT_THROW(makeVoxelGrid(100000, 100000, 100000), std::length_error);
  const VoxelGrid g = makeVoxelGrid(3, 4, 5);
  EXPECT_EQ(g.blocked.size(), 60u);
  // x fastest, then y, then z.
  EXPECT_EQ(g.index(1, 0, 0), 1u);
  EXPECT_EQ(g.index(0, 1, 0), 3u);
  EXPECT_EQ(g.index(0, 0, 1), 12u);
}

// A blocked centre voxel of a 5x5x5 grid (resolution 1): a clearance of 0.5 or 1 m blocks its 26
// neighbours (gap 0); 1.01 m also blocks the voxels one step further along one axis (gap 1 on one
// axis: 3 axes x 2 sides x 9 = 54), 27 + 54 = 81. At resolution 0.5 the same in half the metres.
TEST(VoxelInflation, ClearanceInMetres) {
  VoxelGrid g = makeVoxelGrid(5, 5, 5);
  block(g, 2, 2, 2);
  auto count = [](const VoxelGrid& v) {
    int n = 0;
    for (auto b : v.blocked) n += b;
    return n;
  };
  EXPECT_EQ(count(inflate(g, 0.0)), 1);
  EXPECT_EQ(count(inflate(g, 0.5)), 27);
  EXPECT_EQ(count(inflate(g, 1.0)), 27);
  EXPECT_EQ(count(inflate(g, 1.01)), 81);
  g.resolution = 0.5;
  EXPECT_EQ(count(inflate(g, 0.505)), 81);
  EXPECT_EQ(count(inflate(g, 0.5)), 27);
}

}  // namespace
}  // namespace swarmform::collision
