// polygon (convex, simple non-convex, with holes) and polyline (a thick wall).
#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::Vec2;

void registerPolygonGeometry(GeometryRegistry& registry) {
  registry.add({"polygon", "a simple polygon, convex or not, optionally with holes (split into convex pieces)",
                "vertices: [[x, y], ...] (>= 3), holes: [[[x, y], ...], ...] (optional)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"vertices", "holes"});
                  if (!build::has(node, "vertices"))
                    build::fail(node, src, "missing key 'vertices'", "vertices: [[x, y], ...]");
                  const std::vector<Vec2> outer = build::points(node["vertices"], "'vertices'", src);
                  std::vector<std::vector<Vec2>> holes;
                  if (build::has(node, "holes")) {
                    const YAML::Node h = node["holes"];
                    if (!h.IsSequence()) build::fail(h, src, "'holes' is not a list", "holes: [[[x, y], ...], ...]");
                    for (std::size_t i = 0; i < h.size(); ++i)
                      holes.push_back(build::points(h[i], "holes[" + std::to_string(i) + "]", src));
                  }
                  Obstacle ob;
                  try {
                    ob.convex_pieces = build::decomposePolygon(outer, holes);
                  } catch (const std::invalid_argument& e) {
                    build::fail(node["vertices"], src, e.what(),
                                "a simple polygon with >= 3 vertices and non-zero area");
                  }
                  ob.outline.push_back(outer);
                  for (auto& hole : holes) ob.outline.push_back(std::move(hole));
                  out.push_back(std::move(ob));
                }});
}

void registerPolylineGeometry(GeometryRegistry& registry) {
  registry.add({"polyline", "a wall of a given thickness along a polyline (flat ends, round joints)",
                "points: [[x, y], ...] (>= 2), width: m (> 0)",
                [](const YAML::Node& node, const GeometrySource& src, std::vector<Obstacle>& out) {
                  build::checkKeys(node, src, {"points", "width"});
                  if (!build::has(node, "points"))
                    build::fail(node, src, "missing key 'points'", "points: [[x, y], ...]");
                  const std::vector<Vec2> pts = build::points(node["points"], "'points'", src);
                  const double w = build::number(node, "width", src);
                  Obstacle ob;
                  try {
                    build::thickPolyline(pts, w, ob);
                  } catch (const std::invalid_argument& e) {
                    build::fail(node, src, e.what(), "points: >= 2 distinct [x, y], width > 0");
                  }
                  out.push_back(std::move(ob));
                }});
}

}  // namespace swarmform::collision
