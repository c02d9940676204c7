#include "collision/box_cover.h"

#include <algorithm>
#include <cmath>

namespace swarmform::collision {

using core::Bounds;

BoxCover::BoxCover(const std::vector<Bounds>& boxes, std::size_t max_cells) {
  if (boxes.empty()) return;
  all_ = boxes.front();
  for (const Bounds& b : boxes) {
    all_.min_x = std::min(all_.min_x, b.min_x), all_.min_y = std::min(all_.min_y, b.min_y);
    all_.max_x = std::max(all_.max_x, b.max_x), all_.max_y = std::max(all_.max_y, b.max_y);
  }
  any_ = true;
  // Square cells, about 2 per box along each axis, the longer side capped by max_cells.
  const double w = all_.width(), h = all_.height(), longer = std::max(w, h);
  const double side_cap = std::floor(std::sqrt(static_cast<double>(std::max<std::size_t>(max_cells, 1))));
  const double want = std::clamp(2.0 * std::ceil(std::sqrt(static_cast<double>(boxes.size()))), 1.0, side_cap);
  inv_cell_ = longer > 0.0 ? want / longer : 0.0;
  if (!std::isfinite(inv_cell_) || inv_cell_ <= 0.0) {
    inv_cell_ = 0.0;  // one cell: every query touching the union is a "maybe"
    nx_ = ny_ = 1;
  } else {
    nx_ = std::clamp(static_cast<int>(std::ceil(w * inv_cell_)), 1, static_cast<int>(side_cap));
    ny_ = std::clamp(static_cast<int>(std::ceil(h * inv_cell_)), 1, static_cast<int>(side_cap));
  }
  const std::size_t stride = static_cast<std::size_t>(nx_) + 1;
  sum_.assign(stride * (static_cast<std::size_t>(ny_) + 1), 0);
  // Difference array over cells, then prefix sums twice: per-cell counts, then summed areas.
  std::vector<std::int64_t> diff(stride * (static_cast<std::size_t>(ny_) + 1), 0);
  for (const Bounds& b : boxes) {
    const int c0 = colOf(b.min_x), c1 = colOf(b.max_x), r0 = rowOf(b.min_y), r1 = rowOf(b.max_y);
    diff[static_cast<std::size_t>(r0) * stride + c0] += 1;
    diff[static_cast<std::size_t>(r0) * stride + c1 + 1] -= 1;
    diff[static_cast<std::size_t>(r1 + 1) * stride + c0] -= 1;
    diff[static_cast<std::size_t>(r1 + 1) * stride + c1 + 1] += 1;
  }
  for (int r = 0; r <= ny_; ++r)
    for (int c = 0; c <= nx_; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * stride + c;
      if (c > 0) diff[k] += diff[k - 1];
      if (r > 0) diff[k] += diff[k - stride];
      if (r > 0 && c > 0) diff[k] -= diff[k - stride - 1];
    }
  // sum_[(r + 1) stride + (c + 1)] = number of (box, cell) marks in cells [0, c] x [0, r].
  for (int r = 0; r < ny_; ++r)
    for (int c = 0; c < nx_; ++c) {
      const std::size_t k = static_cast<std::size_t>(r + 1) * stride + (c + 1);
      const std::uint32_t here = diff[static_cast<std::size_t>(r) * stride + c] > 0 ? 1u : 0u;
      sum_[k] = here + sum_[k - 1] + sum_[k - stride] - sum_[k - stride - 1];
    }
}

// Monotone in x, so a point inside a box lies in a cell between the box's first and last cells.
int BoxCover::colOf(double x) const {
  const double t = std::floor((x - all_.min_x) * inv_cell_);
  return !(t > 0.0) ? 0 : (t >= nx_ - 1 ? nx_ - 1 : static_cast<int>(t));
}
int BoxCover::rowOf(double y) const {
  const double t = std::floor((y - all_.min_y) * inv_cell_);
  return !(t > 0.0) ? 0 : (t >= ny_ - 1 ? ny_ - 1 : static_cast<int>(t));
}

bool BoxCover::mayOverlap(double x0, double y0, double x1, double y1) const {
  if (!any_) return false;
  if (!(x1 >= all_.min_x && x0 <= all_.max_x && y1 >= all_.min_y && y0 <= all_.max_y))
    return std::isnan(x0) || std::isnan(y0) || std::isnan(x1) || std::isnan(y1);
  // Clamped to the union, a shared point of the query and a box keeps its cell inside the range.
  const int c0 = colOf(std::max(x0, all_.min_x)), c1 = colOf(std::min(x1, all_.max_x));
  const int r0 = rowOf(std::max(y0, all_.min_y)), r1 = rowOf(std::min(y1, all_.max_y));
  const std::size_t stride = static_cast<std::size_t>(nx_) + 1;
  auto at = [&](int r, int c) { return sum_[static_cast<std::size_t>(r) * stride + c]; };
  return at(r1 + 1, c1 + 1) - at(r0, c1 + 1) - at(r1 + 1, c0) + at(r0, c0) > 0;
}

}  // namespace swarmform::collision
