// The built-in obstacle geometries. Adding one: write collision/geometry_<name>.cpp defining
// `void register<Name>Geometry(GeometryRegistry&)` and add X(<Name>) to the list below.
#include "collision/geometry_registry.h"

// clang-format off
#define SWARMFORM_BUILTIN_GEOMETRIES(X) \
  X(Point)                              \
  X(Circle)                             \
  X(Box)                                \
  X(Polygon)                            \
  X(Polyline)                           \
  X(Ellipse)                            \
  X(OccupancyImage)                     \
  X(RosMap)                             \
  X(Geojson)                            \
  X(MovingAiMap)                        \
  X(Solid)                              \
  X(Mesh)                               \
  X(Octomap)
// clang-format on

namespace swarmform::collision {

#define SWARMFORM_DECLARE(Name) void register##Name##Geometry(GeometryRegistry& registry);
SWARMFORM_BUILTIN_GEOMETRIES(SWARMFORM_DECLARE)
#undef SWARMFORM_DECLARE

void registerBuiltinGeometries(GeometryRegistry& registry) {
#define SWARMFORM_REGISTER(Name) register##Name##Geometry(registry);
  SWARMFORM_BUILTIN_GEOMETRIES(SWARMFORM_REGISTER)
#undef SWARMFORM_REGISTER
}

}  // namespace swarmform::collision
