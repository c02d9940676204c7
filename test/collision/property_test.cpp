// One source of truth: for random worlds of every geometry, the exact signed distance, FCL's own
// signed distance, the rasterised grid (within one cell), the overlap count and discFree agree.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>
#include <sstream>

#include "collision/geometry_registry.h"
#include "collision/occupancy_grid.h"
#include "collision/world.h"
#include "collision/yaml_entry_reader.h"

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

const std::string kDir = std::string(SWARMFORM_TEST_DATA) + "/collision";

std::string pt(Vec2 p) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << p.x << ", " << p.y << "]";
  return s.str();
}

// One random obstacle entry of the given geometry, somewhere in [0, 20]^2.
std::string randomEntry(const std::string& type, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(2, 18), r(0.2, 2.5), a(0, 2 * M_PI);
  const Vec2 c{u(rng), u(rng)};
  std::ostringstream y;
  y.precision(17);
  y << "type: " << type << "\n";
  if (type == "point") {
    y << "position: " << pt(c) << "\n";
  } else if (type == "circle") {
    y << "center: " << pt(c) << "\nradius: " << r(rng) << "\n";
  } else if (type == "box") {
    y << "center: " << pt(c) << "\nsize: [" << r(rng) << ", " << r(rng) << "]\nangle: " << a(rng) << "\n";
  } else if (type == "polygon") {
    // A star-shaped ring (usually non-convex), sometimes a square ring with a hole.
    if (rng() % 3 == 0) {
      const double s = r(rng) + 1.0, h = s * 0.4;
      y << "vertices: [" << pt(c + Vec2{-s, -s}) << ", " << pt(c + Vec2{s, -s}) << ", " << pt(c + Vec2{s, s}) << ", "
        << pt(c + Vec2{-s, s}) << "]\nholes: [[" << pt(c + Vec2{-h, -h}) << ", " << pt(c + Vec2{h, -h}) << ", "
        << pt(c + Vec2{0, h}) << "]]\n";
    } else {
      const int n = 5 + static_cast<int>(rng() % 8);
      y << "vertices: [";
      for (int i = 0; i < n; ++i) y << (i ? ", " : "") << pt(c + rotate({r(rng), 0}, 2 * M_PI * i / n));
      y << "]\n";
    }
  } else if (type == "polyline") {
    y << "points: [" << pt(c);
    Vec2 p = c;
    for (int i = 0; i < 3; ++i) {
      p += rotate({r(rng), 0}, a(rng));
      y << ", " << pt(p);
    }
    y << "]\nwidth: " << 0.2 + 0.3 * r(rng) << "\n";
  } else if (type == "ellipse") {
    y << "center: " << pt(c) << "\nradii: [" << r(rng) << ", " << r(rng) << "]\nangle: " << a(rng) << "\n";
  } else if (type == "occupancy_image") {
    y << "image: " << (rng() % 2 ? "grid.png" : "grid.pgm") << "\nresolution: " << 0.3 + 0.2 * r(rng) << "\norigin: ["
      << c.x << ", " << c.y << ", " << a(rng) << "]\nunknown_occupied: true\n";
  } else if (type == "ros_map") {
    y << "file: grid.yaml\n";
  } else if (type == "movingai_map") {
    y << "file: rooms.map\nresolution: " << 0.5 + 0.2 * r(rng) << "\norigin: " << pt(c - Vec2{2, 2}) << "\n";
  } else if (type == "geojson") {
    y << "file: obstacles.geojson\n";
  }
  return y.str();
}

TEST(Property, DistanceGridAndCountAgreeForEveryGeometry) {
  std::mt19937_64 rng(2024);
  int checked_inside = 0, checked_blocked_free = 0;
  for (const auto& [type, info] : GeometryRegistry::instance().all()) {
    // The 2D world's property; the 3D solids are checked in solid_world_test.cpp.
    if (info.dimensions == GeometryDimensions::kSolid) continue;
    SCOPED_TRACE(type);
    for (int trial = 0; trial < 4; ++trial) {
      ObstacleWorld w;
      const int n = (type == "geojson" || type == "ros_map") ? 1 : 1 + static_cast<int>(rng() % 5);
      for (int i = 0; i < n; ++i) {
        std::vector<Obstacle> obs;
        const std::string yaml = randomEntry(type, rng);
        buildObstacles(YAML::Load(yaml),
                       GeometrySource{"random.yaml", kDir, std::string("o").append(std::to_string(i))}, obs);
        for (Obstacle& o : obs) w.add(std::move(o));
      }
      ASSERT_FALSE(w.empty());
      const Bounds bb = w.boundingBox();
      const Bounds area{bb.min_x - 2, bb.min_y - 2, bb.max_x + 2, bb.max_y + 2};
      const double res = 0.2;
      for (const double inflation : {0.0, 0.35}) {
        const OccupancyGrid g = rasterize(w, area, res, inflation);
        std::uniform_real_distribution<double> qx(area.min_x, area.max_x), qy(area.min_y, area.max_y), qr(0, 1.5);
        for (int q = 0; q < 150; ++q) {
          const Vec2 p{qx(rng), qy(rng)};
          const NearestPoint near = w.nearest(p);
          const double d = near.distance;
          if (inflation == 0.0) {
            // FCL's own narrow phase (GJK/libccd on the prisms) gives the same signed distance.
            const NearestPoint f = w.nearestFcl(p);
            ASSERT_NEAR(d, f.distance, 2e-5) << p.x << "," << p.y;
            // From outside, the nearest point lies on the obstacle's boundary: its own distance is 0.
            if (d > 0) {
              ASSERT_NEAR(w.nearestTo(near.obstacle, near.point).distance, 0.0, 1e-9);
            }
            if (d < 0) ++checked_inside;
          }
          // Grid agrees within one cell.
          const GridCell c = g.cellOf(p);
          if (d < inflation) {
            ASSERT_TRUE(g.isBlocked(c.x, c.y)) << p.x << "," << p.y << " d=" << d;
          }
          if (d >= inflation + res * std::sqrt(2.0)) {
            ASSERT_FALSE(g.isBlocked(c.x, c.y)) << p.x << "," << p.y << " d=" << d;
            ++checked_blocked_free;
          }
          // Overlap count and discFree agree with the per-obstacle distances.
          const double r = qr(rng);
          std::size_t expect = 0;
          for (std::size_t i = 0; i < w.size(); ++i) expect += w.nearestTo(i, p).distance < r;
          ASSERT_EQ(w.countOverlaps(p, r), expect);
          ASSERT_EQ(w.discFree(p, r), d >= r);
          ASSERT_EQ(w.discFree(p, r), expect == 0);
        }
      }
    }
  }
  EXPECT_GT(checked_inside, 100);
  EXPECT_GT(checked_blocked_free, 100);
}

}  // namespace
}  // namespace swarmform::collision
