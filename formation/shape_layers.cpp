// Shape discrete layers: eq. 1 gray band (as a chessboard distance transform), eq. 3 cell side,
// and the cell lookup of docs/controllers.md.
#include "formation/shape_layers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/error.h"

namespace swarmform::formation {

double cellSideEq3(double r_avoid, std::size_t n_agents, std::size_t black_cells) {
  if (black_cells == 0) throw std::invalid_argument("cellSideEq3: the shape has no black cell");
  if (n_agents == 0) throw std::invalid_argument("cellSideEq3: n_agents must be >= 1");
  if (!(r_avoid > 0.0) || !std::isfinite(r_avoid)) throw std::invalid_argument("cellSideEq3: r_avoid must be > 0");
  return 0.5 * r_avoid * std::sqrt(std::numbers::pi * static_cast<double>(n_agents) / static_cast<double>(black_cells));
}

std::vector<float> grayIterationEq1(const ShapeRaster& raster, int K) {
  if (K < 1) throw std::invalid_argument("grayIterationEq1: K must be >= 1");
  const int W = raster.width, H = raster.height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  if (raster.black.size() != n) throw std::invalid_argument("grayIterationEq1: raster size mismatch");
  // delta^1: 0 on black cells, 1 elsewhere. Then k = 1..K-1 sweeps (K-1 of them) of
  // delta^k_q = clip(min_{q' in 3x3 mask} (delta^{k-1}_{q'} + 1/K), 0, 1) for cells with delta^1 != 0.
  std::vector<float> cur(n), next(n);
  for (std::size_t i = 0; i < n; ++i) cur[i] = raster.black[i] ? 0.0f : 1.0f;
  const float step = 1.0f / static_cast<float>(K);
  for (int k = 1; k <= K - 1; ++k) {
    for (int r = 0; r < H; ++r) {
      for (int c = 0; c < W; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * W + c;
        if (raster.black[i]) {
          next[i] = 0.0f;
          continue;
        }
        float m = std::numeric_limits<float>::infinity();
        for (int dr = -1; dr <= 1; ++dr) {
          const int rr = r + dr;
          if (rr < 0 || rr >= H) continue;  // the mask is clipped to the raster
          for (int dc = -1; dc <= 1; ++dc) {
            const int cc = c + dc;
            if (cc < 0 || cc >= W) continue;
            m = std::min(m, cur[static_cast<std::size_t>(rr) * W + cc] + step);
          }
        }
        next[i] = std::clamp(m, 0.0f, 1.0f);
      }
    }
    cur.swap(next);
  }
  return cur;
}

void ShapeLayers::build(const ShapeRaster& raster, int K) {
  if (K < 1) throw std::invalid_argument("ShapeLayers: K must be >= 1 (got " + std::to_string(K) + ")");
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.black.size() != static_cast<std::size_t>(raster.width) * raster.height)
    throw core::InputError("<shape>", 0, "empty or inconsistent shape raster");
  black_count_ = raster.blackCount();
  if (black_count_ == 0)
    throw core::InputError("<shape>", 0, "shape has no black pixels", "at least one black cell");
  const long long W = raster.width + 2LL * K, H = raster.height + 2LL * K;
  if (W > 100000 || H > 100000 || W * H > 400000000LL)
    throw core::InputError("<shape>", 0, "padded shape raster too large", "a smaller raster or K");
  K_ = K;
  width_ = static_cast<int>(W);
  height_ = static_cast<int>(H);
  half_w_ = (width_ + 1) / 2;
  half_h_ = (height_ + 1) / 2;

  padded_.width = width_;
  padded_.height = height_;
  padded_.black.assign(static_cast<std::size_t>(W * H), 0);
  for (int r = 0; r < raster.height; ++r)
    for (int c = 0; c < raster.width; ++c)
      padded_.black[static_cast<std::size_t>(r + K) * width_ + (c + K)] =
          raster.black[static_cast<std::size_t>(r) * raster.width + c];

  // Two-pass chessboard distance transform (exact for the 8-neighbour unit metric), capped at K:
  // delta = min(d, K) / K equals eq. 1 after K-1 sweeps (cells beyond K-1 steps stay at 1).
  const int cap = K;
  std::vector<int> d(static_cast<std::size_t>(W * H));
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = padded_.black[i] ? 0 : cap;
  auto at = [&](int c, int r) -> int& { return d[static_cast<std::size_t>(r) * width_ + c]; };
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) {
      int& v = at(c, r);
      if (v == 0) continue;
      if (c > 0) v = std::min(v, at(c - 1, r) + 1);
      if (r > 0) {
        v = std::min(v, at(c, r - 1) + 1);
        if (c > 0) v = std::min(v, at(c - 1, r - 1) + 1);
        if (c + 1 < width_) v = std::min(v, at(c + 1, r - 1) + 1);
      }
    }
  for (int r = height_ - 1; r >= 0; --r)
    for (int c = width_ - 1; c >= 0; --c) {
      int& v = at(c, r);
      if (v == 0) continue;
      if (c + 1 < width_) v = std::min(v, at(c + 1, r) + 1);
      if (r + 1 < height_) {
        v = std::min(v, at(c, r + 1) + 1);
        if (c + 1 < width_) v = std::min(v, at(c + 1, r + 1) + 1);
        if (c > 0) v = std::min(v, at(c - 1, r + 1) + 1);
      }
    }
  delta_.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    delta_[i] = static_cast<float>(static_cast<double>(std::min(d[i], cap)) / static_cast<double>(K));
}

ShapeLayers::ShapeLayers(const ShapeRaster& raster, int K, std::size_t n_agents, double r_avoid) {
  build(raster, K);
  cell_side_ = cellSideEq3(r_avoid, n_agents, black_count_);
}

ShapeLayers ShapeLayers::withCellSide(const ShapeRaster& raster, int K, double cell_side) {
  if (!(cell_side > 0.0) || !std::isfinite(cell_side))
    throw std::invalid_argument("ShapeLayers::withCellSide: cell side must be finite and > 0");
  ShapeLayers s;
  s.build(raster, K);
  s.cell_side_ = cell_side;
  return s;
}

CellIndex ShapeLayers::cellOf(const Pose& pose, Vec2 p) const { return cellOf(LayerFrame(pose), p); }

Vec2 ShapeLayers::cellCenter(const Pose& pose, int col, int row) const {
  return cellCenter(LayerFrame(pose), col, row);
}

double ShapeLayers::radius() const {
  return 0.5 * cell_side_ * std::hypot(static_cast<double>(width_ + 1), static_cast<double>(height_ + 1));
}

}  // namespace swarmform::formation
