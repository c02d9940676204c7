#include "collision/convex_hull3.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmform::collision {

using core::Vec3;

std::vector<std::array<std::uint32_t, 3>> convexHullTriangles(const std::vector<Vec3>& points) {
  const std::size_t n = points.size();
  if (n > kMaxHullPoints)
    throw std::invalid_argument("a convex polyhedron of " + std::to_string(n) + " vertices (at most " +
                                std::to_string(kMaxHullPoints) + ")");
  std::vector<std::array<std::uint32_t, 3>> faces;
  if (n < 4) return faces;
  double extent = 0.0;
  for (const Vec3& p : points) extent = std::max(extent, (p - points[0]).norm());
  if (!(extent > 0.0)) return faces;
  const double tol = 1e-9 * extent;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const Vec3 normal = (points[j] - points[i]).cross(points[k] - points[i]);
        const double len = normal.norm();
        if (!(len > tol * extent)) continue;  // a degenerate (collinear) triple
        const Vec3 unit = normal / len;
        bool above = false, below = false;
        for (std::uint32_t m = 0; m < n && !(above && below); ++m) {
          const double side = unit.dot(points[m] - points[i]);
          above = above || side > tol;
          below = below || side < -tol;
        }
        if (above && below) continue;
        if (!above && !below) return {};  // every point on one plane: no volume
        // Every other point below the plane: (i, j, k) faces outward; above: flip it.
        faces.push_back(above ? std::array<std::uint32_t, 3>{i, k, j} : std::array<std::uint32_t, 3>{i, j, k});
      }
  return faces;
}

}  // namespace swarmform::collision
