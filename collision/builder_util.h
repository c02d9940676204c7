#pragma once
// Helpers shared by the geometry builders (internal to collision/): reading YAML keys with
// "file:line" errors, resolving paths, splitting polygons into convex pieces, merging occupied
// raster cells into rectangles, reading occupancy images.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "core/image_decode.h"
#include "collision/obstacle.h"
#include "core/vec2.h"

namespace YAML {
class Node;
}

namespace swarmform::collision::build {

// While alive, errors thrown through fail() name this obstacle type ("obstacles[3] (circle): ...").
// buildObstacles sets it around each builder call.
class TypeScope {
 public:
  explicit TypeScope(const std::string& type);
  ~TypeScope();
  TypeScope(const TypeScope&) = delete;
  TypeScope& operator=(const TypeScope&) = delete;

 private:
  std::string previous_;
};

// Throws InputError(source.file, line of `at`, "<source.name> (<type>): problem", expected).
[[noreturn]] void fail(const YAML::Node& at, const GeometrySource& source, const std::string& problem,
                       const std::string& expected = "");
// 1-based line of a node (0 when it has none).
int lineOf(const YAML::Node& node);
// Rejects keys other than `allowed` (plus type, name, label).
void checkKeys(const YAML::Node& node, const GeometrySource& source, std::initializer_list<const char*> allowed);
// Whether the mapping has `key`.
bool has(const YAML::Node& node, const char* key);
// Required / optional finite numbers.
double number(const YAML::Node& node, const char* key, const GeometrySource& source);
double number(const YAML::Node& node, const char* key, const GeometrySource& source, double fallback);
// A scalar node that must hold a finite number; `what` names it in the error.
double numberValue(const YAML::Node& value, const std::string& what, const GeometrySource& source);
bool boolean(const YAML::Node& node, const char* key, const GeometrySource& source, bool fallback);
std::string string(const YAML::Node& node, const char* key, const GeometrySource& source);
// [x, y] at node[key].
core::Vec2 vec2(const YAML::Node& node, const char* key, const GeometrySource& source);
// A [x, y] sequence node.
core::Vec2 vec2(const YAML::Node& value, const std::string& what, const GeometrySource& source);
// [[x, y], ...] at a node.
std::vector<core::Vec2> points(const YAML::Node& value, const std::string& what, const GeometrySource& source);
// Relative paths resolve against source.base_dir.
std::string resolve(const GeometrySource& source, const std::string& path);

// A polygon (outer ring + holes, any orientation) as convex pieces whose union is the polygon.
// Throws std::invalid_argument naming the problem (fewer than 3 vertices, NaN, zero area, a
// self-intersecting ring, a hole crossing the boundary or outside it).
std::vector<ConvexPolygon> decomposePolygon(const std::vector<core::Vec2>& outer,
                                            const std::vector<std::vector<core::Vec2>>& holes);
// Validates rings as decomposePolygon does, without decomposing.
void validatePolygon(const std::vector<core::Vec2>& outer, const std::vector<std::vector<core::Vec2>>& holes);

// Pieces of a wall of thickness `width` along `pts` (>= 2 points): a rotated box per segment and a disc
// at each interior joint. Throws std::invalid_argument.
void thickPolyline(const std::vector<core::Vec2>& pts, double width, Obstacle& out);

// A rectangle of raster cells [col0, col1) x [row0, row1) (row 0 = top row of the raster).
struct CellRect {
  int col0, row0, col1, row1;
};
// Greedy maximal rectangles covering exactly the occupied cells (row-major, row 0 on top).
std::vector<CellRect> mergeCells(const std::vector<std::uint8_t>& occupied, int width, int height);
// Connected components (8-neighbour) of the occupied cells: one obstacle per component, one
// rectangle piece per merged rectangle. `cellCorner(col, row)` maps the lower-left corner of a cell...
// Cell (col,row) covers local [col*res, (col+1)*res] x [(height-1-row)*res, (height-row)*res], rotated
// by yaw about the origin and shifted by origin.
void rasterObstacles(const std::vector<std::uint8_t>& occupied, int width, int height, double resolution, core::Vec2 origin,
                     double yaw, const std::string& type, const std::string& name, std::vector<Obstacle>& out);

// Occupancy images (collision/image_decode.h does the decoding).
using core::GrayImage;
using core::kMaxImageSide;
using core::pngTooSmallForHeader;
// Reads a P2/P5 PGM or a PNG (by content) in the ROS map_server convention: gray = mean of R, G, B,
// alpha ignored. Throws ImageDecodeError (a std::runtime_error) with a readable reason, no file name.
core::GrayImage readGrayImage(const std::string& path);

}  // namespace swarmform::collision::build
