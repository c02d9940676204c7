// The published shape-assembly controller (Sun et al., Nat. Commun. 14:3476, 2023) as docs/controllers.md
// describes it. See docs/controllers.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "collision/world.h"
#include "formation/controller_internal.h"

namespace swarmform::formation::detail {

// Exact Euclidean nearest-feature transform (Felzenszwalb-Huttenlocher, with arg tracking): for
// every cell the index of the nearest cell with feature[i] != 0 (squared distance in cells).
std::vector<int> nearestFeature(const std::vector<std::uint8_t>& feature, int W, int H) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<int> col_row(static_cast<std::size_t>(W) * H, -1);  // nearest feature row in the same column
  for (int c = 0; c < W; ++c) {
    int last = -1;
    for (int r = 0; r < H; ++r) {
      if (feature[static_cast<std::size_t>(r) * W + c]) last = r;
      col_row[static_cast<std::size_t>(r) * W + c] = last;
    }
    last = -1;
    for (int r = H - 1; r >= 0; --r) {
      const std::size_t i = static_cast<std::size_t>(r) * W + c;
      if (feature[i]) last = r;
      if (last >= 0 && (col_row[i] < 0 || last - r < r - col_row[i])) col_row[i] = last;
    }
  }
  std::vector<int> out(static_cast<std::size_t>(W) * H, -1);
  std::vector<int> v(W);
  std::vector<double> z(W + 1), f(W);
  for (int r = 0; r < H; ++r) {
    int k = -1;
    for (int q = 0; q < W; ++q) {
      const int fr = col_row[static_cast<std::size_t>(r) * W + q];
      f[q] = fr < 0 ? inf : static_cast<double>(fr - r) * (fr - r);
      if (fr < 0) continue;
      if (k < 0) {
        k = 0, v[0] = q, z[0] = -inf, z[1] = inf;
        continue;
      }
      double s;
      for (;;) {
        s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
        if (s <= z[k] && k > 0) {
          --k;
          continue;
        }
        break;
      }
      ++k, v[k] = q, z[k] = s, z[k + 1] = inf;
    }
    if (k < 0) continue;
    int j = 0;
    for (int c = 0; c < W; ++c) {
      while (z[j + 1] < c) ++j;
      const int q = v[j];
      out[static_cast<std::size_t>(r) * W + c] = col_row[static_cast<std::size_t>(r) * W + q] * W + q;
    }
  }
  return out;
}

namespace {

class ShapeAssemblyController final : public Controller {
 public:
  ShapeAssemblyController(const Gains& g, const ShapeLayers& layers, const AgentParams& a)
      : layers_(layers), agents_(a) {
    c_e_ = g.at("c_e"), c_ref_ = g.at("c_ref"), c_all_ = g.at("c_all"), c_free_ = g.at("c_free");
    c_rep_ = g.at("c_rep"), c_align_ = g.at("c_align");
    safety_ = g.at("safety") != 0.0, safety_gap_ = g.at("safety_gap");
    if (!(safety_gap_ >= 0)) throw std::invalid_argument("controller 'shape_assembly': safety_gap must be >= 0");
    const double lag = g.at("lag"), window = g.at("window"), max_cells = g.at("max_window_cells");
    auto need = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(std::string("controller 'shape_assembly': ") + what);
    };
    need(c_e_ >= 0 && c_all_ >= 0 && c_free_ >= 0 && c_rep_ >= 0 && c_align_ >= 0 && c_ref_ >= 0, "gains must be >= 0");
    need(lag > 0 && lag <= 1, "lag must be in (0, 1]");
    need(window >= 0, "window must be >= 0 (0 = r_sense)");
    need(max_cells >= 1 && max_cells <= 1000, "max_window_cells must be in [1, 1000]");
    alpha_ = std::min(1.0, lag * a.dt / 0.01);
    const double l = layers.cellSide();
    window_ = Window(window > 0 ? window : a.r_sense, l, static_cast<int>(max_cells), layers.width());
    occupy_ = std::max(1, static_cast<int>(std::floor(std::max(a.r_avoid / 2.0, 2.0 * a.body_radius) / l)));
    buildTargets();
    black_ = blackFlags(layers_);
  }

  std::string_view name() const override { return "shape_assembly"; }

  // eta for each cell: gray cells -> the nearest darker of the 8 neighbours (orthogonal first: a
  // darker one always exists since delta is a capped chessboard distance); white cells -> the
  // nearest cell with delta < 1 (exact Euclidean); black cells -> none (xi = 0 switches it off).
  void buildTargets() {
    const int W = layers_.width(), H = layers_.height();
    const auto& d = layers_.deltas();
    std::vector<std::uint8_t> gray(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) gray[i] = d[i] < 1.0f;
    const std::vector<int> near = nearestFeature(gray, W, H);
    target_.assign(d.size(), -1);
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * W + c;
        if (d[i] == 0.0f) continue;
        target_[i] = d[i] >= 1.0f ? near[i] : darkerNeighbour(layers_, c, r, d[i]);
      }
  }

  void computeCommands(const SwarmView& view, std::size_t begin, std::size_t end, std::span<Vec2> out) const override {
    checkView(view, begin, end, out, /*need_target=*/false, /*need_ref_velocity=*/true);
    thread_local std::vector<std::uint8_t> occ;
    thread_local std::vector<collision::NearestPoint> obstacles;
    thread_local std::vector<SafetyConstraint> constraints;
    thread_local std::vector<float> gather;
    occ.resize(window_.boxSize());
    const int W = layers_.width(), H = layers_.height(), K = layers_.levels();
    const double l = layers_.cellSide(), ra = agents_.r_avoid, ra2 = ra * ra;
    const double rw = window_.radius;
    const ContactRanges contacts = contactRanges(agents_, safety_, safety_gap_);
    const double vmax = agents_.v_max;
    FrameCache frames;
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 p = view.position[i], vi = view.velocity[i];
      const LayerFrame& frame = frames.get(view.layer_pose[i]);
      const Vec2 local = frame.toLocal(p);
      const CellIndex cell = layers_.cellOfLocal(local);
      const double xi = cell.inside ? layers_.delta(cell.col, cell.row) : 1.0;
      const auto nb = view.sensed ? view.sensed->of(i) : std::span<const std::uint32_t>{};

      // Entering: c_e xi unit(eta - p) + cdot_i.
      Vec2 u = c_ref_ * view.reference_velocity[i];
      if (xi > 0.0) {
        const int cc = std::clamp(cell.col, 0, W - 1), rr = std::clamp(cell.row, 0, H - 1);
        const int t = target_[static_cast<std::size_t>(rr) * W + cc];
        const Vec2 eta = t >= 0 ? layers_.cellCenter(frame, t % W, t / W) : frame.center;
        u += (c_e_ * xi) * (eta - p).normalized();
      }

      // Exploration: only when some black cell can lie within r_w (the chessboard distance bounds it).
      if (cell.inside && (xi * K - 1.0) * l <= rw + l && (c_all_ > 0.0 || c_free_ > 0.0)) {
        const Vec2 e = local - layers_.cellCenterLocal(cell.col, cell.row);
        markOccupied(occ, window_, layers_, frame, cell, nb, view.position, occupy_);
        const WindowSums ws = sweepWindow(window_, layers_, black_, cell, e, occ, gather);
        const double ax = ws.ax, ay = ws.ay, aw = ws.aw, fx = ws.fx, fy = ws.fy, fw = ws.fw;
        Vec2 ex;  // layer frame; (rho - p) = sum w (q - p) / sum w
        if (aw > 0.0) ex += Vec2{ax, ay} * (c_all_ / aw);
        if (fw > 0.0) ex += Vec2{fx, fy} * (c_free_ / fw);
        u += frame.rotateToWorld(ex);
      }

      // Interaction: repulsion from neighbours (and obstacle nearest points) within r_avoid, and
      // velocity alignment with all sensed neighbours.
      constexpr double kMinD = 1e-6;
      Vec2 rep, align;
      for (std::uint32_t j : nb) align += view.velocity[j] - vi;
      const Vec2 escape = visitContacts(
          view, i, nb, contacts, obstacles, constraints,
          [&](Vec2 dir, double d, double d2) {
            if (d2 < ra2) rep += dir * (ra / std::max(d, kMinD) - 1.0);
          },
          [&](Vec2 dir, double d) {
            if (d < ra) rep += dir * (ra / std::max(d, kMinD) - 1.0);
          });
      u += c_rep_ * rep;
      if (escape.x != 0.0 || escape.y != 0.0) u += escape;  // moving obstacles in range
      if (!nb.empty()) u += (c_align_ / static_cast<double>(nb.size())) * align;

      // Saturation, then the first-order lag (a convex combination keeps |v| <= v_max).
      u = saturate(u, agents_.v_max);
      out[i] = safetyFilter(saturate(alpha_ * u + (1.0 - alpha_) * vi, vmax), constraints);
    }
  }

 private:
  ShapeLayers layers_;
  AgentParams agents_;
  double c_e_, c_ref_, c_all_, c_free_, c_rep_, c_align_, alpha_ = 0.1, safety_gap_ = 0.02;
  bool safety_ = true;
  Window window_;
  int occupy_ = 1;
  std::vector<int> target_;
  std::vector<float> black_;  // blackFlags(layers_)
};

}  // namespace

}  // namespace swarmform::formation::detail

namespace swarmform::formation {

void registerShapeAssemblyController(ControllerRegistry& registry) {
  using detail::gain;
  ControllerType t;
  t.name = "shape_assembly";
  t.description =
      "Sun et al. 2023 shape assembly: entering to darker cells + exploration to free black cells + interaction, "
      "first-order lag";
  t.params = {
      gain("c_e", "10", 0, 1000, "m/s",
           "entering gain (m/s at delta = 1) toward the nearest darker cell; faster entry vs overshoot"),
      gain("c_ref", "1", 0, 10, "",
           "weight of the reference-velocity feed-forward cdot_i in the entering term (1 = published)"),
      gain("c_all", "5", 0, 1000, "1/s",
           "exploration gain (1/s) toward the weighted mean of all black cells in view (cohesion)"),
      gain("c_free", "15", 0, 1000, "1/s",
           "exploration gain (1/s) toward the weighted mean of unoccupied black cells (spreading)"),
      gain("c_rep", "25", 0, 1000, "m/s",
           "repulsion gain (m/s) of (r_avoid/d - 1) per neighbour or obstacle point within r_avoid"),
      gain("c_align", "1", 0, 100, "", "velocity alignment gain on mean_j(v_j - v_i) over the sensed neighbours"),
      gain("lag", "0.1", 0, 1, "",
           "first-order lag weight per 0.01 s: v <- a u + (1 - a) v, a = lag dt / 0.01 (clipped to 1)",
           /*lo_exclusive=*/true),
      gain("window", "0", 0, 100, "m", "exploration radius r_w (m) of the cosine weight; 0 = r_sense"),
      gain("safety", "1", 0, 1, "",
           "1 = safety filter on (not in the published law): limits the closing speed toward any agent/obstacle "
           "within one step of contact so bodies never overlap; 0 = the bare law"),
      gain("safety_gap", "0.02", 0, 1, "m", "gap (m) the safety filter keeps between bodies (and body and obstacle)"),
      gain("max_window_cells", "16", 1, 1000, "cells",
           "window radius cap in cells; larger windows are sampled every k cells (bounds cost)"),
  };
  t.factory = [](const Gains& g, const ShapeLayers& layers, const AgentParams& a) -> std::unique_ptr<Controller> {
    return std::make_unique<detail::ShapeAssemblyController>(g, layers, a);
  };
  // The published law assembles while moving: the layer travels on the reference from the start.
  t.placement = "travel";
  registry.add(std::move(t));
}

}  // namespace swarmform::formation
