#pragma once
// Shape discrete layers (paper §3.1, docs/controllers.md): the padded raster with gray values delta in [0,1]
// from eq. 1's iteration, the physical cell side l from eq. 3, and the cell lookup for a pose.
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/vec2.h"
#include "formation/shape_raster.h"

namespace swarmform::formation {

// Where the layer sits: centre c and heading theta (radians).
struct Pose {
  Vec2 center;
  double heading = 0.0;
};

// A pose with its heading's cosine and sine precomputed (hot loops look up many points per pose).
// cellOf(Pose) and cellOf(LayerFrame) give identical results.
struct LayerFrame {
  Vec2 center;
  double cos_h = 1.0;
  double sin_h = 0.0;
  LayerFrame() = default;
  explicit LayerFrame(const Pose& pose)
      : center(pose.center), cos_h(std::cos(pose.heading)), sin_h(std::sin(pose.heading)) {}
  // (x, y) = R(-theta)(p - c): world point -> layer frame.
  Vec2 toLocal(Vec2 p) const {
    const Vec2 d = p - center;
    return {cos_h * d.x + sin_h * d.y, -sin_h * d.x + cos_h * d.y};
  }
  // Rotates a layer-frame vector to the world frame (no translation).
  Vec2 rotateToWorld(Vec2 v) const { return {cos_h * v.x - sin_h * v.y, sin_h * v.x + cos_h * v.y}; }
  Vec2 toWorld(Vec2 local) const { return center + rotateToWorld(local); }
};

struct CellIndex {
  int col = 0;
  int row = 0;
  bool inside = false;  // 0 <= col < width and 0 <= row < height
};

// Eq. 3: l = (r_avoid / 2) * sqrt(pi * n_agents / black_cells).
double cellSideEq3(double r_avoid, std::size_t n_agents, std::size_t black_cells);

// Eq. 1 applied literally (K-1 sweeps of the 3x3 min mask), on a raster that is already padded.
// Returned row-major like the raster. Used to check the distance-transform form.
std::vector<float> grayIterationEq1(const ShapeRaster& raster, int K);

class ShapeLayers {
 public:
  ShapeLayers() = default;
  // Pads `raster` by K cells per side, computes delta = clip(d_inf / K, 0, 1) (equal to eq. 1), and
  // l from eq. 3. Throws core::InputError when the raster has no black cell.
  ShapeLayers(const ShapeRaster& raster, int K, std::size_t n_agents, double r_avoid);
  // Same layers with an explicit cell side l (metres) instead of eq. 3 (tests, fixed-scale shapes).
  static ShapeLayers withCellSide(const ShapeRaster& raster, int K, double cell_side);

  int width() const { return width_; }    // padded
  int height() const { return height_; }  // padded
  int levels() const { return K_; }
  double cellSide() const { return cell_side_; }
  std::size_t blackCount() const { return black_count_; }
  const ShapeRaster& padded() const { return padded_; }

  // delta of a cell; 1 outside the raster.
  float delta(int col, int row) const {
    if (col < 0 || row < 0 || col >= width_ || row >= height_) return 1.0f;
    return delta_[static_cast<std::size_t>(row) * width_ + col];
  }
  bool isBlack(int col, int row) const { return padded_.isBlack(col, row); }

  // docs/controllers.md: (x, y) = R(-theta)(p - c); col = round(x/l) + ceil(W/2) - 1,
  // row = H - ceil(H/2) - round(y/l), rounding half away from zero.
  CellIndex cellOf(const Pose& pose, Vec2 p) const;
  CellIndex cellOf(const LayerFrame& frame, Vec2 p) const { return cellOfLocal(frame.toLocal(p)); }
  // Cell of a point already in the layer frame (x right, y up, origin at the layer centre).
  // Inline: it runs several times per agent and step (controller, metrics).
  CellIndex cellOfLocal(Vec2 local) const {
    CellIndex out;
    const double qx = local.x / cell_side_, qy = local.y / cell_side_;
    constexpr double kLimit = 1e9;  // beyond this the point is far outside; avoid int overflow
    // (|q| >= 2e9 rounds to >= kLimit; the test is first so the integer conversion below is safe.)
    if (!(std::abs(qx) < 2 * kLimit) || !(std::abs(qy) < 2 * kLimit)) return {-1, -1, false};
    const double rx = roundHalfAway(qx), ry = roundHalfAway(qy);
    if (!(std::abs(rx) < kLimit) || !(std::abs(ry) < kLimit)) return {-1, -1, false};
    out.col = static_cast<int>(rx) + half_w_ - 1;
    out.row = height_ - half_h_ - static_cast<int>(ry);
    out.inside = out.col >= 0 && out.row >= 0 && out.col < width_ && out.row < height_;
    return out;
  }
  // std::round (half away from zero) for |x| < 2^62, without the library call: the truncation and
  // x - trunc(x) are exact, so the result is the same (up to the sign of a zero result).
  static double roundHalfAway(double x) {
    const double t = static_cast<double>(static_cast<long long>(x));
    const double f = x - t;
    return f >= 0.5 ? t + 1.0 : (f <= -0.5 ? t - 1.0 : t);
  }
  // Inverse of cellOf: the world position of a cell's centre.
  Vec2 cellCenter(const Pose& pose, int col, int row) const;
  Vec2 cellCenter(const LayerFrame& frame, int col, int row) const { return frame.toWorld(cellCenterLocal(col, row)); }
  // A cell centre in the layer frame: ((col - ceil(W/2) + 1) l, (H - ceil(H/2) - row) l).
  Vec2 cellCenterLocal(int col, int row) const {
    return {(col - half_w_ + 1) * cell_side_, (height_ - half_h_ - row) * cell_side_};
  }
  // delta at a world point (1 outside).
  float deltaAt(const Pose& pose, Vec2 p) const {
    const CellIndex c = cellOf(pose, p);
    return c.inside ? delta(c.col, c.row) : 1.0f;
  }
  // Physical extent of the padded layer: an upper bound of the distance from the layer centre to any
  // point of any cell, in metres (for culling): 0.5 l sqrt((W+1)^2 + (H+1)^2).
  double radius() const;
  // Row-major delta of the padded raster (size width() * height()).
  const std::vector<float>& deltas() const { return delta_; }

 private:
  void build(const ShapeRaster& raster, int K);
  int width_ = 0, height_ = 0, K_ = 30;
  int half_w_ = 0, half_h_ = 0;  // ceil(W/2), ceil(H/2)
  double cell_side_ = 1.0;
  std::size_t black_count_ = 0;
  ShapeRaster padded_;
  std::vector<float> delta_;
};

}  // namespace swarmform::formation
