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

#include "collision/error.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {
namespace {

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string chunk(const std::string& type_and_data) {
  return be32(static_cast<std::uint32_t>(type_and_data.size() - 4)) + type_and_data + be32(crc32(type_and_data));
}

TEST(RegressionPngAlloc, HeaderOnlyOccupancyPngIsRefusedBeforeAllocating) {
  const std::string ihdr = "IHDR" + be32(20000) + be32(20000) + std::string("\x10\x06\x00\x00\x00", 5);
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  {
    std::ofstream out(dir / "swarmform_regression_occ.png", std::ios::binary);
    out << std::string("\x89PNG\r\n\x1a\n", 8) + chunk(ihdr) + chunk("IDAT") + chunk("IEND");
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
