// A shape-source plugin: `regular_polygon`, a filled regular polygon with `sides` corners on a square
// raster `cells` wide, rotated by `rotation`. A scenario selects it with
//   shape: {type: regular_polygon, sides: 6, cells: 60}
// The registry checks the parameters' ranges; the builder only draws.
#include <cmath>
#include <numbers>

#include "formation/shape_source.h"
#include "sim/plugin.h"

namespace {

namespace f = swarmform::formation;
using swarmform::core::ParamKind;

f::ShapeRaster regularPolygon(const f::ShapeParams& p) {
  const int sides = static_cast<int>(p.at("sides"));
  const int cells = static_cast<int>(p.at("cells"));
  const double rotation = p.at("rotation");
  f::ShapeRaster r;
  r.width = r.height = cells;
  r.black.assign(static_cast<std::size_t>(cells) * cells, 0);
  const double radius = 0.5 * cells;
  // A cell is black when its centre lies inside every edge's half-plane (the polygon is convex): the
  // apothem radius cos(pi / sides) bounds the projection on each edge's outward normal.
  const double apothem = radius * std::cos(std::numbers::pi / sides);
  for (int row = 0; row < cells; ++row)
    for (int col = 0; col < cells; ++col) {
      const double x = col + 0.5 - radius, y = radius - (row + 0.5);
      bool inside = true;
      for (int k = 0; k < sides && inside; ++k) {
        const double a = rotation + (2.0 * k + 1.0) * std::numbers::pi / sides;  // edge normal between corners
        inside = x * std::cos(a) + y * std::sin(a) <= apothem;
      }
      r.black[static_cast<std::size_t>(row) * cells + col] = inside ? 1 : 0;
    }
  return r;
}

}  // namespace

SWARMFORM_PLUGIN(registries) {
  registries.shapes.add({"regular_polygon",
                         "example plugin: a filled regular polygon",
                         {{"sides", ParamKind::kInt, "6", 3, 64, {}, "number of corners", ""},
                          {"cells", ParamKind::kInt, "60", 8, 1000, {}, "raster side in cells (finer = smoother edge)", ""},
                          {"rotation", ParamKind::kReal, "0", -7, 7, {}, "rotation of the first corner from +x", "rad"}},
                         &regularPolygon});
  return 0;
}
