// Inputs that make the loaders' libraries throw (nlohmann::json, yaml-cpp, the image decoder): number
// overflow, NaN written as text, invalid UTF-8, deep nesting, a truncated file. Each must come out as
// one core::InputError line that starts with the file it is about.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "collision/world.h"
#include "core/error.h"

namespace swarmform::collision {
namespace {

namespace fs = std::filesystem;

class ThirdPartyErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarmform_third_party_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    fs::copy_file(std::string(SWARMFORM_TEST_DATA) + "/collision/grid.pgm", dir_ / "grid.pgm",
                  fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return (dir_ / name).string();
  }

  // Builds `yaml` (an obstacle entry of scen.yaml, paths relative to the scratch folder); expects one
  // InputError line starting with `file_prefix` and containing every fragment.
  void expectError(const std::string& yaml, const std::string& file_prefix,
                   std::initializer_list<std::string> fragments) {
    std::vector<Obstacle> out;
    try {
      buildObstacles(YAML::Load(yaml), {"scen.yaml", dir_.string(), "obstacles[0]"}, out);
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_EQ(msg.rfind(file_prefix, 0), 0u) << "'" << file_prefix << "' does not start: " << msg;
      for (const std::string& f : fragments)
        EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
    }
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(ThirdPartyErrors, GeoJsonNumberOverflowNamesFileAndLine) {
  write("big.geojson",
        "{\"type\": \"FeatureCollection\", \"features\": [\n"
        "  {\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\",\n"
        "   \"coordinates\": [1e999999999, 2]}}]}\n");
  expectError("{type: geojson, file: big.geojson}", path("big.geojson") + ":3: ",
              {"number overflow parsing '1e999999999'", "referenced from scen.yaml:1", "range of a double"});
  // A huge negative number and an integer beyond a double's range are the same overflow.
  write("neg.geojson", "{\"type\": \"FeatureCollection\", \"features\": [-1e400]}");
  expectError("{type: geojson, file: neg.geojson}", path("neg.geojson") + ":1: ", {"number overflow"});
  write("int.geojson", "{\"type\": \"FeatureCollection\", \"features\": [1" + std::string(400, '0') + "]}");
  expectError("{type: geojson, file: int.geojson}", path("int.geojson") + ":1: ", {"number overflow"});
}

TEST_F(ThirdPartyErrors, GeoJsonNaNInvalidUtf8DeepNestingTruncation) {
  write("nan.geojson", "{\"type\": \"FeatureCollection\", \"features\": [NaN]}");
  expectError("{type: geojson, file: nan.geojson}", path("nan.geojson") + ": ", {"not valid JSON"});
  write("utf8.geojson", "{\"type\": \"FeatureCollection\", \"features\": [], \"name\": \"\xff\xfe\"}");
  expectError("{type: geojson, file: utf8.geojson}", path("utf8.geojson") + ": ", {"not valid JSON"});
  write("deep.geojson",
        "{\"type\": \"FeatureCollection\", \"features\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  expectError("{type: geojson, file: deep.geojson}", path("deep.geojson") + ": ", {"features[0]", "not a Feature"});
  write("cut.geojson", "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Fea");
  expectError("{type: geojson, file: cut.geojson}", path("cut.geojson") + ": ", {"not valid JSON"});
}

TEST_F(ThirdPartyErrors, GeoJsonMembersOfTheWrongType) {
  // json::value("type", "") throws type_error for a non-string member: no longer reaches the caller.
  write("type.geojson", "{\"type\": 5, \"features\": []}");
  expectError("{type: geojson, file: type.geojson}", path("type.geojson") + ": ", {"not a GeoJSON FeatureCollection"});
  write("ftype.geojson", "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": [1]}]}");
  expectError("{type: geojson, file: ftype.geojson}", path("ftype.geojson") + ": ", {"features[0]", "not a Feature"});
  // A deeply nested id is named by its type (dumping it would recurse once per level).
  write("id.geojson", "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", \"id\": " +
                          std::string(50000, '[') + std::string(50000, ']') + "}]}");
  expectError("{type: geojson, file: id.geojson}", path("id.geojson") + ": ", {"features[0] (id array)", "geometry"});
}

TEST_F(ThirdPartyErrors, RosMapYamlOverflowNaNUtf8NestingTruncation) {
  write("huge.yaml", "image: grid.pgm\nresolution: 1e999999999\n");
  expectError("{type: ros_map, file: huge.yaml}",
              path("huge.yaml") + ":2: ", {"'resolution' is '1e999999999'", "a number"});
  write("bigint.yaml", "image: grid.pgm\nresolution: 0.5\nnegate: 99999999999999999999999\n");
  expectError("{type: ros_map, file: bigint.yaml}", path("bigint.yaml") + ":3: ", {"'negate'", "true or false"});
  write("nan.yaml", "image: grid.pgm\nresolution: .nan\n");
  expectError("{type: ros_map, file: nan.yaml}", path("nan.yaml") + ":2: ", {"'.nan'", "finite"});
  write("nantext.yaml", "image: grid.pgm\nresolution: nan\n");
  expectError("{type: ros_map, file: nantext.yaml}", path("nantext.yaml") + ":2: ", {"'nan'", "number"});
  write("utf8.yaml", "image: grid.pgm\nresolution: \xff\xfe\n");
  expectError("{type: ros_map, file: utf8.yaml}", path("utf8.yaml"), {"resolution"});
  write("deep.yaml", "image: " + std::string(5000, '[') + "\n");
  // yaml-cpp's own message for this is "bad file".
  expectError("{type: ros_map, file: deep.yaml}", path("deep.yaml") + ":",
              {"YAML syntax error: nesting reaches 500 levels"});
  write("cut.yaml", "image: grid.pgm\nresolution: [0.5");
  expectError("{type: ros_map, file: cut.yaml}", path("cut.yaml"), {"YAML"});
}

TEST_F(ThirdPartyErrors, PgmHeaderNumberOverflow) {
  write("wide.pgm", "P2\n99999999999999999999 2\n255\n0 0\n");
  expectError("{type: occupancy_image, image: wide.pgm, resolution: 0.5}", path("wide.pgm") + ": ",
              {"PGM width 9999", "out of range", "referenced from scen.yaml:1"});
  write("maxval.pgm", "P5 2 2 4294967296\n");
  expectError("{type: occupancy_image, image: maxval.pgm, resolution: 0.5}", path("maxval.pgm") + ": ",
              {"PGM maxval 4294967296 out of range"});
  write("cut.pgm", "P5 4 4 255\n\x01\x02");
  expectError("{type: occupancy_image, image: cut.pgm, resolution: 0.5}", path("cut.pgm") + ": ", {"truncated PGM"});
}

}  // namespace
}  // namespace swarmform::collision
