#pragma once
// An obstacle as the world sees it: a union of convex pieces (circles and convex polygons).
// Every geometry type (box, non-convex polygon, polygon with holes, thick polyline, occupancy image,
// ...) is built into this form by its builder (see geometry_registry.h); the world extrudes each
// piece into a tall FCL prism/cylinder.
#include <string>
#include <vector>

#include "collision/motion.h"
#include "collision/solid.h"
#include "core/vec2.h"

namespace swarmform::collision {

// A disc; radius 0 is a point obstacle.
struct Circle {
  core::Vec2 center;
  double radius = 0.0;
};

// Vertices counter-clockwise, convex, at least 3, no repeated vertex.
struct ConvexPolygon {
  std::vector<core::Vec2> vertices;
};

struct Obstacle {
  std::string type;  // registry type name that built it, e.g. "circle", "polygon", "geojson"
  std::string name;  // label for figures and error messages (scenario key path, GeoJSON feature id)
  std::vector<Circle> circles;
  std::vector<ConvexPolygon> convex_pieces;
  // Rings for drawing: outer boundary rings and hole rings (holes counter-clockwise or not, it is only
  // for the figures). Circles are drawn from `circles`.
  std::vector<std::vector<core::Vec2>> outline;
  // How it moves (issue 14); a default Motion: it stays where it is, always present.
  Motion motion;
  // false: hidden from the global planner until an agent senses it (scenario key `known`).
  bool known = true;
  // 3D scenarios (docs/3d.md): a 3D geometry's pieces, and the heights [z_min, z_max] between which
  // the 2D pieces above (circles, convex_pieces) are extruded. Both unused in 2D.
  std::vector<Solid> solids;
  double z_min = 0.0;
  double z_max = 0.0;
};

}  // namespace swarmform::collision
