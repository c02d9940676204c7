// The 3D obstacle world (collision/solid_world.h): each primitive against hand-computed distances,
// orientation, extrusion of 2D pieces, and the swept-sphere segment check (no sampling).
#include <gtest/gtest.h>

#include <cmath>
#include <yaml-cpp/yaml.h>

#include "collision/convex_hull3.h"
#include "collision/geometry_registry.h"
#include "collision/solid_world.h"
#include "collision/yaml_entry_reader.h"
#include "core/error.h"

namespace swarmform::collision {
namespace {

using core::Vec3;

Obstacle solidObstacle(Solid s) {
  Obstacle o;
  o.solids.push_back(std::move(s));
  return o;
}

Solid sphere(Vec3 c, double r) {
  Solid s;
  s.kind = Solid::Kind::kSphere;
  s.pose.position = c;
  s.radius = r;
  return s;
}

TEST(Vec3, CrossAndNorm) {
  // x cross y = z; |(1, 2, 2)| = 3.
  EXPECT_EQ(Vec3(1, 0, 0).cross(Vec3(0, 1, 0)), Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(Vec3(1, 2, 2).norm(), 3.0);
  EXPECT_EQ(Vec3(core::Vec2{1, 2}, 3).xy(), core::Vec2(1, 2));
}

TEST(ConvexHull3, CubeTetrahedronAndFlatSet) {
  std::vector<Vec3> cube;
  for (int i = 0; i < 8; ++i) cube.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  // 6 square faces; each square's 4 corners give the 4 triangles of its 4 triples, all on the hull plane.
  EXPECT_EQ(convexHullTriangles(cube).size(), 24u);
  std::vector<Vec3> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_TRUE(convexHullTriangles(flat).empty());
  // A tetrahedron: 4 faces, each outward (the fourth point below it).
  std::vector<Vec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto faces = convexHullTriangles(tet);
  ASSERT_EQ(faces.size(), 4u);
  for (const auto& f : faces) {
    const Vec3 n = (tet[f[1]] - tet[f[0]]).cross(tet[f[2]] - tet[f[0]]);
    for (std::uint32_t m = 0; m < 4; ++m) EXPECT_LE(n.dot(tet[m] - tet[f[0]]), 1e-12);
  }
}

TEST(SolidWorld, SphereDistances) {
  SolidWorld w;
  w.add(solidObstacle(sphere({0, 0, 0}, 1.0)));
  // (2, 0, 0) is 1 m from the ball's surface.
  EXPECT_TRUE(w.sphereFree({2, 0, 0}, 0.9));
  EXPECT_FALSE(w.sphereFree({2, 0, 0}, 1.1));
  EXPECT_FALSE(w.sphereFree({0.5, 0, 0}, 0.0));
  EXPECT_NEAR(w.distance({0, 3, 0}), 2.0, 1e-6);
  EXPECT_EQ(w.distance({0.2, 0, 0}), 0.0);
}

TEST(SolidWorld, SegmentIsTheSweptSphereNotSamples) {
  SolidWorld w;
  w.add(solidObstacle(sphere({0, 0, 0}, 1.0)));
  // The line y = 1.5 passes 1.5 m from the centre, 0.5 m from the ball: free for r 0.4, not for r 0.6.
  EXPECT_TRUE(w.segmentFree({-5, 1.5, 0}, {5, 1.5, 0}, 0.4));
  EXPECT_FALSE(w.segmentFree({-5, 1.5, 0}, {5, 1.5, 0}, 0.6));
  // Both ends far outside, the middle through the ball: a check at the ends alone would pass it.
  EXPECT_TRUE(w.sphereFree({-50, 0, 0}, 0.1));
  EXPECT_TRUE(w.sphereFree({50, 0, 0}, 0.1));
  EXPECT_FALSE(w.segmentFree({-50, 0, 0}, {50, 0, 0}, 0.1));
  // A vertical segment beside it.
  EXPECT_TRUE(w.segmentFree({0, 1.2, -4}, {0, 1.2, 4}, 0.1));
}

TEST(SolidWorld, CuboidOrientation) {
  // A 2 m cube at the origin turned 45 degrees about z reaches sqrt(2) = 1.414 m along x.
  Solid box;
  box.kind = Solid::Kind::kBox;
  box.size = {2, 2, 2};
  SolidWorld straight;
  straight.add(solidObstacle(box));
  EXPECT_TRUE(straight.sphereFree({1.3, 0, 0}, 0.0));
  box.pose.rpy = {0.0, 0.0, M_PI / 4};
  SolidWorld turned;
  turned.add(solidObstacle(box));
  EXPECT_FALSE(turned.sphereFree({1.3, 0, 0}, 0.0));
  EXPECT_TRUE(turned.sphereFree({1.5, 0, 0}, 0.0));
  // Its top face stays at z = 1.
  EXPECT_TRUE(turned.sphereFree({0, 0, 1.5}, 0.4));
  EXPECT_FALSE(turned.sphereFree({0, 0, 1.5}, 0.6));
}

TEST(SolidWorld, CylinderCapsuleCone) {
  Solid cyl;
  cyl.kind = Solid::Kind::kCylinder;
  cyl.radius = 1.0;
  cyl.length = 2.0;  // z in [-1, 1]
  Solid cap = cyl;
  cap.kind = Solid::Kind::kCapsule;  // segment z in [-1, 1], caps to z = +-2
  Solid cone = cyl;
  cone.kind = Solid::Kind::kCone;  // base radius 1 at z = -1, apex at z = +1
  SolidWorld wc, wp, wn;
  wc.add(solidObstacle(cyl));
  wp.add(solidObstacle(cap));
  wn.add(solidObstacle(cone));
  EXPECT_FALSE(wc.sphereFree({0, 0, 0.9}, 0.0));
  EXPECT_TRUE(wc.sphereFree({0, 0, 1.5}, 0.0));
  EXPECT_FALSE(wp.sphereFree({0, 0, 1.5}, 0.0));  // inside the top cap
  EXPECT_TRUE(wp.sphereFree({0, 0, 2.5}, 0.4));
  // At z = 0.5 the cone's radius is (1 - 0.5) / 2 = 0.25: 0.6 m off the axis is outside, 0.2 inside.
  EXPECT_TRUE(wn.sphereFree({0.6, 0, 0.5}, 0.0));
  EXPECT_FALSE(wn.sphereFree({0.2, 0, 0.5}, 0.0));
}

TEST(SolidWorld, ExtrudedPiecesKeepTheirHeights) {
  Obstacle o;
  o.circles.push_back({{0, 0}, 1.0});
  o.convex_pieces.push_back({{{5, -1}, {7, -1}, {7, 1}, {5, 1}}});
  o.z_min = 0.0;
  o.z_max = 2.0;
  SolidWorld w;
  w.add(o);
  // Above the disc's top (z = 2): 1 m clear at z = 3; 0.4 m at z = 2.4.
  EXPECT_TRUE(w.sphereFree({0, 0, 3}, 0.5));
  EXPECT_FALSE(w.sphereFree({0, 0, 2.4}, 0.5));
  EXPECT_FALSE(w.sphereFree({6, 0, 1}, 0.0));
  EXPECT_TRUE(w.sphereFree({6, 0, 2.5}, 0.4));
  // A flight over the prism at z = 3 is free, through it is not.
  EXPECT_TRUE(w.segmentFree({4, 0, 3}, {8, 0, 3}, 0.5));
  EXPECT_FALSE(w.segmentFree({4, 0, 1}, {8, 0, 1}, 0.5));
  const core::Bounds3 b = w.boundingBox();
  EXPECT_NEAR(b.min_z, 0.0, 1e-9);
  EXPECT_NEAR(b.max_z, 2.0, 1e-9);
  EXPECT_NEAR(b.max_x, 7.0, 1e-9);
}

TEST(SolidWorld, ConvexPolyhedron) {
  Solid s;
  s.kind = Solid::Kind::kConvex;
  s.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
  SolidWorld w;
  w.add(solidObstacle(s));
  // The plane x + y + z = 2 bounds it: (0.5, 0.5, 0.5) inside, (1, 1, 1) 1/sqrt(3) = 0.577 m outside.
  EXPECT_FALSE(w.sphereFree({0.5, 0.5, 0.5}, 0.0));
  EXPECT_TRUE(w.sphereFree({1, 1, 1}, 0.5));
  EXPECT_FALSE(w.sphereFree({1, 1, 1}, 0.65));
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_THROW(SolidWorld().add(solidObstacle(s)), std::invalid_argument);
}

TEST(SolidWorld, EmptyWorldIsFree) {
  SolidWorld w;
  EXPECT_TRUE(w.sphereFree({0, 0, 0}, 10));
  EXPECT_TRUE(w.segmentFree({0, 0, 0}, {1, 1, 1}, 10));
  EXPECT_TRUE(std::isinf(w.distance({0, 0, 0})));
}

// Builds one entry of a scenario of the given dimensions; returns the error message or "".
std::string build(const std::string& yaml, int dimensions, std::vector<Obstacle>* out = nullptr) {
  std::vector<Obstacle> obs;
  try {
    buildObstacles(YAML::Load(yaml), GeometrySource{"s.yaml", ".", "obstacles[0]", dimensions, 0.0, 10.0}, obs);
  } catch (const core::InputError& e) {
    return e.what();
  }
  if (out) *out = obs;
  return "";
}

TEST(SolidGeometries, BuildInThreeDimensionsOnly) {
  std::vector<Obstacle> obs;
  EXPECT_EQ(build("{type: cuboid, center: [1, 2, 3], size: [1, 1, 1], rpy: [0, 0, 1]}", 3, &obs), "");
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_EQ(obs[0].solids.size(), 1u);
  EXPECT_EQ(obs[0].solids[0].pose.position, Vec3(1, 2, 3));
  EXPECT_EQ(obs[0].solids[0].pose.rpy[2], 1.0);
  EXPECT_EQ(build("{type: sphere, center: [0, 0, 1], radius: 2}", 3), "");
  EXPECT_EQ(build("{type: capsule, center: [0, 0, 1], radius: 2, length: 0}", 3), "");
  EXPECT_EQ(build("{type: polyhedron, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]}", 3), "");
  EXPECT_NE(build("{type: sphere, center: [0, 0, 1], radius: 2}", 2)
                .find("s.yaml:1: obstacles[0] (sphere): 'sphere' is a 3D geometry, the scenario is 2D"),
            std::string::npos);
  EXPECT_NE(build("{type: sphere, center: [0, 0], radius: 2}", 3).find("'center' is a list of 2 values (expected [x, y, z])"), std::string::npos);
  EXPECT_NE(build("{type: sphere, center: [0, 0, 0], radius: 0}", 3).find("radius"), std::string::npos);
  EXPECT_NE(build("{type: cone, center: [0, 0, 0], radius: 1, length: 0}", 3).find("length"), std::string::npos);
  EXPECT_NE(build("{type: polyhedron, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}", 3).find("flat"),
            std::string::npos);
}

TEST(SolidGeometries, PlanarGeometriesExtrude) {
  std::vector<Obstacle> obs;
  EXPECT_EQ(build("{type: circle, center: [1, 2], radius: 1}", 3, &obs), "");
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].z_min, 0.0);  // the map's heights by default
  EXPECT_EQ(obs[0].z_max, 10.0);
  EXPECT_EQ(build("{type: circle, center: [1, 2], radius: 1, heights: [2, 3]}", 3, &obs), "");
  EXPECT_EQ(obs[0].z_min, 2.0);
  EXPECT_EQ(obs[0].z_max, 3.0);
  EXPECT_NE(build("{type: circle, center: [1, 2], radius: 1, heights: [3, 2]}", 3).find("heights is empty"),
            std::string::npos);
  EXPECT_NE(build("{type: circle, center: [1, 2], radius: 1, heights: [2, 3]}", 2)
                .find("'heights' is for 3D scenarios"),
            std::string::npos);
  EXPECT_NE(build("{type: sphere, center: [1, 2, 3], radius: 1, heights: [2, 3]}", 3).find("is 3D already"),
            std::string::npos);
  // A 2D scenario's obstacle is untouched: no heights.
  EXPECT_EQ(build("{type: circle, center: [1, 2], radius: 1}", 2, &obs), "");
  EXPECT_EQ(obs[0].z_max, 0.0);
  EXPECT_TRUE(obs[0].solids.empty());
}

TEST(SolidGeometries, RegistryDeclaresDimensions) {
  const GeometryRegistry& r = GeometryRegistry::instance();
  for (const char* t : {"cuboid", "sphere", "cylinder", "capsule", "cone", "polyhedron"}) {
    ASSERT_NE(r.find(t), nullptr) << t;
    EXPECT_EQ(r.find(t)->dimensions, GeometryDimensions::kSolid) << t;
  }
  for (const char* t : {"point", "circle", "box", "polygon"}) EXPECT_EQ(r.find(t)->dimensions, GeometryDimensions::kPlanar);
}

}  // namespace
}  // namespace swarmform::collision
