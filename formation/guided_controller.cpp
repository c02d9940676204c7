// The path-guided shape controller (the default): the paper's entering term (eq. 14) toward the
// predicted centre on the path while the agent is outside the shape's gray band, then the published
// shape-assembly law's gradient entering, mean-shift exploration toward unoccupied black cells and
// repulsion that grows near contact. Lengths and cell counts enter through the cell side l and K, so
// the same gains work on any raster resolution. See docs/controllers.md ("guided").
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "collision/world.h"
#include "formation/controller_internal.h"

namespace swarmform::formation::detail {

// The unit direction `dir` with its component against `away` (the obstacle repulsion) removed, then
// renormalised; `dir` itself when it does not point against `away` or when nothing is left of it.
Vec2 slideAlong(Vec2 dir, Vec2 away) {
  const double n2 = away.squaredNorm();
  if (!(n2 > 0.0)) return dir;
  const Vec2 n = away / std::sqrt(n2);
  const double into = dir.dot(n);
  if (into >= 0.0) return dir;
  const Vec2 t = dir - n * into;
  return t.norm() > 1e-3 ? t.normalized() : dir;
}

namespace {

class GuidedController final : public Controller {
 public:
  GuidedController(const Gains& g, const ShapeLayers& layers, const AgentParams& a) : layers_(layers), agents_(a) {
    c1_ = g.at("c1"), k_enter_ = g.at("k_enter"), c_ref_ = g.at("c_ref");
    c_obst_ = g.at("c_obst") > 0 ? g.at("c_obst") : g.at("c_rep");
    rep_range_ = g.at("rep_range") > 0 ? std::min(g.at("rep_range"), a.r_avoid) : a.r_avoid;
    rep_band_ = g.at("rep_band") > 0 ? std::min(g.at("rep_band"), rep_range_) : rep_range_;
    c_all_ = g.at("c_all"), c_free_ = g.at("c_free"), c_rep_ = g.at("c_rep"), c_align_ = g.at("c_align");
    safety_ = g.at("safety") != 0.0, safety_gap_ = g.at("safety_gap");
    const double lag = g.at("lag"), window = g.at("window"), max_cells = g.at("max_window_cells");
    const double occupy = g.at("occupy");
    const double l = layers.cellSide();
    alpha_ = std::min(1.0, lag * a.dt / 0.01);
    window_ = Window(window > 0 ? window : a.r_sense, l, static_cast<int>(max_cells), layers.width());
    // A neighbour occupies the square of cells that lie (mostly) within +-r_occ of its own cell's centre:
    // max(1, round(r_occ / l - 1/2)) cells each side, a physical half-width, so about the same area on
    // any raster (0.6 m: 1 cell on the paper's raster, as published; 4 cells at l = 0.137 m).
    const double r_occ = occupy > 0 ? occupy : 0.4 * a.r_avoid;
    occupy_cells_ = std::max(1, static_cast<int>(std::lround(r_occ / l - 0.5)));
    buildTargets();
    black_ = blackFlags(layers_);
    rows_ = RowBlocks(window_, layers.width());
  }

  std::string_view name() const override { return "guided"; }
  bool usesPathTarget() const override { return true; }

  // eta per gray cell: the darkest of its 8 neighbours (orthogonal first, as shape_assembly).
  void buildTargets() {
    const int W = layers_.width(), H = layers_.height();
    const auto& d = layers_.deltas();
    target_.assign(d.size(), -1);
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * W + c;
        if (d[i] == 0.0f || d[i] >= 1.0f) continue;
        target_[i] = darkerNeighbour(layers_, c, r, d[i]);
      }
  }

  void computeCommands(const SwarmView& view, std::size_t begin, std::size_t end, std::span<Vec2> out) const override {
    checkView(view, begin, end, out, /*need_target=*/false, /*need_ref_velocity=*/true);
    if (view.path_target.size() != view.position.size())
      throw std::invalid_argument("computeCommands: path_target size differs from position size");
    thread_local std::vector<std::uint8_t> occ;
    thread_local std::vector<collision::NearestPoint> obstacles;
    thread_local std::vector<SafetyConstraint> constraints;
    thread_local std::vector<float> gather, freew;
    occ.resize(window_.boxSize());
    freew.resize(window_.boxSize() + 4);  // a block's last lanes may read past the box (weight 0)
    const int W = layers_.width(), K = layers_.levels();
    const double l = layers_.cellSide(), ra = agents_.r_avoid;
    const double rw = window_.radius;
    const ContactRanges contacts = contactRanges(agents_, safety_, safety_gap_);
    const double vmax = agents_.v_max;
    const double band = K * l;  // metres of gray band: delta = chessboard distance / (K l)
    FrameCache frames;
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 p = view.position[i], vi = view.velocity[i];
      const LayerFrame& frame = frames.get(view.layer_pose[i]);
      const Vec2 local = frame.toLocal(p);
      const CellIndex cell = layers_.cellOfLocal(local);
      const double xi = cell.inside ? layers_.delta(cell.col, cell.row) : 1.0;
      const auto nb = view.sensed ? view.sensed->of(i) : std::span<const std::uint32_t>{};
      // Repulsion range from other agents: rep_band in the gray band (0 < xi < 1), rep_range elsewhere
      // (both r_avoid by default). A shorter rep_band lets an agent at the shape's edge past the
      // neighbours already inside, which a full shape (eq. 3) otherwise presses outward.
      const double rr = xi > 0.0 && xi < 1.0 ? rep_band_ : rep_range_, rr2 = rr * rr;

      // Interaction first (the entering direction slides along obstacles): c_rep (r / d - 1) away from
      // each neighbour within r = rr and each obstacle nearest point within r = r_avoid (unbounded as
      // d -> 0: the law's own avoidance), plus velocity alignment.
      constexpr double kMinD = 1e-6;
      Vec2 rep, rep_obst, align;
      for (std::uint32_t j : nb) align += view.velocity[j] - vi;
      const Vec2 escape = visitContacts(
          view, i, nb, contacts, obstacles, constraints,
          [&](Vec2 dir, double d, double d2) {
            if (d2 < rr2) rep += dir * (rr / std::max(d, kMinD) - 1.0);
          },
          [&](Vec2 dir, double d) {
            if (d < ra) rep_obst += dir * (ra / std::max(d, kMinD) - 1.0);
          });
      Vec2 u = c_obst_ == c_rep_ ? c_rep_ * (rep + rep_obst) : c_rep_ * rep + c_obst_ * rep_obst;
      if (escape.x != 0.0 || escape.y != 0.0) u += escape;  // moving obstacles in range
      if (!nb.empty()) u += (c_align_ / static_cast<double>(nb.size())) * align;

      // Entering. Outside the gray band (xi = 1): eq. 14, speed c1 toward the path point m steps ahead
      // of the agent's own nearest path point (the carrot from where the agent is, so a straggler
      // follows the path around obstacles instead of heading straight for the goal). In the band, at
      // min(c1, k_enter K l xi) -- k_enter times the chessboard distance to the shape in metres --
      // toward the same carrot while it lies in a darker cell than the agent's, else toward the darker
      // neighbour cell eta.
      // Either direction slides along the obstacles in range (its part into them removed), so a pull
      // that points into an obstacle band follows the band instead of stalling against it.
      u += c_ref_ * view.reference_velocity[i];
      Vec2 dir;
      double speed = 0.0;
      const Vec2 pt = view.path_target[i];
      const CellIndex pc = layers_.cellOf(frame, pt);
      const double carrot_delta = pc.inside ? layers_.delta(pc.col, pc.row) : 1.0;
      if (xi >= 1.0) {
        dir = (pt - p).normalized(), speed = c1_;
      } else if (xi > 0.0 && carrot_delta < xi) {
        // In the band, the path still leads somewhere darker: keep following it (the band can reach
        // past obstacles the layer's gradient would run into).
        dir = (pt - p).normalized(), speed = std::min(c1_, k_enter_ * band * xi);
      } else if (xi > 0.0) {
        const int t = target_[static_cast<std::size_t>(cell.row) * W + cell.col];
        if (t >= 0) dir = (layers_.cellCenter(frame, t % W, t / W) - p).normalized(), speed = std::min(c1_, k_enter_ * band * xi);
        // The darker neighbour lies beyond obstacles in range (the gradient points into them): the
        // path, planned around them, leads on instead (an obstacle band inside a wide gray band would
        // otherwise hold the agent where the gradient and the repulsion cancel).
        if (t >= 0 && dir.dot(rep_obst) < 0.0) dir = (pt - p).normalized();
      }
      // An agent left behind an obstacle by a replan (the one shared path does not lead it around)
      // follows the map's navigation field instead of its own pull: in the gray band wherever the
      // field guides it (the straight way to the goal is blocked on the map; a whole group, not only
      // its row in contact, so the rows behind do not press the front row in), outside it where the
      // pull runs into an obstacle in range.
      const bool blocked = xi < 1.0 && !view.guide_blocked.empty() && view.guide_blocked[i];
      if (xi > 0.0 && !view.guide.empty() && (blocked || dir.dot(rep_obst) < 0.0)) {
        const Vec2 g = view.guide[i];
        if (g.x != 0.0 || g.y != 0.0) dir = g;
      }
      u += speed * slideAlong(dir, rep_obst);

      // Exploration: c_all (rho_all - p) + c_free (rho_free - p), the phi-weighted means of the black
      // cells within r_w and of those no sensed neighbour occupies; only when a black cell can lie
      // within r_w (the chessboard distance bounds it).
      if (cell.inside && (xi * K - 1.0) * l <= rw + l && (c_all_ > 0.0 || c_free_ > 0.0)) {
        const Vec2 e = local - layers_.cellCenterLocal(cell.col, cell.row);
        // phi = (1 + cos(pi d / r_w)) / 2 as a float polynomial in d^2 / r_w^2 on 4 lanes (the
        // published law's sweep, shared with shape_assembly, with the cheaper phiHalfCos4; error < 1e-6
        // against the double cosine).
        WindowSums ws;
        if (window_.stride == 1) {
          markOccupied(freew, window_, layers_, frame, cell, nb, view.position, occupy_cells_);
          ws = sweepRowBlocks(window_, rows_, layers_, black_, cell, e, freew, gather);
        } else {
          markOccupied(occ, window_, layers_, frame, cell, nb, view.position, occupy_cells_);
          ws = sweepWindow<phiHalfCos4>(window_, layers_, black_, cell, e, occ, gather);
        }
        const double ax = ws.ax, ay = ws.ay, aw = ws.aw, fx = ws.fx, fy = ws.fy, fw = ws.fw;
        Vec2 ex;  // layer frame; (rho - p) = sum w (q - p) / sum w
        if (aw > 0.0) ex += Vec2{ax, ay} * (c_all_ / aw);
        if (fw > 0.0) ex += Vec2{fx, fy} * (c_free_ / fw);
        u += frame.rotateToWorld(ex);
      }

      // Saturation, first-order lag, then the optional safety filter (off by default).
      u = saturate(u, vmax);
      out[i] = safetyFilter(saturate(alpha_ * u + (1.0 - alpha_) * vi, vmax), constraints);
    }
  }

 private:
  ShapeLayers layers_;
  AgentParams agents_;
  double rep_range_ = 1.5, rep_band_ = 1.5, c_obst_ = 25.0;
  double c1_, k_enter_, c_ref_, c_all_, c_free_, c_rep_, c_align_, alpha_ = 0.1, safety_gap_ = 0.02;
  bool safety_ = false;
  Window window_;
  int occupy_cells_ = 1;
  std::vector<int> target_;
  std::vector<float> black_;  // blackFlags(layers_)
  RowBlocks rows_;            // window_ in blocks of 4 columns (stride 1)
};

}  // namespace

}  // namespace swarmform::formation::detail

namespace swarmform::formation {

void registerGuidedController(ControllerRegistry& registry) {
  using detail::gain;
  ControllerType t;
  t.name = "guided";
  t.description =
      "path-guided shape assembly (default): eq. 14 toward the path's predicted centre outside the shape's gray "
      "band, then gradient entering + exploration to free black cells + repulsion, gains scaled by l and K";
  t.params = {
      gain("c1", "5", 0, 1000, "m/s",
           "entering speed (m/s) toward the predicted centre P_c,i(k+m) on the path while the agent is outside the "
           "gray band (eq. 14 at delta = 1); also caps the in-band entering speed"),
      gain("k_enter", "1", 0, 1000, "1/s",
           "in-band entering gain (1/s): speed k_enter K l delta = k_enter x the chessboard distance to the shape "
           "in metres, toward the darker neighbour cell (resolution-free)"),
      gain("c_ref", "1", 0, 10, "", "weight of the layer's reference-velocity feed-forward (0 with the layer at goal)"),
      gain("c_all", "5", 0, 1000, "1/s", "exploration gain (1/s) toward the weighted mean of all black cells in view"),
      gain("c_free", "15", 0, 1000, "1/s",
           "exploration gain (1/s) toward the weighted mean of the black cells no sensed neighbour occupies"),
      gain("occupy", "0", 0, 100, "m",
           "half-width (m) of the square a neighbour occupies (max(1, round(occupy/l - 1/2)) cells each side); "
           "0 = 0.4 r_avoid"),
      gain("c_rep", "80", 0, 1000, "m/s",
           "repulsion gain (m/s) of (rep_range/d - 1) per neighbour within rep_range (stiff: a formed swarm "
           "keeps nearly equal spacings under the shape's packing pressure)"),
      gain("c_obst", "25", 0, 1000, "m/s",
           "repulsion gain (m/s) of (r_avoid/d - 1) per obstacle point within r_avoid; 0 = c_rep"),
      gain("rep_range", "0", 0, 100, "m",
           "range (m) of the repulsion between agents, c_rep (rep_range/d - 1) within it (at most r_avoid); 0 = r_avoid"),
      gain("rep_band", "1.3", 0, 100, "m",
           "repulsion range (m) from agents for an agent in the gray band (0 < delta < 1; at most rep_range); "
           "0 = rep_range"),
      gain("c_align", "1", 0, 100, "", "velocity alignment gain on mean_j(v_j - v_i) over the sensed neighbours"),
      gain("lag", "0.1", 0, 1, "",
           "first-order lag weight per 0.01 s: v <- a u + (1 - a) v, a = lag dt / 0.01 (clipped to 1)",
           /*lo_exclusive=*/true),
      gain("window", "0", 0, 100, "m", "exploration radius r_w (m) of the cosine weight; 0 = r_sense"),
      gain("max_window_cells", "400", 1, 1000, "cells",
           "window radius cap in cells (exact below it; above it the window is sampled every k cells)"),
      gain("safety", "0", 0, 1, "",
           "1 = the safety filter as an extra guard (limits the closing speed near contact); 0 = the law alone"),
      gain("safety_gap", "0.02", 0, 1, "m", "gap (m) the safety filter keeps between bodies (and body and obstacle)"),
  };
  t.factory = [](const Gains& g, const ShapeLayers& layers, const AgentParams& a) -> std::unique_ptr<Controller> {
    return std::make_unique<detail::GuidedController>(g, layers, a);
  };
  t.placement = "goal";  // the layer waits at the goal; the path brings the swarm there
  registry.add(std::move(t));
}

}  // namespace swarmform::formation
