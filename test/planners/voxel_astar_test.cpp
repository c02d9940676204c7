// 3D grid A* (BasicGridAStar<3>): 26-neighbour moves of cost 1, sqrt 2, sqrt 3, no corner cutting
// (every voxel of the box a move spans must be free), the exact octile heuristic. Costs worked by
// hand in the comments; a plain Dijkstra written here, with its own move rule, checks random worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>
#include <stdexcept>

#include "planners/grid_astar.h"

namespace swarmform::planners {
namespace {

const double kS2 = std::sqrt(2.0), kS3 = std::sqrt(3.0);

VoxelGrid emptyGrid(int w, int h, int d) { return collision::makeVoxelGrid(w, h, d); }
void block(VoxelGrid& g, int x, int y, int z) { g.blocked[g.index(x, y, z)] = 1; }

TEST(VoxelAStar, StepCostsAreNamedSquareRoots) {
  EXPECT_DOUBLE_EQ(kDiagonalStepCost, kS2);
  EXPECT_DOUBLE_EQ(kSpaceDiagonalStepCost, kS3);
}

TEST(VoxelAStar, OctileDistanceByHand) {
  // |d| = (3, 1, 2) sorted 3, 2, 1: one space diagonal, one face diagonal, one straight step.
  EXPECT_NEAR(octileDistance3(3, -1, 2), kS3 + kS2 + 1.0, 1e-12);
  EXPECT_NEAR(octileDistance3(0, 0, -4), 4.0, 1e-12);
  EXPECT_NEAR(octileDistance3(2, 2, 0), 2 * kS2, 1e-12);
  EXPECT_NEAR(octileDistance3(-5, 5, 5), 5 * kS3, 1e-12);
  EXPECT_EQ(octileDistance3(0, 0, 0), 0.0);
}

TEST(VoxelAStar, EmptyGridCostsAreOctile) {
  const VoxelGrid g = emptyGrid(3, 3, 3);
  VoxelAStar astar;
  // (0,0,0) -> (2,2,2): two space diagonals, 2 sqrt 3 = 3.4641.
  VoxelSearchResult r = astar.search(g, {0, 0, 0}, {2, 2, 2});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 2 * kS3, 1e-12);
  ASSERT_EQ(r.cells.size(), 3u);
  EXPECT_EQ(r.cells[1], (VoxelCell{1, 1, 1}));
  // (0,0,0) -> (2,1,0): one face diagonal and one straight step, sqrt 2 + 1.
  r = astar.search(g, {0, 0, 0}, {2, 1, 0});
  EXPECT_NEAR(r.cost, kS2 + 1.0, 1e-12);
  // Start == goal: a one-cell path of cost 0.
  r = astar.search(g, {1, 2, 0}, {1, 2, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.cells.size(), 1u);
}

// A space diagonal past one blocked voxel of its 2x2x2 box is refused: (0,0,0) -> (1,1,1) with
// (1,0,0) blocked costs sqrt 2 + 1 = 2.4142 ((0,0,0) -> (0,1,1) -> (1,1,1): the first move's box
// {(0,0,0), (0,1,0), (0,0,1), (0,1,1)} is free), not sqrt 3 = 1.7321. With corner cutting allowed
// it is sqrt 3.
TEST(VoxelAStar, CornerCuttingIsRefused) {
  VoxelGrid g = emptyGrid(2, 2, 2);
  block(g, 1, 0, 0);
  VoxelAStar astar;
  const VoxelSearchResult r = astar.search(g, {0, 0, 0}, {1, 1, 1});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, kS2 + 1.0, 1e-12);
  for (const VoxelCell& c : r.cells) EXPECT_FALSE(g.isBlocked(c.x, c.y, c.z));
  VoxelAStar cutting(GridCostRule{26, true});
  EXPECT_NEAR(cutting.search(g, {0, 0, 0}, {1, 1, 1}).cost, kS3, 1e-12);
}

// A face diagonal past a blocked edge voxel is refused too: 2x2x1 with (1,0,0) blocked,
// (0,0,0) -> (1,1,0) is two straight steps (2), not sqrt 2.
TEST(VoxelAStar, EdgeCuttingIsRefused) {
  VoxelGrid g = emptyGrid(2, 2, 1);
  block(g, 1, 0, 0);
  VoxelAStar astar;
  const VoxelSearchResult r = astar.search(g, {0, 0, 0}, {1, 1, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 2.0, 1e-12);
  ASSERT_EQ(r.cells.size(), 3u);
  EXPECT_EQ(r.cells[1], (VoxelCell{0, 1, 0}));
}

// 3x3x3 with the z = 1 layer blocked but for (2,2,1). (0,0,0) -> (0,0,2) must climb straight
// through the hole: every diagonal into or out of it spans a blocked voxel of the layer.
// 2 sqrt 2 to (2,2,0), 1 up, 1 up to (2,2,2), 2 sqrt 2 back: 4 sqrt 2 + 2 = 7.6569.
TEST(VoxelAStar, ClimbsThroughAHole) {
  VoxelGrid g = emptyGrid(3, 3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (x != 2 || y != 2) block(g, x, y, 1);
  VoxelAStar astar;
  const VoxelSearchResult r = astar.search(g, {0, 0, 0}, {0, 0, 2});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 4 * kS2 + 2.0, 1e-12);
  // Closing the hole leaves no way.
  block(g, 2, 2, 1);
  EXPECT_EQ(astar.search(g, {0, 0, 0}, {0, 0, 2}).status, GridSearchStatus::kNoPath);
}

TEST(VoxelAStar, SixConnectedCountsStraightSteps) {
  const VoxelGrid g = emptyGrid(4, 4, 4);
  VoxelAStar astar(GridCostRule{6, false});
  EXPECT_NEAR(astar.search(g, {0, 0, 0}, {3, 2, 1}).cost, 6.0, 1e-12);
}

TEST(VoxelAStar, BlockedEndsAndBadRules) {
  VoxelGrid g = emptyGrid(3, 3, 3);
  block(g, 1, 1, 1);
  VoxelAStar astar;
  EXPECT_EQ(astar.search(g, {1, 1, 1}, {0, 0, 0}).status, GridSearchStatus::kStartBlocked);
  EXPECT_EQ(astar.search(g, {0, 0, 0}, {1, 1, 1}).status, GridSearchStatus::kGoalBlocked);
  EXPECT_EQ(astar.search(g, {0, 0, 0}, {0, 0, 3}).status, GridSearchStatus::kGoalBlocked);  // off the grid
  VoxelAStar eight(GridCostRule{8, false});
  EXPECT_THROW(eight.search(g, {0, 0, 0}, {2, 2, 2}), std::invalid_argument);
  VoxelGrid wrong = g;
  wrong.blocked.pop_back();
  EXPECT_THROW(astar.search(wrong, {0, 0, 0}, {2, 2, 2}), std::invalid_argument);
}

// A depth-1 voxel grid is a 2D grid: the 26-neighbour rule reduces to 8-neighbour without corner
// cutting, so the costs equal 2D A*'s on the same cells.
TEST(VoxelAStar, FlatGridCostsEqualTwoD) {
  std::mt19937 rng(5);
  std::bernoulli_distribution wall(0.3);
  const int n = 24;
  OccupancyGrid g2;
  g2.width = g2.height = n;
  g2.blocked.resize(n * n);
  VoxelGrid g3 = emptyGrid(n, n, 1);
  for (int i = 0; i < n * n; ++i) g2.blocked[i] = g3.blocked[i] = wall(rng) ? 1 : 0;
  g2.blocked[0] = g3.blocked[0] = 0;
  GridAStar a2;
  VoxelAStar a3;
  for (int goal = 1; goal < n * n; goal += 37) {
    const GridSearchResult r2 = a2.search(g2, {0, 0}, {goal % n, goal / n});
    const VoxelSearchResult r3 = a3.search(g3, {0, 0, 0}, {goal % n, goal / n, 0});
    ASSERT_EQ(r2.status, r3.status) << goal;
    if (r2.status == GridSearchStatus::kFound) {
      EXPECT_NEAR(r2.cost, r3.cost, 1e-9) << goal;
    }
  }
}

// An independent Dijkstra: the box rule written as "every voxel whose coordinates lie between the
// two ends is free".
double dijkstra(const VoxelGrid& g, VoxelCell s, VoxelCell t) {
  std::vector<double> dist(g.cellCount(), INFINITY);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
  dist[g.index(s.x, s.y, s.z)] = 0.0;
  q.push({0.0, g.index(s.x, s.y, s.z)});
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int x = static_cast<int>(i % g.width), y = static_cast<int>(i / g.width % g.height),
              z = static_cast<int>(i / g.width / g.height);
    if (VoxelCell{x, y, z} == t) return d;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          bool ok = true;
          for (int bz = std::min(0, dz); bz <= std::max(0, dz); ++bz)
            for (int by = std::min(0, dy); by <= std::max(0, dy); ++by)
              for (int bx = std::min(0, dx); bx <= std::max(0, dx); ++bx)
                ok = ok && !g.isBlocked(x + bx, y + by, z + bz);
          if (!ok) continue;
          const double nd = d + std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
          const std::size_t j = g.index(x + dx, y + dy, z + dz);
          if (nd < dist[j]) {
            dist[j] = nd;
            q.push({nd, j});
          }
        }
  }
  return INFINITY;
}

TEST(VoxelAStar, MatchesAnIndependentDijkstraOnRandomWorlds) {
  std::mt19937 rng(11);
  for (int world = 0; world < 6; ++world) {
    VoxelGrid g = emptyGrid(9, 7, 6);
    std::bernoulli_distribution wall(0.15 + 0.05 * world);
    for (auto& b : g.blocked) b = wall(rng) ? 1 : 0;
    VoxelAStar astar;
    std::uniform_int_distribution<int> px(0, 8), py(0, 6), pz(0, 5);
    for (int k = 0; k < 20; ++k) {
      const VoxelCell s{px(rng), py(rng), pz(rng)}, t{px(rng), py(rng), pz(rng)};
      if (g.isBlocked(s.x, s.y, s.z) || g.isBlocked(t.x, t.y, t.z)) continue;
      const double want = dijkstra(g, s, t);
      const VoxelSearchResult r = astar.search(g, s, t);
      if (std::isinf(want)) {
        EXPECT_EQ(r.status, GridSearchStatus::kNoPath);
        continue;
      }
      ASSERT_EQ(r.status, GridSearchStatus::kFound);
      EXPECT_NEAR(r.cost, want, 1e-9) << "world " << world << " problem " << k;
      // The path is made of allowed moves whose lengths add up to the cost.
      double len = 0.0;
      for (std::size_t i = 1; i < r.cells.size(); ++i) {
        const int dx = r.cells[i].x - r.cells[i - 1].x, dy = r.cells[i].y - r.cells[i - 1].y,
                  dz = r.cells[i].z - r.cells[i - 1].z;
        ASSERT_LE(std::abs(dx) + std::abs(dy) + std::abs(dz), 3);
        ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && std::abs(dz) <= 1);
        len += std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
      }
      EXPECT_NEAR(len, r.cost, 1e-9);
    }
  }
}

TEST(VoxelAStar, DeterministicAcrossRunsAndInstances) {
  VoxelGrid g = emptyGrid(12, 12, 12);
  std::mt19937 rng(3);
  std::bernoulli_distribution wall(0.25);
  for (auto& b : g.blocked) b = wall(rng) ? 1 : 0;
  g.blocked[0] = g.blocked.back() = 0;
  VoxelAStar a, b;
  const VoxelSearchResult r1 = a.search(g, {0, 0, 0}, {11, 11, 11});
  a.search(g, {11, 11, 11}, {0, 0, 0});
  const VoxelSearchResult r2 = a.search(g, {0, 0, 0}, {11, 11, 11});
  const VoxelSearchResult r3 = b.search(g, {0, 0, 0}, {11, 11, 11});
  EXPECT_EQ(r1.cells, r2.cells);
  EXPECT_EQ(r1.cells, r3.cells);
  EXPECT_EQ(r1.expansions, r3.expansions);
}

}  // namespace
}  // namespace swarmform::planners
