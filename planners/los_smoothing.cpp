#include "planners/los_smoothing.h"

#include <array>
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

namespace {

// The traversal over D axes: the segment between centres crosses boundary i of axis k at the
// parameter (1 + 2 i) / (2 n_k); the next crossing is the smallest, found exactly by comparing
// (1 + 2 i_a) n_b with (1 + 2 i_b) n_a. All axes crossing at that parameter step together.
template <int D, class Blocked>
bool lineOfSight(const std::array<int, D>& a, const std::array<int, D>& b, bool corner_cutting, Blocked&& blocked) {
  if (blocked(a) || blocked(b)) return false;
  std::array<std::int64_t, D> n{}, i{};
  std::array<int, D> step{};
  for (int k = 0; k < D; ++k) {
    n[k] = std::llabs(static_cast<long long>(b[k]) - a[k]);
    step[k] = b[k] > a[k] ? 1 : -1;
  }
  std::array<int, D> at = a;
  for (;;) {
    int first = -1;
    for (int k = 0; k < D; ++k)
      if (i[k] < n[k] && (first < 0 || (1 + 2 * i[k]) * n[first] < (1 + 2 * i[first]) * n[k])) first = k;
    if (first < 0) return true;
    unsigned moving = 0;  // the axes crossing at the same parameter as `first`
    for (int k = 0; k < D; ++k)
      if (i[k] < n[k] && (1 + 2 * i[k]) * n[first] == (1 + 2 * i[first]) * n[k]) moving |= 1u << k;
    if (!corner_cutting && (moving & (moving - 1)) != 0) {
      // Along an edge or through a corner: every voxel of the box between here and the next voxel.
      for (unsigned sub = (moving - 1) & moving; sub != 0; sub = (sub - 1) & moving) {
        std::array<int, D> c = at;
        for (int k = 0; k < D; ++k)
          if ((sub >> k) & 1u) c[k] += step[k];
        if (blocked(c)) return false;
      }
    }
    for (int k = 0; k < D; ++k)
      if ((moving >> k) & 1u) {
        at[k] += step[k];
        ++i[k];
      }
    if (blocked(at)) return false;
  }
}

}  // namespace

bool voxelLineOfSight(const collision::VoxelGrid& grid, collision::VoxelCell a, collision::VoxelCell b,
                      bool corner_cutting) {
  return lineOfSight<3>({a.x, a.y, a.z}, {b.x, b.y, b.z}, corner_cutting,
                        [&grid](const std::array<int, 3>& c) { return grid.isBlocked(c[0], c[1], c[2]); });
}

std::vector<collision::VoxelCell> smoothVoxels(const collision::VoxelGrid& grid,
                                               const std::vector<collision::VoxelCell>& cells, bool corner_cutting) {
  std::vector<collision::VoxelCell> turns;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k > 0 && k + 1 < cells.size()) {
      const collision::VoxelCell &p = cells[k - 1], &c = cells[k], &q = cells[k + 1];
      if (c.x - p.x == q.x - c.x && c.y - p.y == q.y - c.y && c.z - p.z == q.z - c.z) continue;  // straight on
    }
    turns.push_back(cells[k]);
  }
  const auto kept = smoothIndices(turns.size(), [&](std::size_t i, std::size_t j) {
    return voxelLineOfSight(grid, turns[i], turns[j], corner_cutting);
  });
  std::vector<collision::VoxelCell> out;
  out.reserve(kept.size());
  for (std::size_t k : kept) out.push_back(turns[k]);
  return out;
}

double voxelPathLength(const std::vector<collision::VoxelCell>& cells) {
  double length = 0.0;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    const double dx = cells[k].x - cells[k - 1].x, dy = cells[k].y - cells[k - 1].y, dz = cells[k].z - cells[k - 1].z;
    length += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return length;
}

// The 2D traversal through the same template, for the test that it agrees with gridLineOfSight.
bool gridLineOfSightGeneric(const OccupancyGrid& grid, GridCell a, GridCell b, bool corner_cutting) {
  return lineOfSight<2>({a.x, a.y}, {b.x, b.y}, corner_cutting,
                        [&grid](const std::array<int, 2>& c) { return grid.isBlocked(c[0], c[1]); });
}

}  // namespace swarmform::planners
