// D* Lite in 3D (BasicDStarLite<3>): the same template as 2D, on a VoxelGrid with voxel A*'s rule.
// Its path equals voxel A*'s from scratch, before and after voxels change; costs worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planners/dstar_lite.h"
#include "planners/grid_astar.h"

namespace swarmform::planners {
namespace {

void expectSameAsAStar(VoxelDStarLite& d, VoxelCell s, const std::string& where) {
  const VoxelSearchResult got = d.search(s);
  VoxelAStar astar;
  const VoxelSearchResult want = astar.search(d.grid(), s, d.goal());
  ASSERT_EQ(got.status, want.status) << where;
  EXPECT_EQ(got.cells, want.cells) << where;
  EXPECT_NEAR(got.cost, want.cost, 1e-9) << where;
  EXPECT_EQ(d.fallbacks(), 0u) << where;
}

// 5 x 5 x 3, the z = 1 layer blocked but for two holes, (0,4,1) and (4,4,1). From (0,0,0) to
// (0,0,2): through the near hole 4 + 1 + 1 + 4 = 10; once it is blocked, through the far one
// 4 sqrt 2 + 2 + 4 sqrt 2 = 8 sqrt 2 + 2 = 13.3137; open again, 10.
TEST(VoxelDStarLite, ReplansAfterVoxelsBecomeBlocked) {
  VoxelGrid g = collision::makeVoxelGrid(5, 5, 3);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      if (!(y == 4 && (x == 0 || x == 4))) g.blocked[g.index(x, y, 1)] = 1;
  VoxelDStarLite d;
  d.reset(g, {0, 0, 2});
  VoxelSearchResult r = d.search({0, 0, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 10.0, 1e-12);
  EXPECT_TRUE(d.setBlocked({0, 4, 1}, true));
  r = d.search({0, 0, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 8 * std::sqrt(2.0) + 2.0, 1e-12);
  expectSameAsAStar(d, {0, 0, 0}, "near hole closed");
  EXPECT_TRUE(d.setBlocked({4, 4, 1}, true));
  EXPECT_EQ(d.search({0, 0, 0}).status, GridSearchStatus::kNoPath);
  EXPECT_TRUE(d.setBlocked({0, 4, 1}, false));
  EXPECT_TRUE(d.setBlocked({4, 4, 1}, false));
  EXPECT_NEAR(d.search({0, 0, 0}).cost, 10.0, 1e-12);
  // The start moves (the swarm flew on): (0,2,0) is 2 closer.
  EXPECT_NEAR(d.search({0, 2, 0}).cost, 8.0, 1e-12);
  expectSameAsAStar(d, {0, 2, 0}, "start moved");
}

// A blocked edge voxel makes a space diagonal illegal for D* Lite as for A* (the box rule).
TEST(VoxelDStarLite, RefusesCornerCutting) {
  VoxelGrid g = collision::makeVoxelGrid(2, 2, 2);
  g.blocked[g.index(1, 1, 0)] = 1;
  VoxelDStarLite d;
  d.reset(g, {1, 1, 1});
  const VoxelSearchResult r = d.search({0, 0, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  // (0,0,0) -> (0,0,1) -> (1,1,1) or (0,0,0) -> (1,0,1) -> ...: 1 + sqrt 2, not sqrt 3.
  EXPECT_NEAR(r.cost, 1.0 + std::sqrt(2.0), 1e-12);
  expectSameAsAStar(d, {0, 0, 0}, "corner");
}

// A blocked voxel can make a move illegal without being either end of it: (0,0,1) -> (1,1,2) (the
// goal, sqrt 3) spans (1,1,1). Blocking (1,1,1) must update (0,0,1), an edge neighbour of it, though
// the goal's cost did not change: the way becomes (0,0,1) -> (0,0,2) -> (1,1,2), 1 + sqrt 2.
TEST(VoxelDStarLite, ABlockedVoxelInsideAMoveUpdatesItsEnds) {
  VoxelDStarLite d;
  d.reset(collision::makeVoxelGrid(3, 3, 3), {1, 1, 2});
  EXPECT_NEAR(d.search({0, 0, 1}).cost, std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(d.setBlocked({1, 1, 1}, true));
  const VoxelSearchResult r = d.search({0, 0, 1});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 1.0 + std::sqrt(2.0), 1e-12);
  EXPECT_EQ(d.fallbacks(), 0u);  // the repaired costs held: no A* from scratch was needed
}

TEST(VoxelDStarLite, IncrementalEqualsAStarAfterRandomChanges) {
  std::mt19937 rng(21);
  VoxelGrid g = collision::makeVoxelGrid(10, 9, 7);
  std::bernoulli_distribution wall(0.22);
  for (auto& b : g.blocked) b = wall(rng) ? 1 : 0;
  const VoxelCell goal{9, 8, 6};
  g.blocked[g.index(9, 8, 6)] = 0;
  VoxelDStarLite d;
  d.reset(g, goal);
  VoxelCell start{0, 0, 0};
  d.setBlocked(start, false);
  std::uniform_int_distribution<int> px(0, 9), py(0, 8), pz(0, 6);
  for (int round = 0; round < 25; ++round) {
    expectSameAsAStar(d, start, "round " + std::to_string(round));
    for (int k = 0; k < 6; ++k) {
      const VoxelCell c{px(rng), py(rng), pz(rng)};
      if (c == goal || c == start) continue;
      d.setBlocked(c, !d.grid().isBlocked(c.x, c.y, c.z));
    }
    if (round % 5 == 4) {  // the start moves to a free voxel
      const VoxelCell next{px(rng), py(rng), pz(rng)};
      if (!d.grid().isBlocked(next.x, next.y, next.z)) start = next;
    }
  }
}

TEST(VoxelDStarLite, BadRulesAndGoals) {
  VoxelGrid g = collision::makeVoxelGrid(3, 3, 3);
  VoxelDStarLite eight(GridCostRule{8, false});
  EXPECT_THROW(eight.reset(g, {0, 0, 0}), std::invalid_argument);
  VoxelDStarLite d;
  EXPECT_THROW(d.reset(g, {0, 0, 3}), std::invalid_argument);
  VoxelDStarLite six(GridCostRule{6, false});
  six.reset(g, {2, 2, 2});
  EXPECT_NEAR(six.search({0, 0, 0}).cost, 6.0, 1e-12);
}

}  // namespace
}  // namespace swarmform::planners
