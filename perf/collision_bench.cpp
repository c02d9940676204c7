// Query cost of the obstacle world: broad phase (FCL dynamic AABB tree + exact 2D narrow phase)
// versus brute force (the narrow phase on every piece), for 10 .. 10,000 obstacles at constant
// density (one obstacle per 100 m^2), plus FCL's own GJK narrow phase and rasterisation.
//   build-*/bench/collision_bench --benchmark_filter=Nearest
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "collision/occupancy_grid.h"
#include "collision/world.h"

namespace {

using namespace swarmform::collision;
using namespace swarmform::core;

double sideFor(int n) { return std::sqrt(100.0 * n); }

// Circles, points and convex polygons (3-8 vertices), radius 0.2-2 m.
const ObstacleWorld& worldOf(int n) {
  static std::map<int, std::unique_ptr<ObstacleWorld>> cache;
  auto& slot = cache[n];
  if (!slot) {
    slot = std::make_unique<ObstacleWorld>();
    std::mt19937_64 rng(static_cast<std::uint64_t>(n));
    const double side = sideFor(n);
    std::uniform_real_distribution<double> pos(0, side), rad(0.2, 2.0), ang(0, 6.283185307179586);
    for (int i = 0; i < n; ++i) {
      Obstacle o;
      const Vec2 c{pos(rng), pos(rng)};
      if (i % 2 == 0) {
        o.circles.push_back({c, i % 10 == 0 ? 0.0 : rad(rng)});
      } else {
        const int k = 3 + i % 6;
        const double r = rad(rng), a0 = ang(rng);
        ConvexPolygon p;
        for (int j = 0; j < k; ++j) p.vertices.push_back(c + rotate({r, 0}, a0 + 6.283185307179586 * j / k));
        o.convex_pieces.push_back(std::move(p));
      }
      slot->add(std::move(o));
    }
  }
  return *slot;
}

std::vector<Vec2> queries(int n) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> pos(0, sideFor(n));
  std::vector<Vec2> q(1024);
  for (auto& p : q) p = {pos(rng), pos(rng)};
  return q;
}

constexpr double kRAvoid = 1.5;

void BM_NearestWithin_Broad(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::vector<NearestPoint> out;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    w.nearestWithin(q[i++ & 1023], kRAvoid, out);
    found += out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["hits_per_query"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}

void BM_NearestWithin_Brute(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::vector<NearestPoint> out;
  std::size_t i = 0;
  for (auto _ : state) {
    w.nearestWithinBruteForce(q[i++ & 1023], kRAvoid, out);
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_Nearest_Broad(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.nearest(q[i++ & 1023]));
}

void BM_Nearest_Brute(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.nearestBruteForce(q[i++ & 1023]));
}

// FCL's own GJK/libccd signed distance against every prism: what a naive FCL-only world would cost.
void BM_Nearest_FclBrute(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.nearestFcl(q[i++ & 1023]));
}

void BM_DiscFree_Broad(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.discFree(q[i++ & 1023], 0.2));
}

void BM_SegmentFree_Broad(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ObstacleWorld& w = worldOf(n);
  const auto q = queries(n);
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec2 a = q[i & 1023];
    benchmark::DoNotOptimize(w.segmentFree(a, a + Vec2{3, 2}, 0.3));
    ++i;
  }
}

// The grid A*'s input: a 1024 x 1024 grid over 100 obstacles (100 m x 100 m at ~0.1 m cells).
void BM_Rasterize1024(benchmark::State& state) {
  const ObstacleWorld& w = worldOf(100);
  const double side = sideFor(100);
  for (auto _ : state) {
    OccupancyGrid g = rasterize(w, {0, 0, side, side}, side / 1024.0, 0.5);
    benchmark::DoNotOptimize(g.blocked.data());
  }
}

BENCHMARK(BM_NearestWithin_Broad)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_NearestWithin_Brute)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_Nearest_Broad)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_Nearest_Brute)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_Nearest_FclBrute)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);
BENCHMARK(BM_DiscFree_Broad)->Arg(10)->Arg(10000);
BENCHMARK(BM_SegmentFree_Broad)->Arg(10)->Arg(10000);
BENCHMARK(BM_Rasterize1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
