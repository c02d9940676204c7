#include "sim/spatial_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace swarmform::sim {

namespace {

// Appends ids[k] for every k in [b, e) with (x_k - px)^2 + (y_k - py)^2 <= r2 (the same IEEE operations
// as (p_k - p).squaredNorm() <= r2, two candidates per SSE2 instruction); returns the new end.
// Branch-free: every candidate is stored, the end advances only on a hit (about half of them hit).
inline std::uint32_t* scanRange(const double* xs, const double* ys, const std::uint32_t* ids, std::uint32_t b,
                                std::uint32_t e, double px, double py, double r2, std::uint32_t* o) {
#ifdef __SSE2__
  const __m128d vx = _mm_set1_pd(px), vy = _mm_set1_pd(py), vr2 = _mm_set1_pd(r2);
  for (; b + 2 <= e; b += 2) {
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(xs + b), vx);
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(ys + b), vy);
    const __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
    const int m = _mm_movemask_pd(_mm_cmple_pd(d2, vr2));
    o[0] = ids[b];
    o += m & 1;
    o[0] = ids[b + 1];
    o += m >> 1;
  }
#endif
  for (; b < e; ++b) {
    const double dx = xs[b] - px, dy = ys[b] - py;
    o[0] = ids[b];
    o += static_cast<std::size_t>(dx * dx + dy * dy <= r2);
  }
  return o;
}

}  // namespace

void SpatialIndex::build(std::span<const Vec2> positions, double radius, formation::Neighbours& out) {
  const std::size_t n = positions.size();
  auto emptyLists = [&] {
    out.offset.assign(n + 1, 0);
    out.index.clear();
  };
  if (n == 0) return emptyLists();
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      emptyLists();
      throw std::invalid_argument("spatial index: agent " + std::to_string(i) + " has a non-finite position");
    }
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  if (!(radius > 0.0)) return emptyLists();
  const double r2 = radius * radius;

  // Cell side slightly above the radius: two agents within the radius then always land in adjacent
  // cells, even when the rounding of (x - min) / cell would put points exactly `radius` apart two
  // cells apart (the margin exceeds that rounding for any grid width below ~10^7 cells).
  // Grown when the bounding box would need too many cells.
  cell_ = radius * (1.0 + 0x1p-26);
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  const double ext_x = max_x - min_x, ext_y = max_y - min_y;
  const bool finite_extent = std::isfinite(ext_x) && std::isfinite(ext_y);
  double nx = 1.0, ny = 1.0;
  if (finite_extent) {
    nx = std::floor(ext_x / cell_) + 1.0;
    ny = std::floor(ext_y / cell_) + 1.0;
    if (nx * ny > max_cells) {
      cell_ *= std::sqrt(nx * ny / max_cells) * 1.0001;
      nx = std::floor(ext_x / cell_) + 1.0;
      ny = std::floor(ext_y / cell_) + 1.0;
      while (nx * ny > max_cells) {  // rounding guard
        cell_ *= 1.01;
        nx = std::floor(ext_x / cell_) + 1.0;
        ny = std::floor(ext_y / cell_) + 1.0;
      }
    }
  } else {
    cell_ = std::numeric_limits<double>::infinity();  // one cell holds everyone (still exact)
  }
  const auto w = static_cast<std::uint32_t>(nx);
  const auto h = static_cast<std::uint32_t>(ny);
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  const double inv = 1.0 / cell_;

  // Counting sort of the agents into cells; their positions are copied in that order so the 3 x 3
  // scans read contiguous memory (a row of 3 cells is one contiguous range).
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t c = 0;
    if (finite_extent) {
      auto cx = static_cast<std::uint32_t>((positions[i].x - min_x) * inv);
      auto cy = static_cast<std::uint32_t>((positions[i].y - min_y) * inv);
      cx = std::min(cx, w - 1);
      cy = std::min(cy, h - 1);
      c = cy * w + cx;
    }
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  // Fill using cell_start_ as the running cursor (restored below).
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = cell_start_[cell_of_[i]]++;
    sorted_[k] = static_cast<std::uint32_t>(i);
    sorted_x_[k] = positions[i].x;
    sorted_y_[k] = positions[i].y;
  }
  for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;

  // Pass 1, cell by cell: each agent's neighbours in scan order (not sorted); degrees in offset[i + 1].
  out.offset.resize(n + 1);
  found_at_.resize(n);
  if (found_.size() < 16 * n) found_.resize(16 * n);
  std::size_t used = 0;
  const std::uint32_t* const ids = sorted_.data();
  const double* const xs = sorted_x_.data();
  const double* const ys = sorted_y_.data();
  for (std::uint32_t cy = 0; cy < h; ++cy) {
    const std::uint32_t y0 = cy > 0 ? cy - 1 : 0, y1 = std::min(cy + 1, h - 1);
    for (std::uint32_t cx = 0; cx < w; ++cx) {
      const std::uint32_t c = cy * w + cx;
      const std::uint32_t s0 = cell_start_[c], s1 = cell_start_[c + 1];
      if (s0 == s1) continue;
      const std::uint32_t x0 = cx > 0 ? cx - 1 : 0, x1 = std::min(cx + 1, w - 1);
      // The block's three rows of three cells: each one contiguous range of the sorted order.
      std::uint32_t rb[3], re[3];
      int rows = 0, mid = 0;
      std::size_t cand = 0;
      for (std::uint32_t y = y0; y <= y1; ++y, ++rows) {
        if (y == cy) mid = rows;
        rb[rows] = cell_start_[y * w + x0];
        re[rows] = cell_start_[y * w + x1 + 1];
        cand += re[rows] - rb[rows];
      }
      for (std::uint32_t s = s0; s < s1; ++s) {
        if (found_.size() < used + cand) found_.resize(std::max(2 * found_.size(), used + cand));
        std::uint32_t* const o0 = found_.data() + used;
        std::uint32_t* o = o0;
        const double px = xs[s], py = ys[s];
        for (int r = 0; r < rows; ++r) {
          if (r == mid) {  // skip the agent itself (slot s)
            o = scanRange(xs, ys, ids, rb[r], s, px, py, r2, o);
            o = scanRange(xs, ys, ids, s + 1, re[r], px, py, r2, o);
          } else {
            o = scanRange(xs, ys, ids, rb[r], re[r], px, py, r2, o);
          }
        }
        const std::uint32_t id = ids[s];
        const auto deg = static_cast<std::uint32_t>(o - o0);
        found_at_[id] = static_cast<std::uint32_t>(used);
        out.offset[id + 1] = deg;
        used += deg;
      }
    }
  }

  // Pass 2: the relation is symmetric (same cell blocks, and (a - b)^2 == (b - a)^2 exactly), so
  // writing b into the list of each agent b found, for b in ascending order, gives every list
  // exactly its members, in ascending order, without a sort.
  out.offset[0] = 0;
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  out.index.resize(out.offset[n]);
  cursor_.assign(out.offset.begin(), out.offset.end() - 1);
  std::uint32_t* const index = out.index.data();
  std::uint32_t* const cursor = cursor_.data();
  for (std::size_t b = 0; b < n; ++b) {
    const std::uint32_t* f = found_.data() + found_at_[b];
    const std::uint32_t* const f1 = f + (out.offset[b + 1] - out.offset[b]);
    for (; f < f1; ++f) index[cursor[*f]++] = static_cast<std::uint32_t>(b);
  }
}

}  // namespace swarmform::sim
