#pragma once
// Helpers shared by the geometry builders (internal to collision/): declaring keys, splitting
// polygons into convex pieces, merging occupied raster cells into rectangles, reading occupancy
// images. Builders read their entry through collision/entry_reader.h.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/obstacle.h"
#include "core/image_decode.h"
#include "core/param_spec.h"
#include "core/vec2.h"

namespace swarmform::collision::build {

// Key declarations for GeometryInfo::params. An empty default_value marks a required key.
core::ParamSpec key(std::string name, core::ParamKind kind, std::string default_value, std::string unit,
                    std::string description);
// A kReal key with the inclusive range [lo, hi] ((lo, hi] when lo_exclusive); +-infinity for open ends.
core::ParamSpec realKey(std::string name, std::string default_value, double lo, double hi, std::string unit,
                        std::string description, bool lo_exclusive = false);
inline constexpr double kInf = std::numeric_limits<double>::infinity();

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
// A lattice point of a raster: x = column, y = height - row (y up; (0, 0) is the lower-left corner).
struct CellCorner {
  int x, y;
};
// One closed boundary ring of the union of occupied cells: the corners where it turns, counter-
// clockwise around the occupied side (outer rings CCW, holes CW), and one cell it borders.
struct CellRing {
  std::vector<CellCorner> corners;
  std::size_t cell = 0;  // row * width + col of an occupied cell on the ring
};
// Every boundary ring of the occupied cells (row-major, row 0 on top), in a deterministic order.
std::vector<CellRing> cellBoundaryRings(const std::vector<std::uint8_t>& occupied, int width, int height);

// Connected components (8-neighbour) of the occupied cells: one obstacle per component, one
// rectangle piece per merged rectangle, and as outline the rings of cellBoundaryRings (the union).
// Cell (col,row) covers local [col*res, (col+1)*res] x [(height-1-row)*res, (height-row)*res], rotated
// by yaw about the origin and shifted by origin.
void rasterObstacles(const std::vector<std::uint8_t>& occupied, int width, int height, double resolution, core::Vec2 origin,
                     double yaw, const std::string& type, const std::string& name, std::vector<Obstacle>& out);

// A 3D solid's pose from its entry: the [x, y, z] at `origin_key` (zero when absent) and the
// [roll, pitch, yaw] at "rpy" (zero when absent).
Pose3 readPose(const EntryReader& entry, const std::string& origin_key);
// The solid as an obstacle of its own.
void pushSolid(Solid solid, std::vector<Obstacle>& out);

// Occupancy images (collision/image_decode.h does the decoding).
using core::GrayImage;
using core::kMaxImageSide;
using core::pngTooSmallForHeader;
// Reads a P2/P5 PGM or a PNG (by content) in the ROS map_server convention: gray = mean of R, G, B,
// alpha ignored. Throws ImageDecodeError (a std::runtime_error) with a readable reason, no file name.
core::GrayImage readGrayImage(const std::string& path);

}  // namespace swarmform::collision::build
