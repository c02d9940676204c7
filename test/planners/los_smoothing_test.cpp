// Line-of-sight smoothing: exact grid LOS (checked against brute-force box clipping), smoothing
// never lengthens a path and keeps every segment in line of sight.
#include "planners/los_smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "planners/grid_astar.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

OccupancyGrid randomGrid(std::mt19937_64& rng, int w, int h, double density) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  std::bernoulli_distribution b(density);
  g.blocked.resize(static_cast<std::size_t>(w) * h);
  for (auto& c : g.blocked) c = b(rng) ? 1 : 0;
  return g;
}

// Liang-Barsky clip of centre segment a->b against the closed unit square of cell (cx, cy).
// Returns 0: misses, 1: touches the square only on its boundary, 2: enters the open interior.
int classify(GridCell a, GridCell b, int cx, int cy) {
  const double x0 = a.x + 0.5, y0 = a.y + 0.5, dx = b.x - a.x, dy = b.y - a.y;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - cx, cx + 1 - x0, y0 - cy, cy + 1 - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return 0;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  if (t1 < t0 - 1e-12) return 0;
  if (t1 - t0 <= 1e-12) return 1;  // a single point: a corner touch (segments here never end on an edge)
  const double tm = 0.5 * (t0 + t1);
  const double mx = x0 + tm * dx, my = y0 + tm * dy;
  const double e = 1e-9;
  return (mx > cx + e && mx < cx + 1 - e && my > cy + e && my < cy + 1 - e) ? 2 : 1;
}

bool bruteLos(const OccupancyGrid& g, GridCell a, GridCell b, bool corner_cutting) {
  for (int y = std::min(a.y, b.y); y <= std::max(a.y, b.y); ++y)
    for (int x = std::min(a.x, b.x); x <= std::max(a.x, b.x); ++x) {
      const int c = classify(a, b, x, y);
      if (g.isBlocked(x, y) && (c == 2 || (c == 1 && !corner_cutting))) return false;
    }
  return true;
}

TEST(GridLineOfSight, HandCases) {
  OccupancyGrid g;
  g.width = 3;
  g.height = 3;
  g.blocked = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(gridLineOfSight(g, {0, 0}, {2, 2}, false));
  g.blocked[1 * 3 + 1] = 1;  // centre blocked
  EXPECT_FALSE(gridLineOfSight(g, {0, 0}, {2, 2}, true));
  EXPECT_TRUE(gridLineOfSight(g, {0, 0}, {2, 0}, false));
  g.blocked = {0, 1, 0, 0, 0, 0, 0, 0, 0};  // (1,0) blocked: beside the corner (1,1) of (0,0)->(1,1)
  EXPECT_FALSE(gridLineOfSight(g, {0, 0}, {1, 1}, false));
  EXPECT_TRUE(gridLineOfSight(g, {0, 0}, {1, 1}, true));
  // (0,0) -> (2,1) passes (1, 0.5)... through cells (0,0),(1,0),(1,1),(2,1): (1,0) is blocked.
  EXPECT_FALSE(gridLineOfSight(g, {0, 0}, {2, 1}, true));
  EXPECT_TRUE(gridLineOfSight(g, {0, 1}, {2, 2}, false));
}

TEST(GridLineOfSight, MatchesBruteForce) {
  std::mt19937_64 rng(7);
  int visible = 0, hidden = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const OccupancyGrid g = randomGrid(rng, 12, 9, 0.15);
    std::uniform_int_distribution<int> ux(0, 11), uy(0, 8);
    const GridCell a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
    for (bool cut : {false, true}) {
      const bool los = gridLineOfSight(g, a, b, cut);
      EXPECT_EQ(los, bruteLos(g, a, b, cut)) << a.x << "," << a.y << " -> " << b.x << "," << b.y << " cut " << cut;
      (los ? visible : hidden)++;
    }
  }
  EXPECT_GT(visible, 50);
  EXPECT_GT(hidden, 50);
}

TEST(Smoothing, NeverLongerAndStaysVisible) {
  std::mt19937_64 rng(99);
  GridAStar astar;
  int shortened = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const OccupancyGrid g = randomGrid(rng, 30, 30, 0.25);
    std::uniform_int_distribution<int> u(0, 29);
    const GridCell s{u(rng), u(rng)}, t{u(rng), u(rng)};
    if (g.isBlocked(s.x, s.y) || g.isBlocked(t.x, t.y)) continue;
    for (bool cut : {false, true}) {
      astar.setRule({8, cut});
      const auto r = astar.search(g, s, t);
      if (r.status != GridSearchStatus::kFound) continue;
      const auto smooth = smoothCells(g, r.cells, cut);
      ASSERT_GE(smooth.size(), 1u);
      EXPECT_EQ(smooth.front(), s);
      EXPECT_EQ(smooth.back(), t);
      const double before = cellPathLength(r.cells), after = cellPathLength(smooth);
      EXPECT_LE(after, before + 1e-9);
      if (after < before - 1e-9) ++shortened;
      for (std::size_t i = 1; i < smooth.size(); ++i) EXPECT_TRUE(bruteLos(g, smooth[i - 1], smooth[i], cut));
    }
  }
  EXPECT_GT(shortened, 50);
}

TEST(Smoothing, IndicesGreedy) {
  // Visibility: i sees j when j - i <= 2. Greedy keeps 0, 2, 4, 5.
  const auto kept = smoothIndices(6, [](std::size_t i, std::size_t j) { return j - i <= 2; });
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 2, 4, 5}));
  EXPECT_EQ(smoothIndices(1, [](std::size_t, std::size_t) { return true; }), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(smoothIndices(0, [](std::size_t, std::size_t) { return true; }).empty());
  // A predicate that rejects even neighbours keeps every point (never drops a connection).
  EXPECT_EQ(smoothIndices(3, [](std::size_t, std::size_t) { return false; }).size(), 3u);
}

TEST(Smoothing, CollapseCollinear) {
  const std::vector<GridCell> cells = {{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {4, 3}};
  EXPECT_EQ(collapseCollinear(cells), (std::vector<GridCell>{{0, 0}, {2, 0}, {4, 2}, {4, 3}}));
}

}  // namespace
}  // namespace swarmform::planners
