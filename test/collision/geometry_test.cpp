// Every geometry builder: happy paths with hand-checked distances, and every malformed input.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "collision/geometry_registry.h"
#include "collision/world.h"
#include "collision/yaml_entry_reader.h"
#include "core/error.h"

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

const std::string kDir = std::string(SWARMFORM_TEST_DATA) + "/collision";

std::vector<Obstacle> build(const std::string& yaml) {
  const YAML::Node node = YAML::Load(yaml);
  std::vector<Obstacle> out;
  buildObstacles(node, GeometrySource{"scen.yaml", kDir, "obstacles[0]"}, out);
  return out;
}

ObstacleWorld world(const std::string& yaml) {
  ObstacleWorld w;
  for (Obstacle& o : build(yaml)) w.add(std::move(o));
  return w;
}

// The error must be an InputError whose message contains every fragment.
void expectError(const std::string& yaml, std::initializer_list<std::string> fragments) {
  try {
    build(yaml);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const std::string& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

TEST(Registry, BuiltinsAndDuplicates) {
  GeometryRegistry& r = GeometryRegistry::instance();
  for (const char* t : {"point", "circle", "box", "polygon", "polyline", "ellipse", "occupancy_image", "ros_map",
                        "geojson", "movingai_map"}) {
    const GeometryInfo* info = r.find(t);
    ASSERT_NE(info, nullptr) << t;
    EXPECT_FALSE(info->description.empty());
    EXPECT_FALSE(info->params.empty());
  }
  EXPECT_EQ(r.find("blob"), nullptr);
  EXPECT_NE(r.typeList().find("box, circle, ellipse"), std::string::npos) << r.typeList();
  GeometryRegistry local;
  registerBuiltinGeometries(local);
  EXPECT_THROW(local.add(*r.find("box")), std::logic_error);
}

TEST(Registry, UnknownAndMissingType) {
  expectError("type: blob\ncenter: [0, 0]\n", {"scen.yaml:1:", "unknown obstacle type 'blob'", "box, circle"});
  expectError("center: [0, 0]\n", {"scen.yaml:1:", "missing key 'type'", "polygon"});
  expectError("[1, 2]", {"scen.yaml:1:", "not a mapping"});
  expectError("type: circle\ncenter: [0, 0]\nradius: 1\nradus: 2\n", {"scen.yaml:4:", "unknown key 'radus'"});
}

TEST(Point, Distance) {
  const ObstacleWorld w = world("type: point\nposition: [1, 1]\n");
  EXPECT_DOUBLE_EQ(w.nearest({4, 5}).distance, 5.0);
  EXPECT_EQ(w.obstacles()[0].type, "point");
  EXPECT_EQ(w.obstacles()[0].name, "obstacles[0]");
  expectError("type: point\nposition: [1]\n", {"scen.yaml:2:", "[x, y]"});
  expectError("type: point\n", {"missing key 'position'"});
}

TEST(Circle, DistanceAndErrors) {
  const ObstacleWorld w = world("type: circle\ncenter: [0, 0]\nradius: 2\n");
  EXPECT_DOUBLE_EQ(w.nearest({3, 4}).distance, 3.0);
  EXPECT_DOUBLE_EQ(w.nearest({0, 1}).distance, -1.0);
  // The range [0, inf] is the registry's check (issue 28), before the builder runs.
  expectError("type: circle\ncenter: [0, 0]\nradius: -1\n",
              {"scen.yaml:3: obstacles[0] (circle): radius -1 is negative (expected a number >= 0)"});
  expectError("type: circle\ncenter: [0, 0]\nradius: -inf\n", {"scen.yaml:3:", "radius"});
  expectError("type: circle\ncenter: [.nan, 0]\nradius: 1\n", {"scen.yaml:2:", "finite"});
  expectError("type: circle\ncenter: [0, 0]\nradius: big\n", {"scen.yaml:3:", "'big'", "a number"});
  expectError("type: circle\ncenter: [0, 0]\n", {"scen.yaml:1:", "missing key 'radius'"});
  expectError("type: circle\ncenter: 5\nradius: 1\n", {"scen.yaml:2:", "[x, y]"});
}

// The registry's range messages (issue 28): an open lower end "(0, inf]" reads "<= 0 (expected a
// number > 0)"; a closed two-sided range names it; an occupancy threshold of 1.5 is outside [0, 1].
TEST(Registry, DeclaredRangesAreCheckedBeforeTheBuilder) {
  expectError("type: polyline\npoints: [[0, 0], [1, 0]]\nwidth: 0\n",
              {"scen.yaml:3: obstacles[0] (polyline): width 0 is <= 0 (expected a number > 0)"});
  expectError("type: polyline\npoints: [[0, 0], [1, 0]]\nwidth: -0.5\n", {"width -0.5 is <= 0"});
  expectError("type: occupancy_image\nimage: x.pgm\nresolution: 1\noccupied_thresh: 1.5\n",
              {"scen.yaml:4: obstacles[0] (occupancy_image): occupied_thresh 1.5 is out of range [0, 1] (expected a "
               "number in [0, 1])"});
}

TEST(Box, AxisAlignedAndRotated) {
  ObstacleWorld w = world("type: box\ncenter: [1, 1]\nsize: [2, 4]\n");
  EXPECT_NEAR(w.nearest({4, 1}).distance, 2.0, 1e-12);
  EXPECT_NEAR(w.nearest({1, 1}).distance, -1.0, 1e-12);
  // A 2 x 2 square turned 45 degrees: its corner lies sqrt(2) from the centre along x.
  w = world("type: box\ncenter: [0, 0]\nsize: [2, 2]\nangle: 0.7853981633974483\n");
  EXPECT_NEAR(w.nearest({2, 0}).distance, 2.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(w.nearest({0, 0}).distance, -1.0, 1e-12);
  expectError("type: box\ncenter: [0, 0]\nsize: [0, 1]\n", {"scen.yaml:3:", "size"});
}

TEST(Polygon, ConvexNonConvexAndHoles) {
  // Convex, given clockwise.
  ObstacleWorld w = world("type: polygon\nvertices: [[0, 0], [0, 2], [2, 2], [2, 0]]\n");
  EXPECT_NEAR(w.nearest({1, 1}).distance, -1.0, 1e-12);
  EXPECT_EQ(w.obstacles()[0].convex_pieces.size(), 1u);
  // An L: the notch corner (1, 1) is reflex.
  w = world("type: polygon\nvertices: [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]\n");
  EXPECT_GE(w.obstacles()[0].convex_pieces.size(), 2u);
  EXPECT_NEAR(w.nearest({2, 2}).distance, 1.0, 1e-12);  // in the notch, from the edge y = 1
  EXPECT_LT(w.nearest({0.5, 2.5}).distance, 0.0);
  EXPECT_LT(w.nearest({2.5, 0.5}).distance, 0.0);
  EXPECT_EQ(w.countOverlaps({2, 2}, 1.0), 0u);
  EXPECT_EQ(w.countOverlaps({2, 2}, 1.01), 1u);
  double area = 0;
  for (const auto& p : w.obstacles()[0].convex_pieces)
    for (std::size_t i = 0; i < p.vertices.size(); ++i)
      area += 0.5 * p.vertices[i].cross(p.vertices[(i + 1) % p.vertices.size()]);
  EXPECT_NEAR(area, 5.0, 1e-12);  // the pieces tile the L exactly
  // A square ring: the hole is free space.
  w = world(
      "type: polygon\nvertices: [[0, 0], [4, 0], [4, 4], [0, 4]]\nholes:\n  - [[1, 1], [3, 1], [3, 3], [1, 3]]\n");
  EXPECT_NEAR(w.nearest({2, 2}).distance, 1.0, 1e-12);
  EXPECT_NEAR(w.nearest({2, 0.5}).distance, -0.5, 1e-12);
  EXPECT_TRUE(w.discFree({2, 2}, 1.0));
  EXPECT_FALSE(w.discFree({2, 2}, 1.01));
  EXPECT_EQ(w.obstacles()[0].outline.size(), 2u);
}

TEST(Polygon, Malformed) {
  expectError("type: polygon\nvertices: [[0, 0], [2, 2], [2, 0], [0, 2]]\n",
              {"scen.yaml:2:", "self-intersecting", "expected a simple polygon"});
  expectError("type: polygon\nvertices: [[0, 0], [1, 1]]\n", {"scen.yaml:2:", "2 distinct vertices"});
  expectError("type: polygon\nvertices: [[0, 0], [1, 1], [2, 2]]\n", {"zero area"});
  expectError("type: polygon\nvertices: [[0, 0], [1, .nan], [2, 0]]\n", {"scen.yaml:2:", "finite"});
  expectError("type: polygon\nvertices: 3\n", {"scen.yaml:2:", "list of [x, y]"});
  expectError("type: polygon\n", {"missing key 'vertices'"});
  expectError("type: polygon\nvertices: [[0, 0], [4, 0], [4, 4], [0, 4]]\nholes: [[[3, 3], [5, 3], [5, 5], [3, 5]]]\n",
              {"hole 0 touches or crosses the outer ring"});
  expectError("type: polygon\nvertices: [[0, 0], [4, 0], [4, 4], [0, 4]]\nholes: [[[5, 5], [6, 5], [6, 6]]]\n",
              {"hole 0 lies outside"});
}

TEST(Polyline, WallWithJoints) {
  const ObstacleWorld w = world("type: polyline\npoints: [[0, 0], [4, 0], [4, 4]]\nwidth: 1\n");
  EXPECT_NEAR(w.nearest({2, 0}).distance, -0.5, 1e-12);
  EXPECT_NEAR(w.nearest({2, 2}).distance, 1.5, 1e-12);
  // Outside the outer corner the joint disc is nearest: sqrt(0.5) - 0.5.
  EXPECT_NEAR(w.nearest({4.5, -0.5}).distance, std::sqrt(0.5) - 0.5, 1e-12);
  EXPECT_NEAR(w.nearest({-1, 0}).distance, 1.0, 1e-12);  // flat end
  expectError("type: polyline\npoints: [[0, 0]]\nwidth: 1\n", {"scen.yaml:1:", "at least 2"});
  expectError("type: polyline\npoints: [[0, 0], [1, 0]]\nwidth: 0\n", {"width"});
  expectError("type: polyline\npoints: [[0, 0], [1, 0]]\n", {"missing key 'width'"});
}

TEST(Ellipse, WithinOnePercentOutward) {
  const ObstacleWorld w = world("type: ellipse\ncenter: [1, 2]\nradii: [3, 1]\nangle: 0.5\n");
  for (int i = 0; i < 360; ++i) {
    const double t = i * M_PI / 180.0;
    const Vec2 p = Vec2{1, 2} + rotate({3 * std::cos(t), std::sin(t)}, 0.5);
    const double d = w.nearest(p).distance;
    EXPECT_LE(d, 1e-12) << i;  // the polygon contains the ellipse
    EXPECT_GE(d, -0.01) << i;  // and is at most 1% of the smaller radius bigger
  }
  EXPECT_LT(w.nearest({1, 2}).distance, -0.99);
  expectError("type: ellipse\ncenter: [0, 0]\nradii: [1, -1]\n", {"scen.yaml:3:", "radius"});
}

TEST(OccupancyImage, PgmPngAndRgbGiveTheSameObstacles) {
  for (const char* image : {"grid.pgm", "grid_ascii.pgm", "grid.png", "grid_rgb.png", "grid16.png"}) {
    SCOPED_TRACE(image);
    const ObstacleWorld w =
        world(std::string("type: occupancy_image\nimage: ") + image + "\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\n");
    // Top-left 2x2 block -> [1, 2] x [3, 4]; bottom-right pixel -> [3.5, 4] x [2, 2.5]; gray pixel unknown.
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NEAR(w.nearest({1.5, 3.5}).distance, -0.5, 1e-12);
    EXPECT_NEAR(w.nearest({3.75, 2.25}).distance, -0.25, 1e-12);
    EXPECT_NEAR(w.nearest({2.5, 3.5}).distance, 0.5, 1e-12);
    EXPECT_EQ(w.obstacles()[0].convex_pieces.size(), 1u);  // the block is one merged rectangle
    const Bounds b = w.boundingBox();
    EXPECT_DOUBLE_EQ(b.min_x, 1.0);
    EXPECT_DOUBLE_EQ(b.max_y, 4.0);
  }
  const ObstacleWorld u =
      world("type: occupancy_image\nimage: grid.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nunknown_occupied: true\n");
  EXPECT_EQ(u.size(), 3u);
  // Negated: white pixels are the obstacles, one blob.
  const ObstacleWorld n =
      world("type: occupancy_image\nimage: grid.pgm\nresolution: 0.5\norigin: [1, 2, 0]\nnegate: 1\n");
  EXPECT_EQ(n.size(), 1u);
  EXPECT_GT(n.nearest({1.5, 3.5}).distance, 0.0);
  // Yaw turns the map about its origin: pi/2 maps local (x, y) to (-y, x).
  const ObstacleWorld r =
      world("type: occupancy_image\nimage: grid.pgm\nresolution: 0.5\norigin: [0, 0, 1.5707963267948966]\n");
  EXPECT_NEAR(r.nearest({-1.5, 0.5}).distance, -0.5, 1e-9);
}

TEST(OccupancyImage, Malformed) {
  expectError("type: occupancy_image\nimage: broken.png\nresolution: 0.5\n", {"broken.png", "decode", "scen.yaml:1"});
  expectError("type: occupancy_image\nimage: huge.pgm\nresolution: 0.5\n", {"huge.pgm", "at most 20000"});
  expectError("type: occupancy_image\nimage: not_an_image.pgm\nresolution: 0.5\n", {"not a PGM"});
  expectError("type: occupancy_image\nimage: missing.png\nresolution: 0.5\n", {"missing.png", "cannot open"});
  expectError("type: occupancy_image\nimage: grid.pgm\n", {"scen.yaml:1:", "missing key 'resolution'"});
  expectError("type: occupancy_image\nimage: grid.pgm\nresolution: 0.5\norigin: [0]\n", {"scen.yaml:4:", "origin"});
  expectError("type: occupancy_image\nimage: grid.pgm\nresolution: 0.5\noccupied_thresh: 0.1\nfree_thresh: 0.5\n",
              {"thresholds"});
}

TEST(RosMap, SameAsInlineImage) {
  const ObstacleWorld w = world("type: ros_map\nfile: grid.yaml\n");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w.nearest({1.5, 3.5}).distance, -0.5, 1e-12);
  EXPECT_EQ(w.obstacles()[0].type, "ros_map");
  expectError("type: ros_map\nfile: grid_bad.yaml\n", {"grid_bad.yaml:2:", "resolution"});
  expectError("type: ros_map\nfile: nope.yaml\n", {"nope.yaml", "cannot open", "scen.yaml:1"});
}

TEST(MovingAi, RoomsMap) {
  const ObstacleWorld w = world("type: movingai_map\nfile: rooms.map\n");
  ASSERT_EQ(w.size(), 1u);  // the border and the tree touch: one blob
  // Free cell row 1, col 1 -> [1, 2] x [2, 3].
  EXPECT_NEAR(w.nearest({1.5, 2.5}).distance, 0.5, 1e-12);
  EXPECT_TRUE(w.discFree({1.5, 2.5}, 0.5));
  EXPECT_FALSE(w.discFree({1.5, 2.5}, 0.51));
  EXPECT_LT(w.nearest({2.5, 1.5}).distance, 0.0);  // the tree at row 2, col 2
  const ObstacleWorld s = world("type: movingai_map\nfile: rooms.map\nresolution: 2\norigin: [10, 0]\n");
  EXPECT_NEAR(s.nearest({13, 5}).distance, 1.0, 1e-12);
  expectError("type: movingai_map\nfile: bad_char.map\n", {"bad_char.map:6:", "unknown terrain 'x'"});
  expectError("type: movingai_map\nfile: short.map\n", {"short.map:7:", "3 rows"});
  expectError("type: movingai_map\nfile: grid.yaml\n", {"grid.yaml:1:", "type octile"});
}

TEST(GeoJson, AllFeatureKinds) {
  const ObstacleWorld w = world("type: geojson\nfile: obstacles.geojson\n");
  ASSERT_EQ(w.size(), 5u);
  EXPECT_NEAR(w.nearest({2, 2}).distance, 1.0, 1e-12);     // in the hole
  EXPECT_NEAR(w.nearest({0.5, 2}).distance, -0.5, 1e-12);  // in the ring
  EXPECT_EQ(w.nearestTo(1, {12.5, 0.5}).distance < 0, true);
  EXPECT_NEAR(w.nearestTo(2, {2.5, 10}).distance, -0.25, 1e-12);
  EXPECT_NEAR(w.nearestTo(3, {20, 23}).distance, 1.5, 1e-12);
  EXPECT_NEAR(w.nearestTo(4, {25, 23}).distance, 3.0, 1e-12);
  EXPECT_NE(w.obstacles()[0].name.find("block"), std::string::npos);
  EXPECT_EQ(w.obstacles()[0].type, "geojson");
}

TEST(GeoJson, Malformed) {
  expectError("type: geojson\nfile: not_fc.geojson\n", {"not_fc.geojson", "not a GeoJSON FeatureCollection"});
  expectError("type: geojson\nfile: self_intersecting.geojson\n",
              {"self_intersecting.geojson", "features[1] (id 'loop')", "self-intersecting"});
  expectError("type: geojson\nfile: unsupported.geojson\n", {"features[0]", "'MultiPoint' is not supported"});
  expectError("type: geojson\nfile: no_width.geojson\n", {"features[0] (id 'w')", "width"});
  expectError("type: geojson\nfile: invalid.geojson\n", {"invalid.geojson", "not valid JSON"});
  expectError("type: geojson\nfile: absent.geojson\n", {"absent.geojson", "cannot open"});
  expectError("type: geojson\n", {"scen.yaml:1:", "missing key 'file'"});
}

}  // namespace
}  // namespace swarmform::collision

namespace swarmform::collision {
namespace {

// The bundled maps of data/maps: they load, leave the start and goal open and block the straight line.
TEST(BundledMaps, LoadAndBlockTheDiagonal) {
  const std::string dir = std::string(SWARMFORM_SOURCE_DIR) + "/data/maps";
  for (const char* yaml : {"type: geojson\nfile: campus.geojson\n", "type: ros_map\nfile: warehouse.yaml\n",
                           "type: movingai_map\nfile: rooms64.map\nresolution: 0.78125\n"}) {
    SCOPED_TRACE(yaml);
    std::vector<Obstacle> obs;
    buildObstacles(YAML::Load(yaml), GeometrySource{"maps.yaml", dir, "map"}, obs);
    ObstacleWorld w;
    for (Obstacle& o : obs) w.add(std::move(o));
    EXPECT_GT(w.size(), 0u);
    EXPECT_GT(w.nearest({10, 10}).distance, 3.0);
    EXPECT_GT(w.nearest({40, 40}).distance, 5.0);
    EXPECT_FALSE(w.segmentFree({10, 10}, {40, 40}, 0.2));
    const Bounds b = w.boundingBox();
    EXPECT_GE(b.min_x, 0.0);
    EXPECT_LE(b.max_x, 50.0);
  }
}

}  // namespace
}  // namespace swarmform::collision
