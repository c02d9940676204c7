// Cost of the guided controller's computeCommands per agent-step against the exploration window's
// cell count: the paper scenario's snowflake rasterised at 1x, 4x and 8x as many cells
// (data/shapes/snowflake.pgm, snowflake_x4.pgm, snowflake_x8.pgm; the project's generator), N = 30
// agents on evenly spaced black cells (the formation phase: every agent explores), r_sense = 2.5 m as
// in paper.yaml, so the window covers the same disc with ~160, ~640 and ~1,260 cells. Reported as
// agent-steps/s (items_per_second) and ns per agent-step on one thread.
//   build/perf/guided_window_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "formation/controller.h"
#include "formation/shape_raster.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

struct Case {
  sf::AgentParams agents;
  sf::ShapeLayers layers;
  std::vector<Vec2> pos, vel, target, refv, path_target;
  std::vector<sf::Pose> pose;
  sf::Neighbours nb;
  long window_cells = 0;

  explicit Case(const std::string& file) {
    agents.r_avoid = 1.5, agents.r_sense = 2.5, agents.v_max = 5.0, agents.body_radius = 0.2, agents.dt = 0.01;
    const std::size_t n = 30;
    const sf::ShapeRaster raster = sf::loadShapeFile(std::string(SWARMFORM_SOURCE_DIR) + "/data/shapes/" + file);
    layers = sf::ShapeLayers(raster, 30, n, agents.r_avoid);
    const sf::Pose at{{0.0, 0.0}, 0.0};
    const sf::LayerFrame frame(at);
    std::vector<Vec2> black;
    for (int r = 0; r < layers.height(); ++r)
      for (int c = 0; c < layers.width(); ++c)
        if (layers.delta(c, r) == 0.0f) black.push_back(layers.cellCenter(frame, c, r));
    for (std::size_t i = 0; i < n; ++i) pos.push_back(black[i * black.size() / n]);
    vel.assign(n, {0.1, 0.0});
    target.assign(n, {});
    refv.assign(n, {});
    path_target.assign(n, {});
    pose.assign(n, at);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (pos[i] - pos[j]).squaredNorm() < agents.r_sense * agents.r_sense)
          nb.index.push_back(static_cast<std::uint32_t>(j));
      nb.offset.push_back(static_cast<std::uint32_t>(nb.index.size()));
    }
    // The window's cells as the controller lists them: centres within r_sense + l sqrt(2)/2 of the
    // agent's own cell's centre (the agent may sit anywhere in its cell).
    const double l = layers.cellSide(), reach = agents.r_sense + l * std::sqrt(0.5);
    const int half = static_cast<int>(std::ceil(reach / l));
    for (int b = -half; b <= half; ++b)
      for (int a = -half; a <= half; ++a) window_cells += (a * a + b * b) * l * l <= reach * reach;
  }

  sf::SwarmView view() const {
    sf::SwarmView v;
    v.position = pos, v.velocity = vel, v.target = target, v.layer_pose = pose, v.reference_velocity = refv;
    v.path_target = path_target;
    v.sensed = &nb;
    return v;
  }
};

void BM_GuidedWindow(benchmark::State& state) {
  static const char* kFiles[] = {"snowflake.pgm", "snowflake_x4.pgm", "snowflake_x8.pgm"};
  static const Case cases[] = {Case(kFiles[0]), Case(kFiles[1]), Case(kFiles[2])};
  const Case& s = cases[state.range(0) == 1 ? 0 : state.range(0) == 4 ? 1 : 2];
  auto c = sf::makeController("guided", {}, s.layers, s.agents);
  std::vector<Vec2> cmd(s.pos.size());
  const sf::SwarmView v = s.view();
  for (auto _ : state) {
    c->computeCommands(v, 0, s.pos.size(), cmd);
    benchmark::DoNotOptimize(cmd.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(s.pos.size()));
  state.counters["window_cells"] = static_cast<double>(s.window_cells);
  state.counters["cell_m"] = s.layers.cellSide();
  state.counters["mean_degree"] = static_cast<double>(s.nb.index.size()) / s.pos.size();
  state.counters["s_per_agent_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * s.pos.size(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

// Argument: the raster's cell-count factor (1, 4, 8).
BENCHMARK(BM_GuidedWindow)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
