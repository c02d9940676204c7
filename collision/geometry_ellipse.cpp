// ellipse: the worked example of adding a geometry (see docs/geometries.md). The ellipse is
// replaced by a circumscribed convex polygon, so the obstacle is never smaller than the ellipse; the
// vertex count makes the outward error at most 1% of the smaller radius.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::Vec2;
using core::rotate;

// Vertices of a convex polygon circumscribing the ellipse (semi-axes a, b, rotated by angle about c).
// The affine image of a regular n-gon circumscribing the unit circle: its distance outside the ellipse is
// at most max(a, b) * (1 / cos(pi / n) - 1), kept <= tolerance * min(a, b).
std::vector<Vec2> ellipsePolygon(Vec2 c, double a, double b, double angle, double tolerance) {
  const double ratio = tolerance * std::min(a, b) / std::max(a, b);
  int n = 16;
  while (n < 4096 && 1.0 / std::cos(std::numbers::pi / n) - 1.0 > ratio) n *= 2;
  const double k = 1.0 / std::cos(std::numbers::pi / n);
  std::vector<Vec2> v;
  v.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    v.push_back(c + rotate({a * k * std::cos(t), b * k * std::sin(t)}, angle));
  }
  return v;
}

void registerEllipseGeometry(GeometryRegistry& registry) {
  registry.add(
      {"ellipse",
       "an ellipse (a circumscribed polygon, outward error <= 1% of the smaller radius)",
       {build::key("center", core::ParamKind::kPoint, "", "m", "centre of the ellipse"),
        build::key("radii", core::ParamKind::kPoint, "", "m", "[a, b], both > 0: the semi-axes along x and y"),
        build::realKey("angle", "0", -build::kInf, build::kInf, "rad", "rotation about the centre, counter-clockwise")},
       [](const EntryReader& entry, std::vector<Obstacle>& out) {
         const Vec2 c = entry.point("center");
         const Vec2 r = entry.point("radii");
         if (!(r.x > 0.0) || !(r.y > 0.0)) entry.fail("radii", "a radius is <= 0", "radii: [a, b] with a, b > 0");
         const double angle = entry.number("angle", 0.0);
         Obstacle ob;
         ob.convex_pieces.push_back({ellipsePolygon(c, r.x, r.y, angle, 0.01)});
         ob.outline.push_back(ob.convex_pieces.back().vertices);
         out.push_back(std::move(ob));
       }});
}

}  // namespace swarmform::collision
