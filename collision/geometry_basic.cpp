// point, circle, box: the primitive obstacle geometries.
#include "collision/builder_util.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::ParamKind;
using core::rotate;
using core::Vec2;

void registerPointGeometry(GeometryRegistry& registry) {
  registry.add({"point",
                "a point obstacle (a disc of radius 0; agents keep their own radius from it)",
                {build::key("position", ParamKind::kPoint, "", "m", "where the point is")},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  Obstacle ob;
                  ob.circles.push_back({entry.point("position"), 0.0});
                  out.push_back(std::move(ob));
                }});
}

void registerCircleGeometry(GeometryRegistry& registry) {
  registry.add({"circle",
                "a disc",
                {build::key("center", ParamKind::kPoint, "", "m", "centre of the disc"),
                 build::realKey("radius", "", 0.0, build::kInf, "m", "radius of the disc")},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  const Vec2 c = entry.point("center");
                  const double r = entry.number("radius");  // >= 0: checked by the registry
                  Obstacle ob;
                  ob.circles.push_back({c, r});
                  out.push_back(std::move(ob));
                }});
}

void registerBoxGeometry(GeometryRegistry& registry) {
  registry.add(
      {"box",
       "a rectangle, axis-aligned or rotated by angle about its centre",
       {build::key("center", ParamKind::kPoint, "", "m", "centre of the rectangle"),
        build::key("size", ParamKind::kPoint, "", "m", "[w, h], both > 0: side lengths before the rotation"),
        build::realKey("angle", "0", -build::kInf, build::kInf, "rad", "rotation about the centre, counter-clockwise")},
       [](const EntryReader& entry, std::vector<Obstacle>& out) {
         const Vec2 c = entry.point("center");
         const Vec2 s = entry.point("size");
         if (!(s.x > 0.0) || !(s.y > 0.0)) entry.fail("size", "size has a side <= 0", "[w, h] with w, h > 0");
         const double a = entry.number("angle", 0.0);
         const Vec2 hx = rotate({0.5 * s.x, 0.0}, a), hy = rotate({0.0, 0.5 * s.y}, a);
         Obstacle ob;
         ob.convex_pieces.push_back({{c - hx - hy, c + hx - hy, c + hx + hy, c - hx + hy}});
         ob.outline.push_back(ob.convex_pieces.back().vertices);
         out.push_back(std::move(ob));
       }});
}

}  // namespace swarmform::collision
