#include "planners/los_smoothing.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace swarmform::planners {

std::vector<std::size_t> smoothIndices(std::size_t count,
                                       const std::function<bool(std::size_t, std::size_t)>& visible) {
  std::vector<std::size_t> kept;
  if (count == 0) return kept;
  kept.push_back(0);
  std::size_t anchor = 0;
  while (anchor + 1 < count) {
    std::size_t best = anchor + 1;
    for (std::size_t j = anchor + 2; j < count; ++j) {
      if (!visible(anchor, j)) break;
      best = j;
    }
    kept.push_back(best);
    anchor = best;
  }
  return kept;
}

std::vector<Vec2> smoothPath(const std::vector<Vec2>& path, const std::function<bool(Vec2, Vec2)>& segment_free) {
  const auto kept =
      smoothIndices(path.size(), [&](std::size_t i, std::size_t j) { return segment_free(path[i], path[j]); });
  std::vector<Vec2> out;
  out.reserve(kept.size());
  for (std::size_t i : kept) out.push_back(path[i]);
  return out;
}

bool gridLineOfSight(const OccupancyGrid& grid, GridCell a, GridCell b, bool corner_cutting) {
  if (grid.isBlocked(a.x, a.y) || grid.isBlocked(b.x, b.y)) return false;
  const std::int64_t nx = std::llabs(static_cast<long long>(b.x) - a.x);
  const std::int64_t ny = std::llabs(static_cast<long long>(b.y) - a.y);
  const int sx = b.x > a.x ? 1 : -1;
  const int sy = b.y > a.y ? 1 : -1;
  int x = a.x;
  int y = a.y;
  // The segment between centres crosses vertical cell boundary ix at parameter (0.5 + ix) / nx and
  // horizontal boundary iy at (0.5 + iy) / ny; compare exactly in integers.
  std::int64_t ix = 0, iy = 0;
  while (ix < nx || iy < ny) {
    const std::int64_t decision = (1 + 2 * ix) * ny - (1 + 2 * iy) * nx;
    if (decision == 0) {  // through a lattice corner
      if (!corner_cutting && (grid.isBlocked(x + sx, y) || grid.isBlocked(x, y + sy))) return false;
      x += sx;
      y += sy;
      ++ix;
      ++iy;
    } else if (decision < 0) {
      x += sx;
      ++ix;
    } else {
      y += sy;
      ++iy;
    }
    if (grid.isBlocked(x, y)) return false;
  }
  return true;
}

std::vector<GridCell> collapseCollinear(const std::vector<GridCell>& cells) {
  if (cells.size() <= 2) return cells;
  std::vector<GridCell> out;
  out.push_back(cells.front());
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    const int dx0 = cells[i].x - cells[i - 1].x, dy0 = cells[i].y - cells[i - 1].y;
    const int dx1 = cells[i + 1].x - cells[i].x, dy1 = cells[i + 1].y - cells[i].y;
    if (dx0 != dx1 || dy0 != dy1) out.push_back(cells[i]);
  }
  out.push_back(cells.back());
  return out;
}

std::vector<GridCell> smoothCells(const OccupancyGrid& grid, const std::vector<GridCell>& cells, bool corner_cutting) {
  const std::vector<GridCell> turns = collapseCollinear(cells);
  const auto kept = smoothIndices(turns.size(), [&](std::size_t i, std::size_t j) {
    return gridLineOfSight(grid, turns[i], turns[j], corner_cutting);
  });
  std::vector<GridCell> out;
  out.reserve(kept.size());
  for (std::size_t i : kept) out.push_back(turns[i]);
  return out;
}

double cellPathLength(const std::vector<GridCell>& cells) {
  double length = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i)
    length +=
        std::hypot(static_cast<double>(cells[i].x - cells[i - 1].x), static_cast<double>(cells[i].y - cells[i - 1].y));
  return length;
}

}  // namespace swarmform::planners
