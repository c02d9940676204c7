// The paper's motion law (eqs. 14-18) as docs/controllers.md reads it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "collision/world.h"
#include "formation/controller_internal.h"

namespace swarmform::formation::detail {

namespace {

// (int)ceil(x) and (int)floor(x) for |x| < 2^31 without the libm-compatible sequences: truncation
// toward zero is exact, and it is off by one exactly when it lies on the wrong side of x.
inline int iceil(double x) {
  const int t = static_cast<int>(x);
  return t + (static_cast<double>(t) < x);
}
inline int ifloor(double x) {
  const int t = static_cast<int>(x);
  return t - (static_cast<double>(t) > x);
}

class PaperController final : public Controller {
 public:
  PaperController(const Gains& g, const ShapeLayers& layers, const AgentParams& a) : layers_(layers), agents_(a) {
    c1_ = g.at("c1"), c2_ = g.at("c2"), c3_ = g.at("c3"), lambda_ = g.at("lambda");
    exp_soft_ = g.at("exp_soft"), safety_ = g.at("safety") != 0.0, safety_gap_ = g.at("safety_gap");
    const double window = g.at("window");
    const double max_cells = g.at("max_window_cells");
    auto need = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(std::string("controller 'paper': ") + what);
    };
    need(c1_ >= 0 && c2_ >= 0 && c3_ >= 0, "gains c1, c2, c3 must be >= 0");
    need(lambda_ >= 0, "lambda must be >= 0");
    need(window >= 0, "window must be >= 0 (0 = r_sense)");
    need(exp_soft_ >= 0 && exp_soft_ <= 1, "exp_soft must be in [0, 1]");
    need(max_cells >= 1 && max_cells <= 1000, "max_window_cells must be in [1, 1000]");
    need(safety_gap_ >= 0, "safety_gap must be >= 0");
    window_ = Window(window > 0 ? window : a.r_sense, layers.cellSide(), static_cast<int>(max_cells), layers.width());
  }

  std::string_view name() const override { return "paper"; }

  void computeCommands(const SwarmView& view, std::size_t begin, std::size_t end, std::span<Vec2> out) const override {
    checkView(view, begin, end, out, /*need_target=*/true, /*need_ref_velocity=*/false);
    thread_local std::vector<float> pher;
    thread_local std::vector<collision::NearestPoint> obstacles;
    thread_local std::vector<SafetyConstraint> constraints;
    thread_local std::vector<float> gather;
    pher.resize(window_.boxSize() + 4);   // slack for the row fill's last 4-float group
    float* const pher_box = pher.data();  // not re-read from the thread_local in the loops
    const std::size_t pher_size = pher.size();
    gather.resize(window_.paddedSize() + 4);
    float* const dp = gather.data();
    const double ra = agents_.r_avoid, ra2 = ra * ra;
    const double win = window_.radius, win2 = win * win;
    const double reach = win + ra + layers_.cellSide();  // neighbours farther than this leave no pheromone in view
    const double step = window_.step;
    const int half = window_.half, pitch = window_.pitch(), extent = window_.extent;
    // Column centres (a - half) step in float, computed as the vector form did: the integer sum
    // (a - half) + lane is exact in float, so float(c - half) * step_f gives the same bits.
    thread_local std::vector<float> colx_buf, qx2_buf;
    colx_buf.resize(static_cast<std::size_t>(pitch)), qx2_buf.resize(static_cast<std::size_t>(pitch));
    float* const colx = colx_buf.data();
    float* const qx2 = qx2_buf.data();
    // Row centres -b step of the box (the same double product the loop would form).
    thread_local std::vector<double> rowy_buf;
    rowy_buf.resize(static_cast<std::size_t>(window_.side()));
    double* const rowy = rowy_buf.data();
    for (int b = -window_.half; b <= window_.half; ++b) rowy[b + window_.half] = -b * window_.step;
    {
      const float step_f = static_cast<float>(step);
      for (int c = 0; c < pitch; ++c) colx[c] = static_cast<float>(c - half) * step_f;
    }
    const ContactRanges contacts = contactRanges(agents_, safety_, safety_gap_);
    const double vmax = agents_.v_max;
    const float* deltas = layers_.deltas().data();
    const int W = layers_.width(), H = layers_.height();
    const float ra_f = static_cast<float>(ra), ra2_f = ra_f * ra_f, inv_ra_f = 1.0f / ra_f;
    FrameCache frames;
    for (std::size_t i = begin; i < end; ++i) {
      const Vec2 p = view.position[i];
      const LayerFrame& frame = frames.get(view.layer_pose[i]);
      const Vec2 local = frame.toLocal(p);
      const CellIndex cell = layers_.cellOfLocal(local);
      const double delta_i = cell.inside ? layers_.delta(cell.col, cell.row) : 1.0;
      const auto nb = view.sensed ? view.sensed->of(i) : std::span<const std::uint32_t>{};

      // Eq. 14: entering, toward the predicted centre P_c,i(k+m), magnitude c1 delta_i.
      Vec2 v = (c1_ * delta_i) * (view.target[i] - p).normalized();

      // Eqs. 15-16 (docs/controllers.md reading): weight 1 - delta' with delta' raised by the neighbours'
      // pheromone; only inside the gray band (the factor 1 - delta_i).
      if (delta_i < 1.0 && c2_ > 0.0) {
        const Vec2 e = local - layers_.cellCenterLocal(cell.col, cell.row);  // agent - own cell centre
        std::fill(pher_box, pher_box + pher_size, 0.0f);
        if (lambda_ > 0.0) {
          for (std::uint32_t j : nb) {
            const Vec2 dj = view.position[j] - p;
            if (std::abs(dj.x) > reach || std::abs(dj.y) > reach) continue;
            // Neighbour relative to the own cell centre, in the layer frame.
            const Vec2 u = Vec2{frame.cos_h * dj.x + frame.sin_h * dj.y, -frame.sin_h * dj.x + frame.cos_h * dj.y} + e;
            // Rows and columns within r_avoid and within the window's extent (box cells beyond it are
            // never read), the columns widened to whole 4-float groups of the row (pitch % 4 == 0).
            const int b0 = std::max(-extent, iceil((-u.y - ra) / step));
            const int b1 = std::min(extent, ifloor((-u.y + ra) / step));
            const int c0 = (std::max(half - extent, iceil((u.x - ra) / step) + half)) & ~3;
            const int c1 = std::min(half + extent + 1, ifloor((u.x + ra) / step) + half + 1);
            if (b0 > b1 || c0 >= c1) continue;  // reaches no cell of the box (the loops would not run)
            // 4-float vectors; the pheromone max(0, 1 - |q - p_j| / r_avoid) is 0 wherever a cell is
            // farther than r_avoid, so the extra lanes add nothing.
            const F4 ux = splat4(static_cast<float>(u.x)), inv = splat4(inv_ra_f), one = splat4(1.0f);
            // qx^2 depends on the column only: once per neighbour, not once per row (same float ops).
            for (int a = c0; a < c1; a += 4) {
              const F4 qx = load4(colx + a) - ux;
              store4(qx2 + a, qx * qx);
            }
            float* row = pher_box + static_cast<std::ptrdiff_t>(b0 + half) * pitch + c0;
            const float* q2 = qx2 + c0;
            const int groups = (c1 - c0 + 3) >> 2;  // 2 or 3 at the paper's sizes: unrolled below
            auto stamp = [&](int g, F4 qy2v) {
              const F4 v = one - sqrt4(load4(q2 + 4 * g) + qy2v) * inv;
              store4(row + 4 * g, load4(row + 4 * g) + positivePart4(v));
            };
            for (int b = b0; b <= b1; ++b, row += pitch) {
              const float qy = static_cast<float>(rowy[b + half] - u.y), qy2v1 = qy * qy;
              if (qy2v1 >= ra2_f) continue;
              const F4 qy2v = splat4(qy2v1);
              stamp(0, qy2v);
              if (groups > 1) stamp(1, qy2v);
              if (groups > 2) stamp(2, qy2v);
              for (int g = 3; g < groups; ++g) stamp(g, qy2v);
            }
          }
        }
        const bool fast = window_.interior(cell.col, cell.row, W, H);
        const float* base = deltas + static_cast<std::ptrdiff_t>(cell.row) * W + cell.col;
        const float lam = static_cast<float>(lambda_), ex = static_cast<float>(e.x), ey = static_cast<float>(e.y);
        const float win2_f = static_cast<float>(win2);
        const std::size_t nc = window_.paddedSize();
        const int* lin = window_.lin.data();
        const int* box = window_.box.data();
        const int *wdc = window_.dc.data(), *wdr = window_.dr.data();
        const float *wdx = window_.dx.data(), *wdy = window_.dy.data(), *wlen = window_.len.data();
        constexpr std::size_t kL = Window::kLanes;
        // delta' = min(1, delta + lambda pher) per window cell, then a branch-free pass in 4-float
        // vectors (padding cells lie far outside the disc: weight 0). Cell k feeds lane k mod 4.
        static_assert(kL % 4 == 0);
        const F4 exv = splat4(ex), eyv = splat4(ey), r2v = splat4(win2_f), one = splat4(1.0f);
        F4 axv = {}, ayv = {}, awv = {};
        auto accumulate = [&](std::size_t k, F4 d) {
          const F4 qx = load4(wdx + k) - exv, qy = load4(wdy + k) - eyv;
          // weight 1 - delta' (0 on white cells whatever the pheromone, 0 outside the disc)
          const F4 w = keep4(one - d, qx * qx + qy * qy <= r2v);
          axv += w * qx, ayv += w * qy, awv += w * load4(wlen + k);
        };
        if (fast && window_.stride == 1 && window_.interior(cell.col + 3, cell.row, W, H)) {
          // Whole window in the raster (3 columns to spare), cells contiguous along each row: fill
          // delta' row by row with 4-float loads (the same float operations per cell as the scalar
          // form), then accumulate with cell k in lane k mod 4 as everywhere else. A row's last group
          // may run up to 3 cells past its run: into the next run's slots (rewritten next) or the
          // padding, reading raster cells of the same row and box cells of the padded scratch.
          const F4 lamv = splat4(lam);
          const int *rfirst = window_.row_first.data(), *rcount = window_.row_count.data();
          for (int r = 0; r < window_.side(); ++r) {
            const int n = rcount[r], k0 = rfirst[r];
            const float* drow = base + lin[k0];
            const float* prow = pher_box + box[k0];
            for (int t = 0; t < n; t += 4) store4(dp + k0 + t, min4(load4(drow + t) + lamv * load4(prow + t), one));
          }
          for (std::size_t k = 0; k < nc; k += 4) accumulate(k, load4(dp + k));
        } else if (fast) {
          // Unchecked loads when the whole window lies in the raster, fused with the accumulation:
          // the same float operations per lane as the scalar min(1, delta + lam * pher).
          const F4 lamv = splat4(lam);
          for (std::size_t k = 0; k < nc; k += 4) {
            const F4 d = {base[lin[k]], base[lin[k + 1]], base[lin[k + 2]], base[lin[k + 3]]};
            const F4 ph = {pher_box[box[k]], pher_box[box[k + 1]], pher_box[box[k + 2]], pher_box[box[k + 3]]};
            accumulate(k, min4(d + lamv * ph, one));
          }
        } else {
          for (std::size_t k = 0; k < nc; ++k)
            dp[k] = std::min(1.0f, layers_.delta(cell.col + wdc[k], cell.row + wdr[k]) + lam * pher_box[box[k]]);
          for (std::size_t k = 0; k < nc; k += 4) accumulate(k, load4(dp + k));
        }
        const float sxf = sum4(axv), syf = sum4(ayv), wsf = sum4(awv);
        const double sx = sxf, sy = syf, wsum = wsf;
        const double sn = std::sqrt(sx * sx + sy * sy);
        const double denom = std::max(sn, exp_soft_ * wsum);
        if (denom > 0.0) v += (c2_ * (1.0 - delta_i) / denom) * frame.rotateToWorld({sx, sy});
      }

      // Eq. 17: avoidance over collision points within r_avoid (neighbours and obstacle nearest points).
      // sum_k (p - P_k)(r_avoid - |p - P_k|) / max(|sum_k (p - P_k)|, max_k |p - P_k|): the printed
      // denominator with a guard so nearly cancelling (symmetric) collision points cannot blow it up;
      // it equals the printed form whenever |sum| >= the largest single distance (e.g. one point).
      Vec2 num, dsum;
      double dmax = 0.0;
      auto point = [&](Vec2 diff, double d) {  // diff = p - P_k (unit direction * d), d = |p - P_k|
        num += diff * (ra - d);
        dsum += diff;
        dmax = std::max(dmax, d);
      };
      constexpr double kTiny = 1e-9;
      const Vec2 escape = visitContacts(
          view, i, nb, contacts, obstacles, constraints,
          [&](Vec2 dir, double d, double d2) {
            if (d2 < ra2) point(dir * std::max(d, kTiny), d);
          },
          [&](Vec2 dir, double d) {  // d signed: r_avoid - d > r_avoid inside
            if (d < ra) point(dir * std::max(std::abs(d), kTiny), d);
          });
      const double den = std::max(dsum.norm(), dmax);
      if (den > 0.0) v += num * (c3_ / den);
      if (escape.x != 0.0 || escape.y != 0.0) v += escape;  // moving obstacles in range

      // Eq. 18: the sum, saturated at v_max; then the safety filter (shrinks v only).
      out[i] = safetyFilter(saturate(v, vmax), constraints);
    }
  }

 private:
  ShapeLayers layers_;
  AgentParams agents_;
  double c1_, c2_, c3_, lambda_, exp_soft_, safety_gap_;
  bool safety_ = true;
  Window window_;
};

}  // namespace

}  // namespace swarmform::formation::detail

namespace swarmform::formation {

void registerPaperController(ControllerRegistry& registry) {
  using detail::gain;
  ControllerType t;
  t.name = "paper";
  t.description =
      "the paper's law (eqs. 14-18): entering toward the predicted centre + pheromone exploration + avoidance";
  t.params = {
      gain("c1", "50", 0, 1000, "m/s",
           "entering gain (m/s at delta = 1; eq. 14, times the cell's delta, then saturated at v_max): high so the "
           "pull stays strong (c1/K) in the last gray rings; far out it saturates at v_max"),
      gain("c2", "4", 0, 100, "m/s",
           "exploration speed (m/s) inside the gray band (eq. 16, times 1 - delta): filling the arms vs jitter"),
      gain("c3", "25", 0, 1000, "1/s",
           "avoidance gain (1/s) (eq. 17): speed per metre of intrusion into r_avoid; larger = safer, stiffer"),
      gain("lambda", "0.4", 0, 10, "",
           "pheromone strength (eq. 15): how much a neighbour lightens the cells around it (0 = none)"),
      gain("window", "0", 0, 100, "m",
           "exploration window radius M_op (m); 0 = r_sense. Larger = sees farther free cells, costs more"),
      gain("exp_soft", "0.2", 0, 1, "",
           "exploration soft normalisation: below this weighted imbalance |sum w (q-p)| / sum w |q-p| the unit "
           "vector of eq. 16 shrinks linearly (0 = the printed unit vector; avoids jitter in symmetric surroundings)"),
      gain("max_window_cells", "16", 1, 1000, "cells",
           "window radius cap in cells; larger windows are sampled every k cells (bounds cost)"),
      gain("safety", "1", 0, 1, "",
           "1 = safety filter on (not in the paper): limits the closing speed toward any agent/obstacle within one "
           "step of contact so bodies never overlap; 0 = the bare law"),
      gain("safety_gap", "0.02", 0, 1, "m", "gap (m) the safety filter keeps between bodies (and body and obstacle)"),
  };
  t.factory = [](const Gains& g, const ShapeLayers& layers, const AgentParams& a) -> std::unique_ptr<Controller> {
    return std::make_unique<detail::PaperController>(g, layers, a);
  };
  t.placement = "goal";  // the layer waits at the goal; agents enter it as they arrive
  registry.add(std::move(t));
}

}  // namespace swarmform::formation
