#pragma once
// Private helpers shared by the controllers (not part of the public contract).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/vec2.h"
#include "collision/world.h"
#include "formation/controller.h"
#include "formation/shape_layers.h"

namespace swarmform::formation::detail {

// Checks the snapshot once per computeCommands call (cheap; catches wiring mistakes early).
inline void checkView(const SwarmView& v, std::size_t begin, std::size_t end, std::span<Vec2> out, bool need_target,
                      bool need_ref_velocity) {
  const std::size_t n = v.position.size();
  auto bad = [](const std::string& what) { throw std::invalid_argument("computeCommands: " + what); };
  if (begin > end || end > n)
    bad("range [" + std::to_string(begin) + ", " + std::to_string(end) + ") outside 0.." + std::to_string(n));
  if (out.size() < end) bad("out has " + std::to_string(out.size()) + " entries, need >= " + std::to_string(end));
  if (v.velocity.size() != n) bad("velocity size differs from position size");
  if (v.layer_pose.size() != n) bad("layer_pose size differs from position size");
  if (need_target && v.target.size() != n) bad("target size differs from position size");
  if (need_ref_velocity && v.reference_velocity.size() != n) bad("reference_velocity size differs from position size");
  if (v.sensed && v.sensed->agents() != n) bad("sensed neighbour list size differs from position size");
}

inline void checkAgents(const AgentParams& a) {
  auto ok = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!ok(a.r_avoid) || !ok(a.r_sense) || !ok(a.v_max) || !ok(a.dt) || !(a.body_radius >= 0.0))
    throw std::invalid_argument(
        "controller: agent parameters must be > 0 (r_avoid, r_sense, v_max, dt) and body_radius >= 0");
}

// The cells of a bounded disc window around an agent, sampled every `stride` layer cells. Entry k is
// the cell offset (dc, dr) = stride * (a, b) from the agent's own cell; its centre sits at
// (dx, dy) = (dc l, -dr l) from the own cell's centre in the layer frame (rows grow downward).
struct Window {
  int stride = 1;
  int half = 0;       // box of side() rows x pitch() columns, a, b in [-half, half]
  double step = 1.0;  // stride * l
  double radius = 0;  // metres: cells whose centre lies within this distance of the agent
  int extent = 0;     // cells use only a, b in [-extent, extent] (<= half: the box corners may be empty)
  struct Cell {
    int dc, dr;    // layer-cell offset
    int box;       // index (b + half) pitch + (a + half) into the scratch box
    int lin;       // dr * W + dc: offset in the row-major delta array
    float dx, dy;  // centre offset from the own cell's centre (layer frame, metres)
    float len;     // |(dx, dy)|
  };
  std::vector<Cell> cells;
  // The same cells as structure-of-arrays (branch-free float loops), padded to a multiple of
  // kLanes with dummy cells far outside the disc (weight 0).
  static constexpr std::size_t kLanes = 8;
  std::vector<int> lin, box, dc, dr;
  std::vector<float> dx, dy, len;
  std::vector<int> row_first, row_count;  // per box row: first cell index k and number of cells

  Window() = default;
  Window(double radius_m, double cell_side, int max_cells, int layer_width) : radius(radius_m) {
    stride = std::max(1, static_cast<int>(std::ceil(radius_m / cell_side / std::max(1, max_cells))));
    step = stride * cell_side;
    // The agent is at most l sqrt(2)/2 from its own cell's centre.
    const double reach = radius_m + cell_side * 0.7071067811865476;
    half = static_cast<int>(std::ceil(reach / step));
    for (int b = -half; b <= half; ++b)
      for (int a = -half; a <= half; ++a) {
        const double dx = a * step, dy = -b * step;
        if (dx * dx + dy * dy > reach * reach) continue;
        cells.push_back({a * stride, b * stride, (b + half) * pitch() + (a + half),
                         b * stride * layer_width + a * stride, static_cast<float>(dx), static_cast<float>(dy),
                         static_cast<float>(std::sqrt(dx * dx + dy * dy))});
      }
    for (const Cell& c : cells) {
      extent = std::max(extent, std::max(std::abs(c.dc), std::abs(c.dr)) / stride);
      lin.push_back(c.lin), box.push_back(c.box), dc.push_back(c.dc), dr.push_back(c.dr);
      dx.push_back(c.dx), dy.push_back(c.dy), len.push_back(c.len);
    }
    // Per box row: the run of cells (listed row by row, columns ascending), for row-wise fills.
    row_first.assign(static_cast<std::size_t>(side()), 0), row_count.assign(static_cast<std::size_t>(side()), 0);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const int r = cells[k].box / pitch();
      if (row_count[r]++ == 0) row_first[r] = static_cast<int>(k);
    }
    while (lin.size() % kLanes) {
      lin.push_back(0), box.push_back(0), dc.push_back(0), dr.push_back(0);
      dx.push_back(1e18f), dy.push_back(0.0f), len.push_back(0.0f);
    }
  }
  std::size_t size() const { return cells.size(); }
  std::size_t paddedSize() const { return lin.size(); }
  int side() const { return 2 * half + 1; }
  int pitch() const { return (side() + 3) & ~3; }  // row stride, a multiple of 4 (vector rows)
  std::size_t boxSize() const { return static_cast<std::size_t>(side()) * pitch(); }
  // True when every window cell around (col, row) lies inside a W x H raster (unchecked lookups).
  bool interior(int col, int row, int W, int H) const {
    const int m = half * stride;
    return col - m >= 0 && row - m >= 0 && col + m < W && row + m < H;
  }
};

// 4-float vectors (GCC/Clang vector extension) for the window sweeps.
using F4 = float __attribute__((vector_size(16)));
using I4 = int __attribute__((vector_size(16)));
inline F4 load4(const float* q) {
  F4 v;
  std::memcpy(&v, q, sizeof v);
  return v;
}
inline void store4(float* q, F4 v) { std::memcpy(q, &v, sizeof v); }
inline F4 splat4(float x) { return F4{x, x, x, x}; }
// x where the comparison mask m is set (-1), 0 elsewhere (a bitwise and, no conversion).
inline F4 keep4(F4 x, I4 m) { return reinterpret_cast<F4>(reinterpret_cast<I4>(x) & m); }
inline F4 sqrt4(F4 v) {
#if defined(__SSE2__)
  // One sqrtps: IEEE square root per lane, the same bits as std::sqrt (which the default errno
  // semantics keep scalar, with a branch per lane).
  return reinterpret_cast<F4>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#else
  return F4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}
// keep4(v, v > 0): v where v > 0, +0.0 elsewhere (NaN included). On SSE2 one maxps(v, +0): it returns
// its second operand unless the first is greater (zeros of either sign and NaN give +0.0), so the bits
// are the same as the masked form.
inline F4 positivePart4(F4 v) {
#if defined(__SSE2__)
  return reinterpret_cast<F4>(_mm_max_ps(reinterpret_cast<__m128>(v), _mm_setzero_ps()));
#else
  return keep4(v, v > F4{0.0f, 0.0f, 0.0f, 0.0f});
#endif
}
// std::min(x, hi) per lane: x < hi ? x : hi (NaN gives hi), as minps(x, hi) computes it.
inline F4 min4(F4 x, F4 hi) {
#if defined(__SSE2__)
  return reinterpret_cast<F4>(_mm_min_ps(reinterpret_cast<__m128>(x), reinterpret_cast<__m128>(hi)));
#else
  return x < hi ? x : hi;
#endif
}
inline float sum4(F4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }

// The cosine weight phi(s) = (1 + cos(pi sqrt(s))) / 2 of a cell at squared distance s = d^2 / r_w^2
// from the agent, on 4 lanes: cos(pi sqrt(s)) = sum_k (-1)^k (pi^2 s)^k / (2k)!, truncated after k = 10
// and evaluated in float by Horner's rule (error < 1e-6 on [0, 1], no sqrt and no cos). s > 1 must
// be masked by the caller.
inline F4 phi4(F4 s) {
  static constexpr auto kC = [] {
    std::array<float, 11> c{};
    for (int k = 1; k <= 10; ++k)
      c[k] = static_cast<float>(std::numbers::pi * std::numbers::pi / ((2.0 * k - 1.0) * (2.0 * k)));
    return c;
  }();
  const F4 one = splat4(1.0f);
  F4 t = one;
  for (int k = 10; k >= 1; --k) t = one - t * s * splat4(kC[k]);
  return splat4(0.5f) * (one + t);
}

// The same weight, cheaper (the guided law): phi(s) = cos^2(pi sqrt(s) / 2) and
// cos(pi sqrt(s) / 2) = sum_k (-1)^k (pi^2 s / 4)^k / (2k)!, truncated after k = 6 (the first term
// left out is below 2.47^7 / 14! < 7e-9 on [0, 1]) and evaluated in float by Horner's rule in s:
// 6 multiply-adds and one square per 4 cells instead of phi4's 10 rounds. Error < 1e-6 on [0, 1]
// (float rounding; test/formation/guided_controller_test.cpp checks it against std::cos). s > 1 must
// be masked by the caller.
inline F4 phiHalfCos4(F4 s) {
  static constexpr auto kA = [] {
    std::array<float, 7> a{};
    double c = 1.0;  // (-1)^k (pi^2 / 4)^k / (2k)!
    for (int k = 0; k <= 6; ++k) {
      a[k] = static_cast<float>(c);
      c *= -(std::numbers::pi * std::numbers::pi / 4.0) / ((2.0 * k + 1.0) * (2.0 * k + 2.0));
    }
    return a;
  }();
  F4 c = splat4(kA[6]);
  for (int k = 5; k >= 0; --k) c = c * s + splat4(kA[k]);
  return c * c;
}

inline int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline int ceilDiv(int a, int b) { return -floorDiv(-a, b); }

// The exploration window's weighted sums around an agent in cell (col, row), `e` its offset from
// that cell's centre (layer frame): over the black cells q within r_w, (ax, ay) = sum phi (q - p) and
// aw = sum phi; (fx, fy, fw) the same over the black cells no sensed neighbour occupies.
struct WindowSums {
  double ax = 0, ay = 0, aw = 0, fx = 0, fy = 0, fw = 0;
};

// Marks in `occ` (the window's box, zeroed first) the cells each neighbour j in `nb` occupies: the
// square of +-occupy cells around its own cell.
// `T` uint8 (0 free, 1 occupied) or float (1 free, 0 occupied: a weight).
template <class T>
void markOccupied(std::vector<T>& occ, const Window& w, const ShapeLayers& layers, const LayerFrame& frame,
                  CellIndex cell, std::span<const std::uint32_t> nb, std::span<const Vec2> position, int occupy) {
  constexpr T kFreeCell = std::is_same_v<T, float> ? T(1) : T(0), kTaken = std::is_same_v<T, float> ? T(0) : T(1);
  const int half = w.half, pitch = w.pitch(), stride = w.stride;
  std::fill(occ.begin(), occ.end(), kFreeCell);
  for (std::uint32_t j : nb) {
    const CellIndex cj = layers.cellOf(frame, position[j]);
    const int oc = cj.col - cell.col, orow = cj.row - cell.row;
    const int a0 = std::max(-half, ceilDiv(oc - occupy, stride)), a1 = std::min(half, floorDiv(oc + occupy, stride));
    const int b0 = std::max(-half, ceilDiv(orow - occupy, stride)),
              b1 = std::min(half, floorDiv(orow + occupy, stride));
    for (int b = b0; b <= b1; ++b)
      for (int a = a0; a <= a1; ++a) occ[static_cast<std::size_t>(b + half) * pitch + (a + half)] = kTaken;
  }
}

// 1.0f for the black cells (delta = 0) of the layers' W x H raster, 0.0f elsewhere: sweepWindow's flags.
inline std::vector<float> blackFlags(const ShapeLayers& layers) {
  std::vector<float> b(layers.deltas().size());
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = layers.deltas()[i] == 0.0f ? 1.0f : 0.0f;
  return b;
}

// The window sweep: gathers the black and free flags (scalar loads from blackFlags(layers); unchecked
// when the whole window lies in the raster), then one branch-free pass in 4-float vectors with Phi as the weight; the
// padding cells lie outside r_w. `gather` is scratch.
template <F4 (*Phi)(F4) = phi4>
WindowSums sweepWindow(const Window& w, const ShapeLayers& layers, const std::vector<float>& black, CellIndex cell,
                       Vec2 e, const std::vector<std::uint8_t>& occ, std::vector<float>& gather) {
  const int W = layers.width(), H = layers.height();
  const bool fast = w.interior(cell.col, cell.row, W, H);
  const float* base = black.data() + static_cast<std::ptrdiff_t>(cell.row) * W + cell.col;
  const float exf = static_cast<float>(e.x), eyf = static_cast<float>(e.y);
  const float inv_rw2f = static_cast<float>(1.0 / (w.radius * w.radius));
  const std::size_t nc = w.paddedSize();
  const int* lin = w.lin.data();
  const int* box = w.box.data();
  const int *wdc = w.dc.data(), *wdr = w.dr.data();
  const float *wdx = w.dx.data(), *wdy = w.dy.data();
  gather.resize(2 * nc);
  float* blk = gather.data();
  float* fre = blk + nc;
  if (fast && w.stride == 1) {
    // Each box row's cells are consecutive columns of one raster row: contiguous copies.
    for (int r = 0; r < w.side(); ++r) {
      const int k0 = w.row_first[r], cnt = w.row_count[r];
      if (cnt > 0) std::memcpy(blk + k0, base + lin[k0], sizeof(float) * static_cast<std::size_t>(cnt));
    }
    for (std::size_t k = w.size(); k < nc; ++k) blk[k] = base[lin[k]];  // padding (outside r_w)
  } else if (fast) {
    for (std::size_t k = 0; k < nc; ++k) blk[k] = base[lin[k]];
  } else {
    for (std::size_t k = 0; k < nc; ++k) {
      const int c = cell.col + wdc[k], r = cell.row + wdr[k];
      blk[k] = c >= 0 && r >= 0 && c < W && r < H ? black[static_cast<std::size_t>(r) * W + c] : 0.0f;
    }
  }
  static constexpr float kFree[2] = {1.0f, 0.0f};  // by occ (0 or 1): no branch
  if (w.stride == 1) {
    // The same per box row: the occupancy bytes of a row's cells are consecutive too.
    for (int r = 0; r < w.side(); ++r) {
      const int k0 = w.row_first[r], cnt = w.row_count[r];
      const std::uint8_t* o = occ.data() + box[k0];
      for (int t = 0; t < cnt; ++t) fre[k0 + t] = o[t] ? 0.0f : blk[k0 + t];
    }
    for (std::size_t k = w.size(); k < nc; ++k) fre[k] = blk[k] * kFree[occ[box[k]]];
  } else {
    for (std::size_t k = 0; k < nc; ++k) fre[k] = blk[k] * kFree[occ[box[k]]];
  }
  const F4 exv = splat4(exf), eyv = splat4(eyf), inv = splat4(inv_rw2f), one = splat4(1.0f);
  F4 aax = {}, aay = {}, aaw = {}, afx = {}, afy = {}, afw = {};
  for (std::size_t k = 0; k < nc; k += 4) {
    const F4 qx = load4(wdx + k) - exv, qy = load4(wdy + k) - eyv;
    const F4 s = (qx * qx + qy * qy) * inv;  // d^2 / r_w^2
    const I4 in = s <= one;
    const F4 ph = keep4(Phi(keep4(s, in)), in);  // s -> 0 outside keeps the polynomial finite
    const F4 wb = ph * load4(blk + k), wf = ph * load4(fre + k);
    aax += wb * qx, aay += wb * qy, aaw += wb;
    afx += wf * qx, afy += wf * qy, afw += wf;
  }
  WindowSums r;
  r.ax = sum4(aax), r.ay = sum4(aay), r.aw = sum4(aaw);
  r.fx = sum4(afx), r.fy = sum4(afy), r.fw = sum4(afw);
  return r;
}

// The window of a stride-1 Window re-laid for the guided law's sweep: each box row's run of cells split
// into blocks of 4 consecutive columns (the last block of a row padded with cells far outside r_w), so
// a block's black flags are one 4-float load from the raster and its free weights one load from the
// float occupancy box: no gather pass.
struct RowBlocks {
  std::vector<int> lin, box;  // per block: raster offset (dr W + dc) and box index of its first cell
  std::vector<int> dc, dr;    // per block: its first cell's offset
  std::vector<float> dx, dy;  // per cell (4 per block): centre offset, padding at dx = 1e18
  int margin = 0;             // cells a block may reach past the window's half-width on the right

  RowBlocks() = default;
  explicit RowBlocks(const Window& w, int layer_width) {
    if (w.stride != 1) return;
    for (int r = 0; r < w.side(); ++r) {
      const int k0 = w.row_first[r], cnt = w.row_count[r];
      for (int t = 0; t < cnt; t += 4) {
        const Window::Cell& c = w.cells[static_cast<std::size_t>(k0 + t)];
        lin.push_back(c.dr * layer_width + c.dc), box.push_back(c.box), dc.push_back(c.dc), dr.push_back(c.dr);
        for (int u = 0; u < 4; ++u) {
          const bool real = t + u < cnt;
          dx.push_back(real ? w.cells[static_cast<std::size_t>(k0 + t + u)].dx : 1e18f);
          dy.push_back(real ? w.cells[static_cast<std::size_t>(k0 + t + u)].dy : 0.0f);
          if (!real) margin = std::max(margin, c.dc + u - w.half);
        }
      }
    }
  }
  std::size_t blocks() const { return lin.size(); }
};

// sweepWindow<phiHalfCos4> on RowBlocks (the guided law): the same terms, summed in another lane
// order. `freew` is the float occupancy box (markOccupied<float>, at least boxSize() + 4 entries);
// `gather` scratch for windows that cross the raster's edge (flags looked up one by one there).
inline WindowSums sweepRowBlocks(const Window& w, const RowBlocks& rb, const ShapeLayers& layers,
                                 const std::vector<float>& black, CellIndex cell, Vec2 e,
                                 const std::vector<float>& freew, std::vector<float>& gather) {
  const int W = layers.width(), H = layers.height();
  const int m = w.half;
  const bool fast = cell.col - m >= 0 && cell.row - m >= 0 && cell.col + m + rb.margin < W && cell.row + m < H;
  const std::size_t nb = rb.blocks();
  const float* base = black.data() + static_cast<std::ptrdiff_t>(cell.row) * W + cell.col;
  const float* flags = nullptr;  // per cell, when !fast
  if (!fast) {
    gather.resize(4 * nb);
    for (std::size_t j = 0; j < nb; ++j)
      for (int u = 0; u < 4; ++u) {
        const int c = cell.col + rb.dc[j] + u, r = cell.row + rb.dr[j];
        gather[4 * j + u] = c >= 0 && r >= 0 && c < W && r < H ? black[static_cast<std::size_t>(r) * W + c] : 0.0f;
      }
    flags = gather.data();
  }
  const F4 exv = splat4(static_cast<float>(e.x)), eyv = splat4(static_cast<float>(e.y));
  const F4 inv = splat4(static_cast<float>(1.0 / (w.radius * w.radius))), one = splat4(1.0f);
  F4 aax = {}, aay = {}, aaw = {}, afx = {}, afy = {}, afw = {};
  const float *dx = rb.dx.data(), *dy = rb.dy.data(), *fw = freew.data();
  for (std::size_t j = 0; j < nb; ++j) {
    const F4 qx = load4(dx + 4 * j) - exv, qy = load4(dy + 4 * j) - eyv;
    const F4 s = (qx * qx + qy * qy) * inv;  // d^2 / r_w^2
    const I4 in = s <= one;
    const F4 b = fast ? load4(base + rb.lin[j]) : load4(flags + 4 * j);
    const F4 wb = keep4(phiHalfCos4(keep4(s, in)), in) * b, wf = wb * load4(fw + rb.box[j]);
    aax += wb * qx, aay += wb * qy, aaw += wb;
    afx += wf * qx, afy += wf * qy, afw += wf;
  }
  WindowSums r;
  r.ax = sum4(aax), r.ay = sum4(aay), r.aw = sum4(aaw);
  r.fx = sum4(afx), r.fy = sum4(afy), r.fw = sum4(afw);
  return r;
}

// Caches the cosine and sine of the last pose seen (agents usually share one pose estimate, or
// nearly: consensus), so the trigonometry runs once per distinct pose, not once per agent.
class FrameCache {
 public:
  const LayerFrame& get(const Pose& p) {
    if (!valid_ || p.heading != heading_) {
      frame_ = LayerFrame(p);
      heading_ = p.heading;
      valid_ = true;
    }
    frame_.center = p.center;
    return frame_;
  }

 private:
  LayerFrame frame_;
  double heading_ = 0.0;
  bool valid_ = false;
};

// The safety filter (not in either paper; see docs/controllers.md): constraints v . n <= b, with n the
// unit vector from the agent toward a nearby agent or obstacle point and b >= 0 the closing speed
// that still leaves a gap after one step (half the gap per step for an agent, which does the same,
// the whole gap for an obstacle). Cyclic projection keeps the sideways motion; a final uniform
// scaling guarantees every constraint (v = 0 satisfies all of them since b >= 0). |v| never grows.
struct SafetyConstraint {
  Vec2 n;
  double b;
};

inline Vec2 safetyFilter(Vec2 v, std::span<const SafetyConstraint> cs) {
  if (cs.empty()) return v;
  for (int pass = 0; pass < 3; ++pass) {
    bool ok = true;
    for (const SafetyConstraint& c : cs) {
      const double s = v.dot(c.n) - c.b;
      if (s > 0.0) v -= c.n * s, ok = false;
    }
    if (ok) return v;
  }
  // b < 0 (an obstacle closing in faster than the gap allows: the agent must move away) cannot be met
  // by shrinking v; those constraints keep what the projections gave them.
  double scale = 1.0;
  for (const SafetyConstraint& c : cs) {
    const double vn = v.dot(c.n);
    if (c.b >= 0.0 && vn > c.b) scale = std::min(scale, c.b / vn);
  }
  return v * scale;
}

// Deterministic push-apart direction for two coincident points (i < j pushes i to -x, j to +x).
// The entering target of gray cell (c, r) with gray value `own`: the index (r * width + c) of the
// darkest of its 8 neighbours that is darker than it, orthogonal ones first (the first of equals
// wins); -1 when none is darker.
inline int darkerNeighbour(const ShapeLayers& layers, int c, int r, float own) {
  static const int kOff[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  const int W = layers.width();
  int target = -1;
  float best = own;
  for (const auto& o : kOff) {
    const float v = layers.delta(c + o[0], r + o[1]);
    if (v < best) best = v, target = (r + o[1]) * W + (c + o[0]);
  }
  return target;
}

inline Vec2 tieDirection(std::size_t i, std::size_t j) { return i < j ? Vec2{-1.0, 0.0} : Vec2{1.0, 0.0}; }

// What the two laws share in their avoidance term: which nearby agents and obstacle points they look
// at, the unit direction away from each, and the safety filter's constraints.
struct ContactRanges {
  double near2 = 0.0;           // squared distance: sensed neighbours closer than this are visited
  double avoid = 0.0;           // r_avoid: a moving obstacle this close is escaped (visitContacts)
  double obstacle_query = 0.0;  // obstacle nearest points within this distance are visited
  double contact_agent = 0.0;   // centre distance the filter keeps between two agents
  double contact_obst = 0.0;    // centre-to-surface distance it keeps from an obstacle
  double inv_dt = 0.0, vmax = 0.0;
  bool safety = true;
};

// Farther than near / obstacle_query the safety bound exceeds v_max and cannot bind, and the point
// lies outside r_avoid.
inline ContactRanges contactRanges(const AgentParams& a, bool safety, double safety_gap) {
  ContactRanges r;
  r.contact_agent = 2.0 * a.body_radius + safety_gap;
  r.contact_obst = a.body_radius + safety_gap;
  r.vmax = a.v_max, r.inv_dt = 1.0 / a.dt, r.safety = safety, r.avoid = a.r_avoid;
  const double near = std::max(a.r_avoid, safety ? r.contact_agent + 2.0 * a.v_max * a.dt : 0.0);
  r.near2 = near * near;
  r.obstacle_query = std::max(a.r_avoid, safety ? r.contact_obst + a.v_max * a.dt : 0.0);
  return r;
}

// Visits agent i's neighbours j closer than sqrt(near2) as on_agent(dir, d, d2) and the obstacle
// nearest points as on_obstacle(dir, signed distance), dir the unit vector away from the point
// (toward the boundary when inside an obstacle), in list order; `constraints` ends with the safety
// filter's constraints (both agents filter, so each may close half the gap per step; a convex
// obstacle lies beyond the tangent at its nearest point).
// Moving obstacles (issue 14): the returned escape velocity is the sum, over obstacle points within
// r_avoid, of dir times the obstacle's closing speed (its velocity toward the agent), so a controller
// that adds it moves away at least as fast as a slow obstacle approaches; the filter's bound is on the
// closing speed relative to the obstacle. Zero (exactly) when no obstacle in range moves.
template <class OnAgent, class OnObstacle>
Vec2 visitContacts(const SwarmView& view, std::size_t i, std::span<const std::uint32_t> nb, const ContactRanges& r,
                   std::vector<collision::NearestPoint>& obstacles, std::vector<SafetyConstraint>& constraints,
                   OnAgent&& on_agent, OnObstacle&& on_obstacle) {
  constexpr double kTiny = 1e-9;
  const Vec2 p = view.position[i];
  constraints.clear();
  for (std::uint32_t j : nb) {
    const Vec2 diff = p - view.position[j];
    const double d2 = diff.squaredNorm();
    if (d2 >= r.near2) continue;
    const double d = std::sqrt(d2);
    const Vec2 dir = d > kTiny ? diff / d : tieDirection(i, j);
    on_agent(dir, d, d2);
    if (r.safety) {
      const double b = 0.5 * std::max(0.0, d - r.contact_agent) * r.inv_dt;
      if (b < r.vmax) constraints.push_back({-dir, b});
    }
  }
  Vec2 escape;
  if (!view.world) return escape;
  const Vec2 shift = view.obstacle_shift.empty() ? Vec2{} : view.obstacle_shift[i];
  view.world->nearestWithin(p + shift, r.obstacle_query, obstacles);
  for (const collision::NearestPoint& o : obstacles) {
    const Vec2 diff = view.obstacle_shift.empty() ? p - o.point : p - (o.point - shift);
    const double dn = diff.norm();
    Vec2 dir = dn > kTiny ? diff / dn : Vec2{1.0, 0.0};
    if (o.distance < 0.0) dir = -dir;
    on_obstacle(dir, o.distance);
    const double closing = o.velocity.dot(dir);  // > 0: the obstacle moves toward the agent
    if (closing > 0.0 && o.distance < r.avoid) escape += dir * closing;
    if (r.safety) {
      double b = std::max(0.0, o.distance - r.contact_obst) * r.inv_dt;
      if (o.velocity.x != 0.0 || o.velocity.y != 0.0) b -= closing;  // (v - v_o) . n <= gap / dt
      if (b < r.vmax) constraints.push_back({-dir, b});
    }
  }
  return escape;
}

// Exact Euclidean nearest-feature transform of a W x H row-major raster: for every cell the index of
// the nearest cell with feature != 0 (-1 when there is none). Defined in shape_assembly_controller.cpp.
std::vector<int> nearestFeature(const std::vector<std::uint8_t>& feature, int W, int H);

// The guided law's sliding (guided_controller.cpp): unit `dir` with its component against `away`
// removed and renormalised; `dir` when it does not point against `away` or nothing is left of it.
Vec2 slideAlong(Vec2 dir, Vec2 away);

// A gain declaration: kReal with its default (as text), inclusive range [lo, hi] ((lo, hi] when
// lo_exclusive) and unit.
inline core::ParamSpec gain(std::string name, std::string default_value, double lo, double hi, std::string unit,
                            std::string description, bool lo_exclusive = false) {
  core::ParamSpec p;
  p.name = std::move(name);
  p.kind = core::ParamKind::kReal;
  p.default_value = std::move(default_value);
  p.min = lo;
  p.max = hi;
  p.description = std::move(description);
  p.unit = std::move(unit);
  p.min_exclusive = lo_exclusive;
  return p;
}

}  // namespace swarmform::formation::detail
