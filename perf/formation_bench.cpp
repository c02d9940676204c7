// Cost of Controller::computeCommands per agent for both controllers: 1000 agents spread over a
// disc-shaped layer (the expensive case: every agent explores), neighbours within r_sense built
// brute-force in the setup. Reported as agents/s (items_per_second) on one thread.
//   build-*/bench/formation_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "formation/controller.h"
#include "formation/shape_raster.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

struct Swarm {
  sf::AgentParams agents;
  sf::ShapeLayers layers;
  std::vector<Vec2> pos, vel, target, refv;
  std::vector<sf::Pose> pose;
  sf::Neighbours nb;

  // `inside`: agents on the shape (formation phase); otherwise in transit far from the layer.
  Swarm(std::size_t n, bool inside) {
    std::vector<Vec2> ring;
    for (int k = 0; k < 64; ++k)
      ring.push_back({std::cos(2 * std::numbers::pi * k / 64), std::sin(2 * std::numbers::pi * k / 64)});
    // ~12000 black cells: N / |Q_T| as in the paper scenario (30 / 355), so l ~ 0.39 m as there.
    const sf::ShapeRaster r = sf::rasterizePolygon({ring}, 2.0 / 124);
    layers = sf::ShapeLayers(r, 30, n, agents.r_avoid);
    // Hexagonal-ish packing at ~1.4 m spacing over a disc of the shape's physical radius.
    const double radius = 62 * layers.cellSide();
    const Vec2 offset = inside ? Vec2{} : Vec2{500, 0};
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    const double s = 1.4;
    for (double y = -radius; y <= radius && pos.size() < n; y += s * 0.866)
      for (double x = -radius; x <= radius && pos.size() < n; x += s)
        pos.push_back(offset + Vec2{x + jitter(rng), y + jitter(rng)});
    while (pos.size() < n) pos.push_back(offset + Vec2{radius + pos.size() * 0.5, radius});
    vel.assign(n, {0.1, 0.0});
    target.assign(n, {});
    refv.assign(n, {0.2, 0.1});
    pose.assign(n, sf::Pose{{0, 0}, 0.3});
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (pos[i] - pos[j]).squaredNorm() < agents.r_sense * agents.r_sense)
          nb.index.push_back(static_cast<std::uint32_t>(j));
      nb.offset.push_back(static_cast<std::uint32_t>(nb.index.size()));
    }
  }

  sf::SwarmView view() const {
    sf::SwarmView v;
    v.position = pos, v.velocity = vel, v.target = target, v.layer_pose = pose, v.reference_velocity = refv;
    v.sensed = &nb;
    return v;
  }
};

void run(benchmark::State& state, const char* name, bool inside) {
  static const Swarm in(1000, true), out(1000, false);
  const Swarm& s = inside ? in : out;
  auto c = sf::makeController(name, {}, s.layers, s.agents);
  std::vector<Vec2> cmd(s.pos.size());
  const sf::SwarmView v = s.view();
  for (auto _ : state) {
    c->computeCommands(v, 0, s.pos.size(), cmd);
    benchmark::DoNotOptimize(cmd.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(s.pos.size()));
  state.counters["mean_degree"] = static_cast<double>(s.nb.index.size()) / s.pos.size();
  state.counters["cell_m"] = s.layers.cellSide();
}

void BM_PaperInShape(benchmark::State& st) { run(st, "paper", true); }
void BM_ShapeAssemblyInShape(benchmark::State& st) { run(st, "shape_assembly", true); }
void BM_PaperTransit(benchmark::State& st) { run(st, "paper", false); }
void BM_ShapeAssemblyTransit(benchmark::State& st) { run(st, "shape_assembly", false); }

}  // namespace

BENCHMARK(BM_PaperInShape)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShapeAssemblyInShape)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PaperTransit)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ShapeAssemblyTransit)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
