// Grid A* core: optimality against an independent Dijkstra, the corner rule, tie-breaking, limits.
#include "planners/grid_astar.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <tuple>
#include <vector>

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

OccupancyGrid makeGrid(int w, int h, const std::vector<std::string>& rows_top_first = {}) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.blocked.assign(static_cast<std::size_t>(w) * h, 0);
  for (std::size_t r = 0; r < rows_top_first.size(); ++r)
    for (int x = 0; x < w; ++x)
      if (rows_top_first[r][x] == '#') g.blocked[(h - 1 - r) * w + x] = 1;
  return g;
}

OccupancyGrid randomGrid(std::mt19937_64& rng, int w, int h, double density) {
  OccupancyGrid g = makeGrid(w, h);
  std::bernoulli_distribution b(density);
  for (auto& c : g.blocked) c = b(rng) ? 1 : 0;
  return g;
}

// Independent reference: plain Dijkstra over an explicit move list (no heuristic, no tie rules).
double dijkstra(const OccupancyGrid& g, GridCell s, GridCell t, int connectivity, bool corner_cutting) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(g.blocked.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  auto id = [&](int x, int y) { return y * g.width + x; };
  dist[id(s.x, s.y)] = 0.0;
  pq.push({0.0, id(s.x, s.y)});
  while (!pq.empty()) {
    auto [d, i] = pq.top();
    pq.pop();
    if (d > dist[i]) continue;
    const int x = i % g.width, y = i / g.width;
    if (x == t.x && y == t.y) return d;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const bool diag = dx != 0 && dy != 0;
        if (diag && connectivity == 4) continue;
        const int nx = x + dx, ny = y + dy;
        if (g.isBlocked(nx, ny)) continue;
        if (diag && !corner_cutting && (g.isBlocked(x + dx, y) || g.isBlocked(x, y + dy))) continue;
        const double nd = d + (diag ? std::sqrt(2.0) : 1.0);
        if (nd < dist[id(nx, ny)]) {
          dist[id(nx, ny)] = nd;
          pq.push({nd, id(nx, ny)});
        }
      }
    }
  }
  return inf;
}

// Every step of the returned path is a legal move under the rule, and the steps sum to the cost.
void expectLegalPath(const OccupancyGrid& g, const GridSearchResult& r, GridCell s, GridCell t, GridCostRule rule) {
  ASSERT_FALSE(r.cells.empty());
  EXPECT_EQ(r.cells.front(), s);
  EXPECT_EQ(r.cells.back(), t);
  double cost = 0.0;
  for (std::size_t i = 1; i < r.cells.size(); ++i) {
    const GridCell a = r.cells[i - 1], b = r.cells[i];
    const int dx = b.x - a.x, dy = b.y - a.y;
    ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0));
    ASSERT_FALSE(g.isBlocked(b.x, b.y));
    const bool diag = dx != 0 && dy != 0;
    if (diag) {
      ASSERT_EQ(rule.connectivity, 8);
      if (!rule.corner_cutting) {
        ASSERT_FALSE(g.isBlocked(a.x + dx, a.y) || g.isBlocked(a.x, a.y + dy));
      }
    }
    cost += diag ? std::sqrt(2.0) : 1.0;
  }
  EXPECT_NEAR(cost, r.cost, 1e-9);
}

TEST(GridAStar, MatchesDijkstraOnRandomGrids) {
  std::mt19937_64 rng(20261213);
  const GridCostRule rules[] = {{8, false}, {8, true}, {4, false}};
  GridAStar astar;  // one instance: buffers reused across grids of different sizes
  int found = 0, none = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int w = std::uniform_int_distribution<int>(2, 40)(rng);
    const int h = std::uniform_int_distribution<int>(2, 40)(rng);
    const double density = std::uniform_real_distribution<double>(0.0, 0.45)(rng);
    OccupancyGrid g = randomGrid(rng, w, h, density);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    GridCell s{ux(rng), uy(rng)}, t{ux(rng), uy(rng)};
    g.blocked[s.y * w + s.x] = 0;
    g.blocked[t.y * w + t.x] = 0;
    for (const GridCostRule& rule : rules) {
      astar.setRule(rule);
      const GridSearchResult r = astar.search(g, s, t);
      const double ref = dijkstra(g, s, t, rule.connectivity, rule.corner_cutting);
      if (std::isinf(ref)) {
        EXPECT_EQ(r.status, GridSearchStatus::kNoPath) << "trial " << trial;
        EXPECT_TRUE(r.cells.empty());
        ++none;
      } else {
        ASSERT_EQ(r.status, GridSearchStatus::kFound) << "trial " << trial;
        EXPECT_NEAR(r.cost, ref, 1e-9) << "trial " << trial << " rule " << rule.connectivity << rule.corner_cutting;
        expectLegalPath(g, r, s, t, rule);
        EXPECT_GE(r.expansions, r.cells.size());
        ++found;
      }
    }
  }
  // The generator must exercise both outcomes, or the comparison above proves little.
  EXPECT_GT(found, 300);
  EXPECT_GT(none, 20);
}

TEST(GridAStar, CornerRule) {
  // y=1: . .      (1,0) blocked: no corner cutting forces the detour via (0,1).
  // y=0: . #
  OccupancyGrid g = makeGrid(2, 2, {"..", ".#"});
  GridAStar strict({8, false}), cutting({8, true});
  auto r = strict.search(g, {0, 1}, {1, 1});
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  r = strict.search(g, {0, 0}, {1, 1});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  r = cutting.search(g, {0, 0}, {1, 1});
  EXPECT_DOUBLE_EQ(r.cost, std::sqrt(2.0));
  // Both orthogonal neighbours blocked: only corner cutting squeezes through.
  g = makeGrid(2, 2, {"#.", ".#"});
  EXPECT_EQ(strict.search(g, {0, 0}, {1, 1}).status, GridSearchStatus::kNoPath);
  r = cutting.search(g, {0, 0}, {1, 1});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_EQ(r.cells.size(), 2u);
}

TEST(GridAStar, DeterministicTieBreaking) {
  // 4-connected (0,0) -> (1,1) on an open 2x2 grid: both L-shapes cost 2. Start pushes (1,0)
  // (index 1) and (0,1) (index 2) with equal f and g, so the lower index (1,0) is expanded first;
  // it pushes the goal with f = 2, g = 2, which beats (0,1) (f = 2, g = 1) on the larger g.
  OccupancyGrid g = makeGrid(2, 2);
  GridAStar a({4, false});
  auto r = a.search(g, {0, 0}, {1, 1});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  ASSERT_EQ(r.cells.size(), 3u);
  EXPECT_EQ(r.cells[1], (GridCell{1, 0}));
  EXPECT_EQ(r.expansions, 3u);
  // Same query after searches on other grids (buffers reused, generations advanced): same cells.
  OccupancyGrid other = makeGrid(7, 3);
  a.search(other, {0, 0}, {6, 2});
  a.search(other, {6, 0}, {0, 2});
  auto again = a.search(g, {0, 0}, {1, 1});
  EXPECT_EQ(again.cells, r.cells);
  EXPECT_EQ(again.expansions, r.expansions);
}

TEST(GridAStar, OpenGridDiagonalAndStraight) {
  OccupancyGrid g = makeGrid(10, 10);
  GridAStar a;
  auto r = a.search(g, {0, 0}, {9, 9});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 9 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(r.cells.size(), 10u);
  // Euclidean h is exact on a straight run, so only the path cells are expanded.
  EXPECT_EQ(r.expansions, 10u);
  r = a.search(g, {2, 3}, {2, 3});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_EQ(r.cells.size(), 1u);
  EXPECT_EQ(r.cost, 0.0);
  // (0,0) -> (5,2): 2 diagonals + 3 straight.
  r = a.search(g, {0, 0}, {5, 2});
  EXPECT_NEAR(r.cost, 3.0 + 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(GridAStar, BlockedEndpointsAndBadGrids) {
  OccupancyGrid g = makeGrid(3, 3, {"...", ".#.", "..."});
  GridAStar a;
  EXPECT_EQ(a.search(g, {1, 1}, {0, 0}).status, GridSearchStatus::kStartBlocked);
  EXPECT_EQ(a.search(g, {0, 0}, {1, 1}).status, GridSearchStatus::kGoalBlocked);
  EXPECT_EQ(a.search(g, {-1, 0}, {0, 0}).status, GridSearchStatus::kStartBlocked);
  EXPECT_EQ(a.search(g, {0, 0}, {3, 0}).status, GridSearchStatus::kGoalBlocked);
  OccupancyGrid bad = g;
  bad.blocked.pop_back();
  EXPECT_THROW(a.search(bad, {0, 0}, {2, 2}), std::invalid_argument);
  EXPECT_THROW(a.search(OccupancyGrid{}, {0, 0}, {0, 0}), std::invalid_argument);
  GridAStar six({6, false});
  EXPECT_THROW(six.search(g, {0, 0}, {2, 2}), std::invalid_argument);
}

TEST(GridAStar, CancelAndExpansionLimit) {
  OccupancyGrid g = makeGrid(200, 200);
  // A wall with no gap: the search must exhaust the left side (many expansions) to say no path.
  for (int y = 0; y < 200; ++y) g.blocked[y * 200 + 150] = 1;
  GridAStar a;
  std::atomic<bool> cancel{true};
  GridSearchLimits limits;
  limits.cancel = &cancel;
  auto r = a.search(g, {0, 0}, {199, 199}, limits);
  EXPECT_EQ(r.status, GridSearchStatus::kCancelled);
  EXPECT_EQ(r.expansions, GridAStar::kCheckInterval);  // checked at the first interval
  GridSearchLimits cap;
  cap.max_expansions = 100;
  r = a.search(g, {0, 0}, {199, 199}, cap);
  EXPECT_EQ(r.status, GridSearchStatus::kTimeout);
  EXPECT_EQ(r.expansions, 100u);
  r = a.search(g, {0, 0}, {199, 199});
  EXPECT_EQ(r.status, GridSearchStatus::kNoPath);
  EXPECT_EQ(r.expansions, 150u * 200u);  // every reachable cell exactly once
}

}  // namespace
}  // namespace swarmform::planners
