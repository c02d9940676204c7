// Incremental replanning (issue 14): D* Lite repairing its search after a local change on a
// 1024 x 1024 map (20% random blocked cells) vs grid A* from scratch on the same changed map.
// Each iteration toggles a 6 x 6 block of cells (closed, then open again) on the current path, at
// a given fraction of the way from the start, and plans from the start again (D* Lite's time
// includes reading the path off as A* would, over the shortest paths' cells: "read_off").
//   ./dstar_lite_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>

#include "planners/dstar_lite.h"
#include "planners/grid_astar.h"

namespace {

using swarmform::collision::GridCell;
using swarmform::collision::OccupancyGrid;
using namespace swarmform::planners;

OccupancyGrid randomGrid(int n, double density, std::uint64_t seed) {
  OccupancyGrid g;
  g.width = g.height = n;
  g.blocked.resize(static_cast<std::size_t>(n) * n);
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution b(density);
  for (auto& c : g.blocked) c = b(rng) ? 1 : 0;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) {
      g.blocked[y * n + x] = 0;
      g.blocked[(n - 1 - y) * n + (n - 1 - x)] = 0;
    }
  return g;
}

constexpr int kN = 1024;
constexpr int kBlock = 6;
const GridCell kStart{0, 0};
const GridCell kGoal{kN - 1, kN - 1};

// The block's lower-left corner: the cell of the first path at `fraction` of its length.
GridCell blockCorner(const OccupancyGrid& g, double fraction) {
  GridAStar astar;
  const GridSearchResult r = astar.search(g, kStart, kGoal);
  GridCell c = r.cells[static_cast<std::size_t>(fraction * static_cast<double>(r.cells.size() - 1))];
  c.x = std::min(std::max(c.x - kBlock / 2, 3), kN - 4 - kBlock);
  c.y = std::min(std::max(c.y - kBlock / 2, 3), kN - 4 - kBlock);
  return c;
}

void setBlock(OccupancyGrid& g, GridCell corner, bool v) {
  for (int y = corner.y; y < corner.y + kBlock; ++y)
    for (int x = corner.x; x < corner.x + kBlock; ++x) g.blocked[static_cast<std::size_t>(y) * kN + x] = v ? 1 : 0;
}

void BM_Replan_DStarLite(benchmark::State& state) {
  OccupancyGrid g = randomGrid(kN, 0.20, 6);
  const GridCell corner = blockCorner(g, static_cast<double>(state.range(0)) / 100.0);
  DStarLite d({8, false});
  d.reset(g, kGoal);
  if (d.search(kStart).status != GridSearchStatus::kFound) state.SkipWithError("no path");
  bool closed = false;
  std::size_t expansions = 0, read_off = 0;
  for (auto _ : state) {
    closed = !closed;
    for (int y = corner.y; y < corner.y + kBlock; ++y)
      for (int x = corner.x; x < corner.x + kBlock; ++x) d.setBlocked({x, y}, closed);
    const GridSearchResult r = d.search(kStart);
    if (r.status != GridSearchStatus::kFound) state.SkipWithError("no path");
    expansions += r.expansions;
    read_off += d.lastReadOffExpansions();
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
  // The path read-off with A*'s tie rule (A* over the cells of shortest paths), part of the time.
  state.counters["read_off"] = static_cast<double>(read_off) / static_cast<double>(state.iterations());
}

void BM_Replan_AStarFromScratch(benchmark::State& state) {
  OccupancyGrid g = randomGrid(kN, 0.20, 6);
  const GridCell corner = blockCorner(g, static_cast<double>(state.range(0)) / 100.0);
  GridAStar astar({8, false});
  bool closed = false;
  std::size_t expansions = 0;
  for (auto _ : state) {
    closed = !closed;
    setBlock(g, corner, closed);
    const GridSearchResult r = astar.search(g, kStart, kGoal);
    if (r.status != GridSearchStatus::kFound) state.SkipWithError("no path");
    expansions += r.expansions;
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
}

// Argument: where the change is, in percent of the path from the start (D* Lite searches from the
// goal, so a change near the start, where a flying swarm senses it, is its best case).
BENCHMARK(BM_Replan_DStarLite)->Arg(10)->Arg(50)->Arg(90)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replan_AStarFromScratch)->Arg(10)->Arg(50)->Arg(90)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
