// D* Lite: hand-checked costs, equality with A* from scratch on static maps (random grids, MovingAI
// fixtures) and after random cell changes and start moves (the property test), reuse of the search,
// limits, and the dstar_lite planner type on a world that changes between plans.
#include "planners/dstar_lite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include "collision/world.h"
#include "planners/dstar_lite_planner.h"
#include "planners/movingai.h"
#include "planners/registry.h"
#include "test/common/obstacles.h"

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

// Every step a legal move under the rule, the steps summing to the reported cost.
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

// D* Lite against A* from scratch on the map D* Lite holds: same status, the same cells (A*'s tie
// rule among equal-cost paths) and cost, a legal path, and no read-off that needed A* from scratch.
void expectSameAsAStar(DStarLite& d, GridCell s, const std::string& where) {
  GridAStar astar(d.rule());
  const GridSearchResult ref = astar.search(d.grid(), s, d.goal());
  const std::size_t fallbacks = d.fallbacks();
  const GridSearchResult r = d.search(s);
  ASSERT_EQ(r.status, ref.status) << where;
  EXPECT_EQ(d.fallbacks(), fallbacks) << where << ": the search's costs did not hold on a shortest path";
  if (ref.status != GridSearchStatus::kFound) {
    EXPECT_TRUE(r.cells.empty()) << where;
    return;
  }
  EXPECT_NEAR(r.cost, ref.cost, 1e-9 * (1.0 + ref.cost)) << where;
  EXPECT_EQ(r.cells, ref.cells) << where;
  expectLegalPath(d.grid(), r, s, d.goal(), d.rule());
}

TEST(DStarLite, HandCheckedWallDetour) {
  // y=4: . . G . .   start S (2,0), goal G (2,4), no corner cutting. Left: (2,0) (1,1) (0,2)
  // y=3: . # # # .   [2 diagonals] (0,3) (0,4) [2 straight; (0,3)->(1,4) would pass the blocked
  // y=2: . . . # .   (1,3)] (1,4) (2,4) [2 straight] = 2 sqrt2 + 4 = 6.828. Right: (2,0) (3,0)
  // y=1: . . . . .   (4,1) (4,2) [1 + sqrt2 + 1; (3,1)->(4,2) passes the blocked (3,2)] (4,3)
  // y=0: . . S . .   (4,4) (3,4) (2,4) [4 straight] = 6 + sqrt2 = 7.414.
  OccupancyGrid g = makeGrid(5, 5, {".....", ".###.", "...#.", ".....", "....."});
  DStarLite d({8, false});
  d.reset(g, {2, 4});
  const GridSearchResult r = d.search({2, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r.cost, 2 * std::sqrt(2.0) + 4.0, 1e-12);
  // Close the left side at (0,3): only the right route is left.
  EXPECT_TRUE(d.setBlocked({0, 3}, true));
  EXPECT_FALSE(d.setBlocked({0, 3}, true));  // no change
  const GridSearchResult r2 = d.search({2, 0});
  ASSERT_EQ(r2.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r2.cost, 6.0 + std::sqrt(2.0), 1e-12);
  // Close (4,3) too: the row y=3 is blocked from edge to edge, no path.
  d.setBlocked({4, 3}, true);
  EXPECT_EQ(d.search({2, 0}).status, GridSearchStatus::kNoPath);
  // Reopen (0,3): the left route is back.
  d.setBlocked({0, 3}, false);
  const GridSearchResult r3 = d.search({2, 0});
  ASSERT_EQ(r3.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r3.cost, 2 * std::sqrt(2.0) + 4.0, 1e-12);
  // Moving the start to (1,2): (1,2) (0,3) is diagonal past (0,2), (1,3): blocked (1,3), so
  // (1,2) (0,2) (0,3) (0,4) (1,4) (2,4) = 5 straight steps.
  const GridSearchResult r4 = d.search({1, 2});
  ASSERT_EQ(r4.status, GridSearchStatus::kFound);
  EXPECT_NEAR(r4.cost, 5.0, 1e-12);
}

TEST(DStarLite, PicksAStarsPathAmongEqualCostOnes) {
  // 3 x 2 open grid, start (0,0), goal (2,1): two paths of cost 1 + sqrt2, straight first
  // (0,0) (1,0) (2,1) or diagonal first (0,0) (1,1) (2,1). A* from (0,0) queues (1,0) with
  // f = 1 + h = 1 + sqrt2 and (1,1) with f = sqrt2 + 1, the same double; the tie goes to the larger g
  // (the deeper cell), (1,1), which reaches the goal first: diagonal first. (Reading the cheapest
  // move off from the start with ties to the lower index would take (1,0), index 1 < 4.)
  const OccupancyGrid g = makeGrid(3, 2);
  const std::vector<GridCell> diagonal_first{{0, 0}, {1, 1}, {2, 1}};
  GridAStar astar({8, false});
  EXPECT_EQ(astar.search(g, {0, 0}, {2, 1}).cells, diagonal_first);
  DStarLite d({8, false});
  d.reset(g, {2, 1});
  const GridSearchResult r = d.search({0, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_EQ(r.cells, diagonal_first);
  EXPECT_NEAR(r.cost, 1.0 + std::sqrt(2.0), 1e-12);
  // The read-off expands only cells of shortest paths: (0,0), (1,1) and the goal (the goal's entry
  // comes before (1,0)'s: same f, larger g); (0,1) (f = 3) is never queued.
  EXPECT_EQ(d.lastReadOffExpansions(), 3u);
  // Reversed (goal (0,0), start (2,1)): A* queues (1,1) (f = 1 + sqrt2, g 1) and (1,0) (f = sqrt2 + 1,
  // g sqrt2), so (1,0) goes first: (2,1) (1,0) (0,0), diagonal first again from this end.
  d.reset(g, {0, 0});
  const std::vector<GridCell> back{{2, 1}, {1, 0}, {0, 0}};
  EXPECT_EQ(astar.search(g, {2, 1}, {0, 0}).cells, back);
  EXPECT_EQ(d.search({2, 1}).cells, back);
  EXPECT_EQ(d.fallbacks(), 0u);
}

TEST(DStarLite, BlockedEndpointsAndMisuse) {
  OccupancyGrid g = makeGrid(3, 1, {".#."});
  DStarLite d;
  EXPECT_THROW(d.search({0, 0}), std::logic_error);
  d.reset(g, {2, 0});
  EXPECT_EQ(d.search({1, 0}).status, GridSearchStatus::kStartBlocked);
  EXPECT_EQ(d.search({0, 0}).status, GridSearchStatus::kNoPath);
  d.setBlocked({2, 0}, true);
  EXPECT_EQ(d.search({0, 0}).status, GridSearchStatus::kGoalBlocked);
  d.setBlocked({2, 0}, false);
  d.setBlocked({1, 0}, false);
  const GridSearchResult r = d.search({0, 0});
  ASSERT_EQ(r.status, GridSearchStatus::kFound);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);  // two straight steps
  EXPECT_FALSE(d.setBlocked({5, 5}, true));  // outside: ignored
  EXPECT_THROW(d.reset(g, {3, 0}), std::invalid_argument);
  EXPECT_THROW(d.updateTo(makeGrid(2, 2)), std::invalid_argument);
  OccupancyGrid empty;
  EXPECT_THROW(d.reset(empty, {0, 0}), std::invalid_argument);
}

TEST(DStarLite, MatchesAStarOnStaticRandomGrids) {
  std::mt19937_64 rng(14001);
  const GridCostRule rules[] = {{8, false}, {8, true}, {4, false}};
  int found = 0, none = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int w = std::uniform_int_distribution<int>(2, 40)(rng);
    const int h = std::uniform_int_distribution<int>(2, 40)(rng);
    OccupancyGrid g = randomGrid(rng, w, h, std::uniform_real_distribution<double>(0.0, 0.45)(rng));
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    const GridCell s{ux(rng), uy(rng)}, t{ux(rng), uy(rng)};
    g.blocked[s.y * w + s.x] = 0;
    g.blocked[t.y * w + t.x] = 0;
    for (const GridCostRule& rule : rules) {
      DStarLite d(rule);
      d.reset(g, t);
      GridAStar astar(rule);
      const bool has = astar.search(g, s, t).status == GridSearchStatus::kFound;
      (has ? found : none)++;
      expectSameAsAStar(d, s, "trial " + std::to_string(trial));
    }
  }
  EXPECT_GT(found, 200);
  EXPECT_GT(none, 20);
}

// The property: after any sequence of random cell changes (single cells and small blocks, blocking
// and freeing) and start moves, the kept search gives what A* from scratch gives on the changed map.
TEST(DStarLite, IncrementalEqualsAStarFromScratchAfterRandomChanges) {
  std::mt19937_64 rng(14002);
  const GridCostRule rules[] = {{8, false}, {8, true}, {4, false}};
  int maps = 0, found = 0, none = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = std::uniform_int_distribution<int>(5, 45)(rng);
    const int h = std::uniform_int_distribution<int>(5, 45)(rng);
    OccupancyGrid g = randomGrid(rng, w, h, std::uniform_real_distribution<double>(0.0, 0.35)(rng));
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    GridCell s{ux(rng), uy(rng)};
    const GridCell t{ux(rng), uy(rng)};
    g.blocked[s.y * w + s.x] = 0;
    const GridCostRule rule = rules[trial % 3];
    DStarLite d(rule);
    d.reset(g, t);
    for (int round = 0; round < 12; ++round) {
      const std::string where = "trial " + std::to_string(trial) + " round " + std::to_string(round);
      expectSameAsAStar(d, s, where);
      ++maps;
      GridAStar astar(rule);
      (astar.search(d.grid(), s, t).status == GridSearchStatus::kFound ? found : none)++;
      // Change the map: a few random cells, or a block of up to 4 x 4 set to one value.
      if (rng() % 2 == 0) {
        const int k = std::uniform_int_distribution<int>(1, 8)(rng);
        for (int i = 0; i < k; ++i) {
          const GridCell c{ux(rng), uy(rng)};
          d.setBlocked(c, !d.grid().isBlocked(c.x, c.y));
        }
      } else {
        const GridCell c{ux(rng), uy(rng)};
        const bool v = rng() % 3 != 0;
        const int bw = std::uniform_int_distribution<int>(1, 4)(rng), bh = std::uniform_int_distribution<int>(1, 4)(rng);
        for (int y = c.y; y < c.y + bh; ++y)
          for (int x = c.x; x < c.x + bw; ++x) d.setBlocked({x, y}, v);
      }
      // Sometimes the start moves to a free cell near it (the swarm flew on).
      if (rng() % 2 == 0) {
        for (int attempt = 0; attempt < 10; ++attempt) {
          const GridCell n{s.x + std::uniform_int_distribution<int>(-3, 3)(rng),
                           s.y + std::uniform_int_distribution<int>(-3, 3)(rng)};
          if (!d.grid().isBlocked(n.x, n.y)) {
            s = n;
            break;
          }
        }
      }
      if (d.grid().isBlocked(s.x, s.y)) d.setBlocked(s, false);
    }
  }
  EXPECT_EQ(maps, 40 * 12);
  EXPECT_GT(found, 200);  // both outcomes exercised
  EXPECT_GT(none, 20);
}

TEST(DStarLite, ReusesItsSearchForALocalChange) {
  // 60 x 60 open map, start (0,0), goal (59,59): cost 59 sqrt2 (the diagonal).
  OccupancyGrid g = makeGrid(60, 60);
  DStarLite d({8, false});
  d.reset(g, {59, 59});
  const GridSearchResult first = d.search({0, 0});
  ASSERT_EQ(first.status, GridSearchStatus::kFound);
  EXPECT_NEAR(first.cost, 59 * std::sqrt(2.0), 1e-9);
  EXPECT_GE(first.expansions, 60u);
  // The same query again: nothing to do.
  EXPECT_LE(d.search({0, 0}).expansions, 1u);
  // Block (3,3) on the diagonal. Diagonals only would pass it, so some straight steps are needed,
  // as many in x as in y. One of each puts the detour on the line y = x - 1 (or + 1), whose step
  // (3,2)->(4,3) (or (2,3)->(3,4)) passes the blocked corner: not allowed. Two of each works,
  // e.g. (2,2) (3,2) (4,2) (5,3) (5,4) (5,5): 57 diagonals + 4 straight = 57 sqrt2 + 4 = 84.610.
  d.setBlocked({3, 3}, true);
  GridAStar astar({8, false});
  const GridSearchResult scratch = astar.search(d.grid(), {0, 0}, {59, 59});
  const GridSearchResult repaired = d.search({0, 0});
  ASSERT_EQ(repaired.status, GridSearchStatus::kFound);
  EXPECT_NEAR(repaired.cost, 57 * std::sqrt(2.0) + 4.0, 1e-9);
  EXPECT_NEAR(scratch.cost, repaired.cost, 1e-9);
}

TEST(DStarLite, RepairsLessThanAStarSearchesAfresh) {
  // 60 x 60 with a wall x = 30, y in [0, 55]: from (0,0) to (59,0) every search must go over the
  // wall's top end, so A* from scratch expands much of the left half. A cell blocked next to the
  // start only changes the cost-to-goal of the few cells behind it.
  OccupancyGrid g = makeGrid(60, 60);
  for (int y = 0; y <= 55; ++y) g.blocked[y * 60 + 30] = 1;
  DStarLite d({8, false});
  d.reset(g, {59, 0});
  const GridSearchResult first = d.search({0, 0});
  ASSERT_EQ(first.status, GridSearchStatus::kFound);
  d.setBlocked({1, 2}, true);
  GridAStar astar({8, false});
  const GridSearchResult scratch = astar.search(d.grid(), {0, 0}, {59, 0});
  const GridSearchResult repaired = d.search({0, 0});
  ASSERT_EQ(repaired.status, GridSearchStatus::kFound);
  EXPECT_NEAR(scratch.cost, repaired.cost, 1e-9);
  EXPECT_GT(scratch.expansions, 1000u) << scratch.expansions;
  EXPECT_LT(repaired.expansions * 10, scratch.expansions) << repaired.expansions << " vs " << scratch.expansions;
}

TEST(DStarLite, LimitsStopAndTheSearchContinuesLater) {
  OccupancyGrid g = makeGrid(50, 50);
  for (int y = 0; y < 45; ++y) g.blocked[y * 50 + 25] = 1;  // a wall to go around
  DStarLite d({8, false});
  d.reset(g, {49, 0});
  GridSearchLimits limits;
  limits.max_expansions = 10;
  EXPECT_EQ(d.search({0, 0}, limits).status, GridSearchStatus::kTimeout);
  std::atomic<bool> cancel{true};
  GridSearchLimits c;
  c.cancel = &cancel;
  const GridSearchResult cancelled = d.search({0, 0}, c);
  EXPECT_TRUE(cancelled.status == GridSearchStatus::kCancelled || cancelled.status == GridSearchStatus::kFound);
  expectSameAsAStar(d, {0, 0}, "after limits");
}

TEST(DStarLite, TheReadOffKeepsToTheTimeBudgetToo) {
  // 300 x 150 open grid, start (0, 0), goal (299, 149): the shortest paths fill the band between
  // the straight and the diagonal routes, 150 x 149 cells, which the read-off visits. A second
  // search on the unchanged map has nothing to repair, so with a budget of a microsecond only the
  // read-off can run out of time (its clock is looked at every 1024 cells): a timeout, and the
  // next call without a budget gives A*'s path.
  const OccupancyGrid g = makeGrid(300, 150);
  DStarLite d({8, false});
  d.reset(g, {299, 149});
  ASSERT_EQ(d.search({0, 0}).status, GridSearchStatus::kFound);
  EXPECT_GT(d.lastReadOffExpansions(), 2048u);
  GridSearchLimits tight;
  tight.time_budget_s = 1e-6;
  EXPECT_EQ(d.search({0, 0}, tight).status, GridSearchStatus::kTimeout);
  expectSameAsAStar(d, {0, 0}, "after the timeout");
}

TEST(DStarLite, ReproducesMovingAiFixtureOptima) {
  const std::string dir = std::string(SWARMFORM_TEST_DATA) + "/movingai/";
  for (const std::string map : {"maze16.map", "random40.map"}) {
    const OccupancyGrid g = loadMovingAiMap(dir + map);
    const auto problems = loadMovingAiScenario(dir + map + ".scen");
    ASSERT_FALSE(problems.empty());
    auto planner = PlannerRegistry::instance().create(
        "dstar_lite", {{"smooth", "false"}}, PlanningSpace{nullptr, &g, {0, 0, double(g.width), double(g.height)}});
    DStarLite d({8, false});
    int solved_count = 0;
    for (const MovingAiProblem& p : problems) {
      const GridCell s = fromMovingAi(g, p.start_x, p.start_y), t = fromMovingAi(g, p.goal_x, p.goal_y);
      if (!d.initialized() || !(d.goal() == t)) d.reset(g, t);
      const GridSearchResult r = d.search(s);
      PlanRequest req;
      req.start = g.cellCenter(s);
      req.goal = g.cellCenter(t);
      const PlanResult pr = planner->plan(req);
      if (p.optimal == 0.0 && !(s == t)) {
        EXPECT_EQ(r.status, GridSearchStatus::kNoPath) << map << ":" << p.line;
        EXPECT_EQ(pr.status, PlanStatus::kNoPath) << map << ":" << p.line;
        continue;
      }
      ASSERT_EQ(r.status, GridSearchStatus::kFound) << map << ":" << p.line;
      EXPECT_NEAR(r.cost, p.optimal, 1e-4 + 1e-5 * p.optimal) << map << ":" << p.line;
      ASSERT_EQ(pr.status, PlanStatus::kExact) << map << ":" << p.line;
      EXPECT_NEAR(pr.length, p.optimal, 1e-4 + 1e-5 * p.optimal) << map << ":" << p.line;
      ++solved_count;
    }
    EXPECT_GT(solved_count, 5) << map;
  }
}

// The path read off step by step from the start (the cheapest move by cost to the goal, ties to
// the lower cell index), with the costs from a Dijkstra run backwards from the goal here: another
// path than A*'s wherever equal-cost paths exist. 8-connected, no corner cutting.
std::vector<GridCell> stepwiseReadOff(const OccupancyGrid& g, GridCell s, GridCell t) {
  const int w = g.width;
  const std::size_t n = g.blocked.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  auto moves = [&](int x, int y, auto&& f) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !g.inBounds(x + dx, y + dy) || g.isBlocked(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (g.isBlocked(x + dx, y) || g.isBlocked(x, y + dy))) continue;
        f(x + dx, y + dy, dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
      }
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[t.y * w + t.x] = 0.0;
  open.push({0.0, t.y * w + t.x});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    moves(i % w, i / w, [&](int x, int y, double c) {
      if (d + c < dist[y * w + x]) dist[y * w + x] = d + c, open.push({d + c, y * w + x});
    });
  }
  std::vector<GridCell> out{s};
  for (GridCell cur = s; !(cur == t) && out.size() <= n;) {
    double best = std::numeric_limits<double>::infinity();
    int next = -1;
    moves(cur.x, cur.y, [&](int x, int y, double c) {
      const double f = c + dist[y * w + x];
      if (f < best - 1e-9) best = f, next = y * w + x;
      else if (f < best + 1e-9 && y * w + x < next) next = y * w + x;
    });
    if (next < 0) break;
    cur = {next % w, next / w};
    out.push_back(cur);
  }
  return out;
}

// The planner types side by side: dstar_lite's final (smoothed) paths are grid_astar's, point for
// point, on several worlds and after the world changed (a kept, repaired search against a fresh A*).
TEST(DStarLitePlanner, GivesGridAStarsPathsOnSeveralMaps) {
  struct Case {
    std::string name;
    std::vector<collision::Obstacle> obstacles;
    Vec2 start, goal;
    Vec2 drop;  // where a disc of radius 1 appears on the way before the second plan
  };
  const std::vector<Case> cases{
      {"open", {}, {2, 3}, {17, 11}, {10.2, 6.6}},
      {"walls", {test::boxObstacle(4, 0, 5, 12), test::boxObstacle(9, 8, 10, 20), test::boxObstacle(14, 0, 15, 12)},
       {1.5, 1.5}, {18.5, 18.5}, {7, 14}},
      {"discs",
       {test::circleObstacle(7, 10, 2.0), test::circleObstacle(12, 6, 1.5), test::circleObstacle(12, 14, 1.5)},
       {2, 10}, {18, 10}, {15.5, 10.4}},
      {"gap", {test::boxObstacle(9, 0, 11, 9), test::boxObstacle(9, 11, 11, 20)}, {2, 2}, {18, 18}, {5.5, 5}},
  };
  std::size_t differing_cells = 0;
  for (const Case& c : cases) {
    for (const std::string resolution : {"0.5", "0.25"}) {
      SCOPED_TRACE(c.name + " at " + resolution + " m");
      collision::ObstacleWorld world;
      for (const collision::Obstacle& o : c.obstacles) world.add(o);
      const PlanningSpace space{&world, nullptr, {0, 0, 20, 20}};
      auto dstar = PlannerRegistry::instance().create("dstar_lite", {{"resolution", resolution}}, space);
      PlanRequest req;
      req.start = c.start;
      req.goal = c.goal;
      req.clearance = 0.3;
      auto same = [&](const std::string& when) {
        auto astar = PlannerRegistry::instance().create("grid_astar", {{"resolution", resolution}}, space);
        const PlanResult a = astar->plan(req), d = dstar->plan(req);
        ASSERT_EQ(a.status, PlanStatus::kExact) << when << ": " << a.message;
        ASSERT_EQ(d.status, PlanStatus::kExact) << when << ": " << d.message;
        EXPECT_EQ(d.path, a.path) << when;
        EXPECT_EQ(d.length, a.length) << when;
        const auto& ac = dynamic_cast<GridAStarPlanner&>(*astar).lastCells();
        const auto& dc = dynamic_cast<GridAStarPlanner&>(*dstar).lastCells();
        EXPECT_EQ(dc, ac) << when;
      };
      same("first plan");
      // A disc dropped on the way and the start moved on: the kept search is repaired, and still
      // gives A*'s path.
      world.add(test::circleObstacle(c.drop.x, c.drop.y, 1.0));
      req.start = c.start + Vec2{0.6, 0.4};
      same("after a change");
      EXPECT_TRUE(dynamic_cast<DStarLitePlanner&>(*dstar).lastReused());
      // The maps do have equal-cost grid paths to choose from: the stepwise read-off (the cheapest
      // move from each cell, ties to the lower index) takes other cells than A* on some of them.
      const auto& cells = dynamic_cast<GridAStarPlanner&>(*dstar).lastCells();
      const OccupancyGrid& grid = dynamic_cast<GridAStarPlanner&>(*dstar).gridFor(req.clearance);
      if (stepwiseReadOff(grid, cells.front(), cells.back()) != cells) ++differing_cells;
    }
  }
  EXPECT_GT(differing_cells, 0u) << "no map had equal-cost paths to choose from";
}

TEST(DStarLitePlanner, SeesAWorldThatChangedBetweenPlans) {
  // 20 x 20 m, start (2, 10), goal (18, 10): open at first (one straight segment, 16 m); then a
  // wall x in [9, 11], y in [0, 16] appears, and the path must go over its top end (y > 16).
  collision::ObstacleWorld world;
  const PlanningSpace space{&world, nullptr, {0, 0, 20, 20}};
  auto p = PlannerRegistry::instance().create("dstar_lite", {}, space);
  auto* dp = dynamic_cast<DStarLitePlanner*>(p.get());
  ASSERT_NE(dp, nullptr);
  PlanRequest req;
  req.start = {2, 10};
  req.goal = {18, 10};
  req.clearance = 0.3;
  const PlanResult open = p->plan(req);
  ASSERT_EQ(open.status, PlanStatus::kExact) << open.message;
  EXPECT_NEAR(open.length, 16.0, 1e-9);
  EXPECT_FALSE(dp->lastReused());
  world.add(test::boxObstacle(9, 0, 11, 16));
  const PlanResult walled = p->plan(req);
  ASSERT_EQ(walled.status, PlanStatus::kExact) << walled.message;
  EXPECT_TRUE(dp->lastReused());
  EXPECT_GT(dp->lastChangedCells(), 0u);
  for (std::size_t i = 1; i < walled.path.size(); ++i)
    EXPECT_TRUE(world.segmentFree(walled.path[i - 1], walled.path[i], req.clearance));
  // Over the wall's top corner (9, 16.3)-(11, 16.3) at least: 2 * hypot(7, 6.3) + 2 = 20.8 m.
  EXPECT_GT(walled.length, 20.8);
  // The same length as grid_astar planning the changed world from scratch.
  auto fresh = PlannerRegistry::instance().create("grid_astar", {}, space);
  EXPECT_NEAR(walled.length, fresh->plan(req).length, 1e-9);
  // Cleared: starts over.
  p->clear();
  ASSERT_EQ(p->plan(req).status, PlanStatus::kExact);
  EXPECT_FALSE(dp->lastReused());
}

}  // namespace
}  // namespace swarmform::planners
