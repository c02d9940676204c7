// Triangle meshes (STL, OBJ, PLY through assimp) and OctoMap trees as 3D obstacles: the fixtures of
// test/fixtures/solids/make_solids.py, placed, scaled and queried; every bad file is one line naming it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "collision/geometry_registry.h"
#include "collision/solid_world.h"
#include "collision/yaml_entry_reader.h"
#include "core/error.h"

namespace swarmform::collision {
namespace {

const std::string kDir = SWARMFORM_TEST_DATA "/solids";

// The world of one 3D entry, or the error's message in `error`.
SolidWorld world(const std::string& yaml, std::string* error = nullptr) {
  std::vector<Obstacle> obs;
  SolidWorld w;
  try {
    buildObstacles(YAML::Load(yaml), GeometrySource{"s.yaml", kDir, "obstacles[0]", 3, 0.0, 10.0}, obs);
    for (const Obstacle& o : obs) w.add(o);
  } catch (const core::InputError& e) {
    if (error) *error = e.what();
    else ADD_FAILURE() << e.what();
  }
  return w;
}

std::string error(const std::string& yaml) {
  std::string e;
  world(yaml, &e);
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  return e;
}

TEST(MeshGeometry, EveryFormatIsTheUnitCube) {
  for (const char* file : {"cube.stl", "cube.obj", "cube.ply"}) {
    const SolidWorld w = world(std::string("{type: mesh, file: ") + file + "}");
    ASSERT_EQ(w.size(), 1u) << file;
    // The surface at x = 1: a sphere of 0.4 at x = 1.5 is clear, of 0.6 it is not.
    EXPECT_TRUE(w.sphereFree({1.5, 0.5, 0.5}, 0.4)) << file;
    EXPECT_FALSE(w.sphereFree({1.5, 0.5, 0.5}, 0.6)) << file;
    // A segment through the cube crosses its surface.
    EXPECT_FALSE(w.segmentFree({-1, 0.5, 0.5}, {2, 0.5, 0.5}, 0.0)) << file;
    const core::Bounds3 b = w.boundingBox();
    EXPECT_NEAR(b.max_x, 1.0, 1e-9) << file;
  }
}

TEST(MeshGeometry, UnitsScaleAndPose) {
  // cm, scale 200: the cube is 2 m; moved to (10, 0, 0) and turned 90 degrees about z, it covers
  // x in [8, 10], y in [0, 2].
  const SolidWorld w =
      world("{type: mesh, file: cube.stl, units: cm, scale: 200, position: [10, 0, 0], rpy: [0, 0, 1.5707963267948966]}");
  EXPECT_FALSE(w.segmentFree({7, 1, 1}, {11, 1, 1}, 0.0));
  EXPECT_TRUE(w.sphereFree({10.5, 1, 1}, 0.4));
  EXPECT_FALSE(w.sphereFree({10.5, 1, 1}, 0.6));
  EXPECT_TRUE(w.sphereFree({9, 2.5, 1}, 0.4));
  EXPECT_FALSE(w.sphereFree({9, 2.5, 1}, 0.6));
}

// Units and scale are checked by the geometry registry against the declared specs (issue 28) before
// the builder reads the file.
TEST(MeshGeometry, BadFilesAreOneLineNamingTheFile) {
  EXPECT_NE(error("{type: mesh, file: open_box.stl}").find("open_box.stl: the mesh is not watertight (4 of"),
            std::string::npos);
  EXPECT_NE(error("{type: mesh, file: empty.stl}").find("empty.stl"), std::string::npos);
  EXPECT_NE(error("{type: mesh, file: broken.ply}").find("broken.ply"), std::string::npos);
  EXPECT_NE(error("{type: mesh, file: missing.stl}").find("missing.stl"), std::string::npos);
  EXPECT_NE(error("{type: mesh, file: cube.stl, units: furlong}").find("units 'furlong' is not a choice (expected one of m, cm, mm, in, ft)"), std::string::npos);
  EXPECT_NE(error("{type: mesh, file: cube.stl, scale: 0}").find("scale 0 is <= 0 (expected a number > 0)"), std::string::npos);
  EXPECT_NE(error("{type: mesh, file: open_box.stl}").find("(referenced from s.yaml:1)"), std::string::npos);
}

TEST(OctomapGeometry, BlockFillsItsVoxels) {
  const SolidWorld w = world("{type: octomap, file: block.bt}");
  ASSERT_EQ(w.size(), 1u);
  // The occupied voxels fill [0, 2]^3.
  EXPECT_FALSE(w.sphereFree({1, 1, 1}, 0.0));
  EXPECT_FALSE(w.sphereFree({2.5, 1, 1}, 0.6));
  EXPECT_TRUE(w.sphereFree({2.5, 1, 1}, 0.4));
  EXPECT_TRUE(w.sphereFree({-0.5, 1, 1}, 0.4));
  EXPECT_FALSE(w.segmentFree({-3, 1, 1}, {5, 1, 1}, 0.1));
  EXPECT_TRUE(w.segmentFree({-3, 1, 3}, {5, 1, 3}, 0.5));
}

TEST(OctomapGeometry, CorruptFileIsOneLine) {
  const std::string e = error("{type: octomap, file: corrupt.bt}");
  EXPECT_NE(e.find("corrupt.bt: the OctoMap cannot be read"), std::string::npos) << e;
  EXPECT_NE(error("{type: octomap, file: cube.stl}").find("cube.stl: the OctoMap cannot be read"), std::string::npos);
}

}  // namespace
}  // namespace swarmform::collision
