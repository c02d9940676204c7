// polygon (convex, simple non-convex, with holes) and polyline (a thick wall).
#include <stdexcept>

#include "collision/builder_util.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::ParamKind;
using core::Vec2;

void registerPolygonGeometry(GeometryRegistry& registry) {
  registry.add({"polygon",
                "a simple polygon, convex or not, optionally with holes (split into convex pieces)",
                {build::key("vertices", ParamKind::kPoints, "", "m", "the outer ring, >= 3 vertices, any orientation"),
                 build::key("holes", ParamKind::kList, "[]", "m",
                            "[[[x, y], ...], ...]: rings of free space inside the outer ring (none by default)")},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  const std::vector<Vec2> outer = entry.points("vertices");
                  std::vector<std::vector<Vec2>> holes;
                  if (entry.has("holes")) holes = entry.pointLists("holes");
                  Obstacle ob;
                  try {
                    ob.convex_pieces = build::decomposePolygon(outer, holes);
                  } catch (const std::invalid_argument& e) {
                    entry.fail("vertices", e.what(), "a simple polygon with >= 3 vertices and non-zero area");
                  }
                  ob.outline.push_back(outer);
                  for (auto& hole : holes) ob.outline.push_back(std::move(hole));
                  out.push_back(std::move(ob));
                }});
}

void registerPolylineGeometry(GeometryRegistry& registry) {
  registry.add({"polyline",
                "a wall of a given thickness along a polyline (flat ends, round joints)",
                {build::key("points", ParamKind::kPoints, "", "m", "the wall's centre line, >= 2 distinct points"),
                 build::realKey("width", "", 0.0, build::kInf, "m", "wall thickness", /*lo_exclusive=*/true)},
                [](const EntryReader& entry, std::vector<Obstacle>& out) {
                  const std::vector<Vec2> pts = entry.points("points");
                  const double w = entry.number("width");
                  Obstacle ob;
                  try {
                    build::thickPolyline(pts, w, ob);
                  } catch (const std::invalid_argument& e) {
                    entry.fail("", e.what(), "points: >= 2 distinct [x, y], width > 0");
                  }
                  out.push_back(std::move(ob));
                }});
}

}  // namespace swarmform::collision
