// A controller plugin: `pursuit`, the simplest law that still forms a shape. Each agent heads for the
// nearest black cell of the layer (searched in a small window), or for its carrot on the path while it
// is outside the layer's window, and is pushed away from neighbours and obstacles closer than r_avoid.
// A pure function of the snapshot: it reads only `view` and its own constant gains.
#include <cmath>
#include <limits>

#include "collision/world.h"
#include "formation/controller.h"
#include "sim/plugin.h"

namespace {

namespace f = swarmform::formation;
using swarmform::core::Vec2;

class PursuitController final : public f::Controller {
 public:
  PursuitController(double gain, double repulsion, const f::ShapeLayers& layers, const f::AgentParams& agents)
      : gain_(gain), repulsion_(repulsion), layers_(layers), agents_(agents) {}
  std::string_view name() const override { return "pursuit"; }

  void computeCommands(const f::SwarmView& view, std::size_t begin, std::size_t end,
                       std::span<Vec2> out) const override {
    const int window = 6;  // cells searched around the agent's own cell
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 p = view.position[i];
      const f::Pose pose = view.layer_pose.empty() ? f::Pose{view.target[i], 0.0} : view.layer_pose[i];
      Vec2 goal = view.target[i];
      const f::CellIndex cell = layers_.cellOf(pose, p);
      if (cell.inside && !layers_.isBlack(cell.col, cell.row)) {
        double best = std::numeric_limits<double>::infinity();
        for (int dr = -window; dr <= window; ++dr)
          for (int dc = -window; dc <= window; ++dc)
            if (layers_.isBlack(cell.col + dc, cell.row + dr)) {
              const Vec2 c = layers_.cellCenter(pose, cell.col + dc, cell.row + dr);
              const double d = (c - p).squaredNorm();
              if (d < best) best = d, goal = c;
            }
      } else if (cell.inside) {
        goal = p;  // already on a black cell: only the spacing below moves it
      }
      Vec2 u = (goal - p) * gain_;
      for (std::uint32_t j : view.sensed->of(i)) {
        const Vec2 d = p - view.position[j];
        const double r = std::sqrt(d.squaredNorm());
        if (r > 1e-9 && r < agents_.r_avoid) u += d * (repulsion_ * (agents_.r_avoid / r - 1.0) / r);
      }
      if (view.world != nullptr) {
        const swarmform::collision::NearestPoint q = view.world->nearest(p);
        const double r = q.distance;
        if (r > 1e-9 && r < agents_.r_avoid) u += (p - q.point) * (repulsion_ * (agents_.r_avoid / r - 1.0) / r);
      }
      out[i] = f::saturate(u, agents_.v_max);
    }
  }

 private:
  double gain_, repulsion_;
  const f::ShapeLayers& layers_;
  f::AgentParams agents_;
};

}  // namespace

SWARMFORM_PLUGIN(registries) {
  f::ControllerType t;
  t.name = "pursuit";
  t.description = "example plugin: head for the nearest black cell (or the carrot), repel within r_avoid";
  t.params = {{"gain", swarmform::core::ParamKind::kReal, "2", 0.0, 100.0, {}, "pull toward the goal point", "1/s"},
              {"repulsion", swarmform::core::ParamKind::kReal, "10", 0.0, 1000.0, {}, "push away within r_avoid",
               "m/s"}};
  t.factory = [](const f::Gains& g, const f::ShapeLayers& layers, const f::AgentParams& agents) {
    return std::unique_ptr<f::Controller>(new PursuitController(g.at("gain"), g.at("repulsion"), layers, agents));
  };
  t.placement = "goal";
  registries.controllers.add(std::move(t));
  return 0;
}
