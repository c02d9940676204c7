#include "collision/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "collision/geometry2d.h"
#include "collision/world.h"

namespace swarmform::collision {

using core::Bounds;
using core::Vec2;

GridCell OccupancyGrid::cellOf(Vec2 p) const {
  if (std::isnan(p.x) || std::isnan(p.y)) return {-1, -1};  // out of bounds, hence blocked
  const double fx = std::floor((p.x - origin.x) / resolution);
  const double fy = std::floor((p.y - origin.y) / resolution);
  // Clamp before the cast so a far point cannot overflow int.
  constexpr double lim = static_cast<double>(std::numeric_limits<int>::max() / 2);
  return {static_cast<int>(std::clamp(fx, -lim, lim)), static_cast<int>(std::clamp(fy, -lim, lim))};
}

std::string voxelGridSizeProblem(long long width, long long height, long long depth) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height) + " x " + std::to_string(depth);
  if (width <= 0 || height <= 0 || depth <= 0) return "voxel grid of " + size + " voxels is empty";
  // In long double: the product of three long longs can overflow an integer, never this.
  const long double voxels = static_cast<long double>(width) * height * depth;
  const long double bytes = voxels * kGridPlanningBytesPerCell;
  if (bytes <= static_cast<long double>(kMaxGridPlanningBytes) && voxels < 4294967295.0L) return {};
  char text[160];
  std::snprintf(text, sizeof text, "voxel grid of %s = %.0Lf voxels needs %.2Lf GB to plan (limit %.2f GB)",
                size.c_str(), voxels, bytes / 1e9L, static_cast<double>(kMaxGridPlanningBytes) / 1e9);
  return text;
}

VoxelGrid makeVoxelGrid(int width, int height, int depth) {
  const std::string problem = voxelGridSizeProblem(width, height, depth);
  if (!problem.empty()) throw std::length_error(problem);
  VoxelGrid grid;
  grid.width = width;
  grid.height = height;
  grid.depth = depth;
  grid.blocked.assign(grid.cellCount(), 0);
  return grid;
}

VoxelGrid inflate(const VoxelGrid& grid, double clearance) {
  VoxelGrid out = grid;
  if (!(clearance > 0.0) || !(grid.resolution > 0.0)) return out;
  const double r = clearance / grid.resolution;
  if (!std::isfinite(r)) throw std::invalid_argument("inflate: clearance / resolution is not finite");
  const int reach = static_cast<int>(std::min(std::ceil(r) + 1.0, 1e6));
  struct Offset {
    int dx, dy, dz;
  };
  std::vector<Offset> offsets;
  for (int dz = -reach; dz <= reach; ++dz)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const double gx = std::max(0, std::abs(dx) - 1), gy = std::max(0, std::abs(dy) - 1),
                     gz = std::max(0, std::abs(dz) - 1);
        if (gx * gx + gy * gy + gz * gz < r * r && (dx != 0 || dy != 0 || dz != 0)) offsets.push_back({dx, dy, dz});
      }
  for (int z = 0; z < grid.depth; ++z)
    for (int y = 0; y < grid.height; ++y)
      for (int x = 0; x < grid.width; ++x) {
        if (grid.blocked[grid.index(x, y, z)] == 0) continue;
        for (const Offset& o : offsets)
          if (grid.inBounds(x + o.dx, y + o.dy, z + o.dz)) out.blocked[grid.index(x + o.dx, y + o.dy, z + o.dz)] = 1;
      }
  return out;
}

OccupancyGrid rasterize(const ObstacleWorld& world, const Bounds& bounds, double resolution, double inflation) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("rasterize: resolution must be a finite number > 0");
  if (!(inflation >= 0.0) || !std::isfinite(inflation))
    throw std::invalid_argument("rasterize: inflation must be a finite number >= 0");
  if (!(bounds.width() > 0.0) || !(bounds.height() > 0.0) || !std::isfinite(bounds.width()) ||
      !std::isfinite(bounds.height()))
    throw std::invalid_argument("rasterize: bounds must have a positive finite width and height");
  const double wc = std::ceil(bounds.width() / resolution - 1e-9);
  const double hc = std::ceil(bounds.height() / resolution - 1e-9);
  if (wc * hc > 1e9) throw std::invalid_argument("rasterize: grid would exceed 1e9 cells");
  OccupancyGrid grid;
  grid.width = std::max(1, static_cast<int>(wc));
  grid.height = std::max(1, static_cast<int>(hc));
  grid.resolution = resolution;
  grid.origin = {bounds.min_x, bounds.min_y};
  grid.blocked.assign(static_cast<std::size_t>(grid.width) * grid.height, 0);

  // Piece by piece over the cells its inflated box reaches: far cells are never looked at.
  // Slightly generous so rounding never skips a cell the exact test would block.
  const double half_diag = 0.5 * std::sqrt(2.0) * resolution * (1.0 + 1e-9);
  for (std::size_t index = 0; index < world.size(); ++index) {
    // The world as every query sees it now: absent and hidden obstacles leave no cell, a moving one
    // is rasterised where it is (issue 14).
    if (!world.present(index) || world.hidden(index)) continue;
    const bool moves = world.obstacles()[index].motion.moves();
    const Obstacle moved = moves ? world.currentShape(index) : Obstacle{};
    const Obstacle& ob = moves ? moved : world.obstacles()[index];
    auto visit = [&](const Bounds& box, auto&& centreSigned, auto&& squareTest) {
      // One extra cell each side: a cell that only touches the box's edge can still count (a point
      // obstacle on a grid line at zero inflation).
      auto lo = [&](double v, double o) {
        return static_cast<int>(std::clamp(std::floor((v - inflation - o) / resolution) - 1.0, -1.0, 1e9));
      };
      auto hi = [&](double v, double o) {
        return static_cast<int>(std::clamp(std::floor((v + inflation - o) / resolution) + 1.0, -1.0, 1e9));
      };
      const int cx0 = std::max(0, lo(box.min_x, grid.origin.x)), cy0 = std::max(0, lo(box.min_y, grid.origin.y));
      const int cx1 = std::min(grid.width - 1, hi(box.max_x, grid.origin.x));
      const int cy1 = std::min(grid.height - 1, hi(box.max_y, grid.origin.y));
      for (int y = cy0; y <= cy1; ++y) {
        for (int x = cx0; x <= cx1; ++x) {
          std::uint8_t& cell = grid.blocked[static_cast<std::size_t>(y) * grid.width + x];
          if (cell) continue;
          const double x0 = grid.origin.x + x * resolution, y0 = grid.origin.y + y * resolution;
          const double d = centreSigned(Vec2{x0 + 0.5 * resolution, y0 + 0.5 * resolution});
          if (d < inflation) {
            cell = 1;
          } else if (d <= inflation + half_diag) {
            cell = squareTest(x0, y0, x0 + resolution, y0 + resolution) ? 1 : 0;
          }
        }
      }
    };
    for (const Circle& c : ob.circles) {
      const Bounds box{c.center.x - c.radius, c.center.y - c.radius, c.center.x + c.radius, c.center.y + c.radius};
      visit(
          box, [&](Vec2 p) { return geom::pointSigned(p, c).distance; },
          [&](double x0, double y0, double x1, double y1) { return geom::squareWithin(x0, y0, x1, y1, c, inflation); });
    }
    for (const ConvexPolygon& poly : ob.convex_pieces) {
      Bounds box{poly.vertices[0].x, poly.vertices[0].y, poly.vertices[0].x, poly.vertices[0].y};
      for (const Vec2& v : poly.vertices) {
        box.min_x = std::min(box.min_x, v.x);
        box.min_y = std::min(box.min_y, v.y);
        box.max_x = std::max(box.max_x, v.x);
        box.max_y = std::max(box.max_y, v.y);
      }
      visit(
          box, [&](Vec2 p) { return geom::pointSigned(p, poly.vertices).distance; },
          [&](double x0, double y0, double x1, double y1) {
            return geom::squareWithin(x0, y0, x1, y1, poly.vertices, inflation);
          });
    }
  }
  return grid;
}

}  // namespace swarmform::collision
