#include "sim/spatial_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarmform::sim {

void SpatialIndex::build(std::span<const Vec2> positions, double radius, formation::Neighbours& out) {
  const std::size_t n = positions.size();
  out.offset.assign(n + 1, 0);
  out.index.clear();
  if (n == 0) return;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("spatial index: agent " + std::to_string(i) + " has a non-finite position");
    }
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  if (!(radius > 0.0)) return;
  const double r2 = radius * radius;

  // Cell side >= radius, grown when the bounding box would need too many cells.
  cell_ = radius;
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  double nx = std::floor((max_x - min_x) / cell_) + 1.0;
  double ny = std::floor((max_y - min_y) / cell_) + 1.0;
  if (nx * ny > max_cells) {
    cell_ *= std::sqrt(nx * ny / max_cells) * 1.0001;
    nx = std::floor((max_x - min_x) / cell_) + 1.0;
    ny = std::floor((max_y - min_y) / cell_) + 1.0;
    while (nx * ny > max_cells) {  // rounding guard
      cell_ *= 1.01;
      nx = std::floor((max_x - min_x) / cell_) + 1.0;
      ny = std::floor((max_y - min_y) / cell_) + 1.0;
    }
  }
  const auto w = static_cast<std::uint32_t>(nx);
  const auto h = static_cast<std::uint32_t>(ny);
  const std::size_t cells = static_cast<std::size_t>(w) * h;
  const double inv = 1.0 / cell_;

  // Counting sort of the agents into cells (stable, so each cell lists agents in ascending order).
  cell_of_.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    auto cx = static_cast<std::uint32_t>((positions[i].x - min_x) * inv);
    auto cy = static_cast<std::uint32_t>((positions[i].y - min_y) * inv);
    cx = std::min(cx, w - 1);
    cy = std::min(cy, h - 1);
    const std::uint32_t c = cy * w + cx;
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  // Fill using offset as the running cursor (restored below).
  for (std::size_t i = 0; i < n; ++i) sorted_[cell_start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;

  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = positions[i];
    const std::uint32_t c = cell_of_[i];
    const std::uint32_t cx = c % w, cy = c / w;
    const std::uint32_t x0 = cx > 0 ? cx - 1 : 0, x1 = std::min(cx + 1, w - 1);
    const std::uint32_t y0 = cy > 0 ? cy - 1 : 0, y1 = std::min(cy + 1, h - 1);
    const std::size_t begin = out.index.size();
    for (std::uint32_t y = y0; y <= y1; ++y) {
      for (std::uint32_t x = x0; x <= x1; ++x) {
        const std::uint32_t cc = y * w + x;
        for (std::uint32_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
          const std::uint32_t j = sorted_[k];
          if (j == i) continue;
          if ((positions[j] - p).squaredNorm() <= r2) out.index.push_back(j);
        }
      }
    }
    std::sort(out.index.begin() + static_cast<std::ptrdiff_t>(begin), out.index.end());
    out.offset[i + 1] = static_cast<std::uint32_t>(out.index.size());
  }
}

}  // namespace swarmform::sim
