// point, circle, box: the primitive obstacle geometries.
#include <yaml-cpp/yaml.h>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::Vec2;
using core::rotate;

void registerPointGeometry(GeometryRegistry& registry) {
  registry.add({"point", "a point obstacle (a disc of radius 0; agents keep their own radius from it)",
                "position: [x, y]", [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"position"});
                  Obstacle ob;
                  ob.circles.push_back({build::vec2(node, "position", src), 0.0});
                  out.push_back(std::move(ob));
                }});
}

void registerCircleGeometry(GeometryRegistry& registry) {
  registry.add({"circle", "a disc", "center: [x, y], radius: m (>= 0)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"center", "radius"});
                  const Vec2 c = build::vec2(node, "center", src);
                  const double r = build::number(node, "radius", src);
                  if (r < 0.0)
                    build::fail(node["radius"], src, "radius " + node["radius"].Scalar() + " is negative",
                                "a number >= 0");
                  Obstacle ob;
                  ob.circles.push_back({c, r});
                  out.push_back(std::move(ob));
                }});
}

void registerBoxGeometry(GeometryRegistry& registry) {
  registry.add({"box", "a rectangle, axis-aligned or rotated by angle about its centre",
                "center: [x, y], size: [w, h] (> 0), angle: rad (default 0)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"center", "size", "angle"});
                  const Vec2 c = build::vec2(node, "center", src);
                  const Vec2 s = build::vec2(node, "size", src);
                  if (!(s.x > 0.0) || !(s.y > 0.0))
                    build::fail(node["size"], src, "size has a side <= 0", "[w, h] with w, h > 0");
                  const double a = build::number(node, "angle", src, 0.0);
                  const Vec2 hx = rotate({0.5 * s.x, 0.0}, a), hy = rotate({0.0, 0.5 * s.y}, a);
                  Obstacle ob;
                  ob.convex_pieces.push_back({{c - hx - hy, c + hx - hy, c + hx + hy, c - hx + hy}});
                  ob.outline.push_back(ob.convex_pieces.back().vertices);
                  out.push_back(std::move(ob));
                }});
}

}  // namespace swarmform::collision
