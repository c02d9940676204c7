#pragma once
// The triangles of the convex hull of a small point set (a convex polyhedron's faces, which FCL's
// Convex needs beside its vertices). Internal to collision/.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace swarmform::collision {

// At most this many points: the search tests every triple against every point (n^4 / 6).
inline constexpr std::size_t kMaxHullPoints = 128;

// Triangles (indices into `points`, outward by the right-hand rule) whose planes have every point on
// their inner side, within a tolerance scaled to the set's size; coplanar faces come as several
// triangles. Empty when the points span no volume. Throws std::invalid_argument past kMaxHullPoints.
std::vector<std::array<std::uint32_t, 3>> convexHullTriangles(const std::vector<core::Vec3>& points);

}  // namespace swarmform::collision
