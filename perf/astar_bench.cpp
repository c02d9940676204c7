// Grid A* throughput (issue 6 target: >= 5 million expansions/s on 1024x1024 with 20% random blocked
// cells, memory bounded by the grid). Corner to corner, 8-connected, no corner cutting.
//   ./astar_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>

#include "planners/grid_astar.h"
#include "planners/los_smoothing.h"
#include "planners/registry.h"

namespace {

using swarmform::collision::GridCell;
using swarmform::collision::OccupancyGrid;
using namespace swarmform::planners;
using namespace swarmform::core;

// `density` of the cells blocked at random (fixed seed), the 3x3 corners kept free.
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

void runCore(benchmark::State& state, const OccupancyGrid& g, GridCostRule rule) {
  GridAStar astar(rule);
  const GridCell s{0, 0}, t{g.width - 1, g.height - 1};
  std::size_t expansions = 0;
  double cost = 0.0;
  for (auto _ : state) {
    const GridSearchResult r = astar.search(g, s, t);
    if (r.status != GridSearchStatus::kFound) state.SkipWithError("no path");
    expansions += r.expansions;
    cost = r.cost;
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
  state.counters["cost_cells"] = cost;
}

void BM_AStar_Random20(benchmark::State& state) {
  const OccupancyGrid g = randomGrid(static_cast<int>(state.range(0)), 0.20, 6);
  runCore(state, g, GridCostRule{8, false});
}
BENCHMARK(BM_AStar_Random20)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_AStar_Random20_4conn(benchmark::State& state) {
  const OccupancyGrid g = randomGrid(static_cast<int>(state.range(0)), 0.20, 6);
  runCore(state, g, GridCostRule{4, false});
}
BENCHMARK(BM_AStar_Random20_4conn)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_AStar_Open(benchmark::State& state) {
  const OccupancyGrid g = randomGrid(static_cast<int>(state.range(0)), 0.0, 1);
  runCore(state, g, GridCostRule{8, false});
}
BENCHMARK(BM_AStar_Open)->Arg(512)->Unit(benchmark::kMillisecond);

// A wall across the map with one gap at the far end: the search floods most of the grid.
void BM_AStar_Wall(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  OccupancyGrid g = randomGrid(n, 0.0, 1);
  for (int x = 0; x < n - 4; ++x) g.blocked[static_cast<std::size_t>(n / 2) * n + x] = 1;
  runCore(state, g, GridCostRule{8, false});
}
BENCHMARK(BM_AStar_Wall)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

// The whole grid_astar planner on a given grid: search + line-of-sight smoothing.
void BM_GridAStarPlanner_Random20(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const OccupancyGrid g = randomGrid(n, 0.20, 6);
  auto planner = PlannerRegistry::instance().create(
      "grid_astar", {}, PlanningSpace{nullptr, &g, {0, 0, static_cast<double>(n), static_cast<double>(n)}});
  PlanRequest req;
  req.start = {0.5, 0.5};
  req.goal = {n - 0.5, n - 0.5};
  req.time_budget_s = 60.0;
  std::size_t expansions = 0;
  double length = 0.0;
  for (auto _ : state) {
    const PlanResult r = planner->plan(req);
    if (r.status != PlanStatus::kExact) state.SkipWithError("no path");
    expansions += r.expansions;
    length = r.length;
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["length_cells"] = length;
}
BENCHMARK(BM_GridAStarPlanner_Random20)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

// 3D grid A* (26 neighbours, no corner cutting) on an n^3 voxel grid with `density` percent of the
// voxels blocked at random (fixed seed), the 2x2x2 corners kept free; corner to corner. Beside
// BM_AStar_Random20 it gives the 3D expansions/s against the 2D figure (a 3D expansion reads 26
// neighbours, a 2D one 8).
void BM_VoxelAStar_Random(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  VoxelGrid g = swarmform::collision::makeVoxelGrid(n, n, n);
  std::mt19937_64 rng(7);
  std::bernoulli_distribution b(static_cast<double>(state.range(1)) / 100.0);
  for (auto& c : g.blocked) c = b(rng) ? 1 : 0;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        g.blocked[g.index(x, y, z)] = 0;
        g.blocked[g.index(n - 1 - x, n - 1 - y, n - 1 - z)] = 0;
      }
  VoxelAStar astar;
  std::size_t expansions = 0;
  double cost = 0.0;
  for (auto _ : state) {
    const VoxelSearchResult r = astar.search(g, {0, 0, 0}, {n - 1, n - 1, n - 1});
    if (r.status != GridSearchStatus::kFound) state.SkipWithError("no path");
    expansions += r.expansions;
    cost = r.cost;
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
  state.counters["cost_cells"] = cost;
}
BENCHMARK(BM_VoxelAStar_Random)->Args({128, 20})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
