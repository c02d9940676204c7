#pragma once
// Occupancy grids, the grid planners' worlds: OccupancyGrid (2D cells) and VoxelGrid (3D voxels),
// tied to their dimension by GridOf<D> / CellOf<D> so the search code is written once over D.
//
// The 2D grid: cell (cx, cy) Cell (cx, cy) covers
// [origin.x + cx*res, origin.x + (cx+1)*res) x [origin.y + cy*res, origin.y + (cy+1)*res);
// cy grows with y (row 0 is the bottom row, unlike an image).
#include <array>
#include <cstdint>
#include <string>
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
  static constexpr int kDim = 2;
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

struct VoxelCell {
  int x = 0;
  int y = 0;
  int z = 0;
  constexpr bool operator==(const VoxelCell&) const = default;
};

// A 3D occupancy grid. Voxel (x, y, z) covers [origin + (x, y, z) * res, origin + (x+1, y+1, z+1) * res);
// stored one byte per voxel, x fastest, then y, then z: index (z * height + y) * width + x, so a
// z = 0 slice is laid out as the 2D grid. A byte, not a bit, per voxel: the search's own arrays take
// 13 bytes per voxel (stamp, g, parent), so bit-packing would save 1 byte in 14 and cost a shift and
// mask on each of the 26 neighbour reads.
struct VoxelGrid {
  static constexpr int kDim = 3;
  int width = 0;   // x
  int height = 0;  // y
  int depth = 0;   // z
  double resolution = 1.0;               // voxel side, metres
  std::array<double, 3> origin{};        // world position of the low corner of voxel (0, 0, 0)
  std::vector<std::uint8_t> blocked;     // 1 = blocked

  std::size_t cellCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(depth);
  }
  bool inBounds(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < width && y < height && z < depth;
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(height) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  // Outside the grid counts as blocked.
  bool isBlocked(int x, int y, int z) const { return !inBounds(x, y, z) || blocked[index(x, y, z)] != 0; }
  std::array<double, 3> cellCenter(VoxelCell c) const {
    return {origin[0] + (c.x + 0.5) * resolution, origin[1] + (c.y + 0.5) * resolution,
            origin[2] + (c.z + 0.5) * resolution};
  }
};

template <int D>
struct GridTypes;
template <>
struct GridTypes<2> {
  using Grid = OccupancyGrid;
  using Cell = GridCell;
};
template <>
struct GridTypes<3> {
  using Grid = VoxelGrid;
  using Cell = VoxelCell;
};
template <int D>
using GridOf = typename GridTypes<D>::Grid;
template <int D>
using CellOf = typename GridTypes<D>::Cell;

// Memory a grid planner needs per cell: the grid's byte plus the search's stamp (1), g (8) and
// parent (4) arrays. A voxel grid whose planning would exceed kMaxGridPlanningBytes is refused
// before anything is allocated (~10^8 voxels, e.g. 896 x 390 x 255, fit: 1.25 GB).
inline constexpr std::uint64_t kGridPlanningBytesPerCell = 14;
inline constexpr std::uint64_t kMaxGridPlanningBytes = 2'000'000'000;

// Empty when a width x height x depth voxel grid can be planned on; otherwise why not, one line
// naming the size and the limit. Safe for any long long (no overflow).
std::string voxelGridSizeProblem(long long width, long long height, long long depth);

// An all-free voxel grid (resolution 1, origin 0); std::length_error with voxelGridSizeProblem's
// text, before allocating, when it is too large or not positive.
VoxelGrid makeVoxelGrid(int width, int height, int depth);

// Clearance inflation of a voxel grid, in metres: a voxel is blocked in the result when its cube
// comes closer than `clearance` to a blocked voxel's cube (per axis the gap is max(0, |d| - 1)
// voxels), the rule the 2D planner applies to a given grid. So every move between centres of two
// free voxels keeps `clearance` from the blocked ones. clearance <= 0: a copy.
VoxelGrid inflate(const VoxelGrid& grid, double clearance);

// Rasterises the world over `bounds` at `resolution`: a cell is blocked when some obstacle comes
// within `inflation` of any point of the cell's square (exact: the square is tested, not its centre).
// So any segment between centres of two adjacent free cells keeps `inflation` clearance.
OccupancyGrid rasterize(const ObstacleWorld& world, const core::Bounds& bounds, double resolution, double inflation);

}  // namespace swarmform::collision
