#pragma once
// A 2D occupancy grid: the grid A*'s world. Cell (cx, cy) covers
// [origin.x + cx*res, origin.x + (cx+1)*res) x [origin.y + cy*res, origin.y + (cy+1)*res);
// cy grows with y (row 0 is the bottom row, unlike an image).
#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace swarmform::collision {

class ObstacleWorld;

struct GridCell {
  int x = 0;
  int y = 0;
  constexpr bool operator==(const GridCell&) const = default;
};

struct OccupancyGrid {
  int width = 0;
  int height = 0;
  double resolution = 1.0;  // cell side, metres
  core::Vec2 origin;              // world position of the lower-left corner of cell (0, 0)
  std::vector<std::uint8_t> blocked;  // row-major, index y * width + x; 1 = blocked

  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  // Outside the grid counts as blocked.
  bool isBlocked(int x, int y) const { return !inBounds(x, y) || blocked[static_cast<std::size_t>(y) * width + x] != 0; }
  core::Vec2 cellCenter(GridCell c) const {
    return {origin.x + (c.x + 0.5) * resolution, origin.y + (c.y + 0.5) * resolution};
  }
  // The cell containing p (may be out of bounds; check inBounds).
  GridCell cellOf(core::Vec2 p) const;
};

// Rasterises the world over `bounds` at `resolution`: a cell is blocked when some obstacle comes
// within `inflation` of any point of the cell's square (exact: the square is tested, not its centre).
// So any segment between centres of two adjacent free cells keeps `inflation` clearance.
OccupancyGrid rasterize(const ObstacleWorld& world, const core::Bounds& bounds, double resolution, double inflation);

}  // namespace swarmform::collision
