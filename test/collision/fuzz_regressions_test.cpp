// Replays fuzz/regressions/{fuzz_geojson,fuzz_ros_map,fuzz_image,fuzz_movingai}/ through the obstacle
// builders the fuzz targets call (collision::buildObstacles), then into a world as fuzz_geojson does:
// only core::InputError may escape.
#include "test/common/fuzz_regressions.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "collision/world.h"

namespace swarmform::collision {
namespace {

namespace fs = std::filesystem;

std::vector<Obstacle> build(const std::string& yaml, const fs::path& base) {
  std::vector<Obstacle> out;
  buildObstacles(YAML::Load(yaml), {"fuzz.yaml", base.string(), "obstacles[0]"}, out);
  return out;
}

// A quoted YAML scalar holding `p`.
std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(FuzzRegressions, GeoJson) {
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_geojson")) {
    test::expectOnlyInputError(f, [&] {
      ObstacleWorld world;
      for (Obstacle& o : build("{type: geojson, file: " + quoted(f) + "}", f.parent_path())) world.add(std::move(o));
      (void)world.discFree({0.5, 0.5}, 0.2);
    });
  }
}

TEST(FuzzRegressions, RosMap) {
  // The map file names grid.pgm / grid.png next to it, as in the fuzz target's scratch folder.
  const fs::path dir = fs::temp_directory_path() / "swarmform_fuzz_regressions_ros";
  fs::create_directories(dir);
  for (const char* image : {"grid.pgm", "grid.png"})
    fs::copy_file(std::string(SWARMFORM_TEST_DATA) + "/collision/" + image, dir / image,
                  fs::copy_options::overwrite_existing);
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_ros_map")) {
    fs::copy_file(f, dir / "map.yaml", fs::copy_options::overwrite_existing);
    test::expectOnlyInputError(f, [&] { build("{type: ros_map, file: map.yaml}", dir); });
  }
  fs::remove_all(dir);
}

TEST(FuzzRegressions, OccupancyImage) {
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_image"))
    test::expectOnlyInputError(
        f, [&] { build("{type: occupancy_image, image: " + quoted(f) + ", resolution: 0.5}", f.parent_path()); });
}

TEST(FuzzRegressions, MovingAiMapBuilder) {
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_movingai"))
    test::expectOnlyInputError(
        f, [&] { build("{type: movingai_map, file: " + quoted(f) + ", resolution: 0.5}", f.parent_path()); });
}

// The replay is not vacuous: the GeoJSON number overflow of issue 19 is among the inputs.
TEST(FuzzRegressions, GeoJsonOverflowIsKept) {
  bool found = false;
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_geojson"))
    found = found || test::fileBytes(f).find("1e999999999") != std::string::npos;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace swarmform::collision
