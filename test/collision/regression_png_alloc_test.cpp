// Regression (issue 7): a 57-byte PNG whose IHDR claims 20000 x 20000 16-bit RGBA pixels (inside the
// 20000-pixel side limit) makes the occupancy-image decoder (build::readGrayImage) allocate
// 20000 * 20000 * 8 bytes = 3.2 GB before libpng reports the missing data (measured: std::bad_alloc
// under `ulimit -v 1500000`). It must be refused from the header and the file size (deflate cannot
// exceed 1032:1). Fixed in the one image decoder, collision/image_decode.cpp (pngTooSmallForHeader),
// which the occupancy and the shape loaders share.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "core/error.h"
#include "test/common/png_bytes.h"

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

TEST(RegressionPngAlloc, HeaderOnlyOccupancyPngIsRefusedBeforeAllocating) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  {
    std::ofstream out(dir / "swarmform_regression_occ.png", std::ios::binary);
    out << test::headerOnlyPng(20000, 20000, 16, 6);  // 16-bit RGBA
  }
  const YAML::Node node = YAML::Load("{type: occupancy_image, image: swarmform_regression_occ.png, resolution: 0.01}");
  std::vector<Obstacle> out;
  try {
    buildObstacles(node, {"scenario.yaml", dir.string(), "obstacles[0]"}, out);
    FAIL() << "a header-only PNG loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir / "swarmform_regression_occ.png");
}

}  // namespace
}  // namespace swarmform::collision
