// libFuzzer target: image files (PGM P2/P5, PNG) through both decoders: the shape loader
// (formation::loadShapeImage) and the occupancy-image obstacle builder (collision/, ROS convention).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "formation/shape_raster.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string path = fuzz::writeFile("image.bin", data, size);
  fuzz::expectOnlyInputErrors([&] {
    const formation::ShapeRaster r = formation::loadShapeImage(path);
    if (r.black.size() != static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height)) __builtin_trap();
  });
  fuzz::expectOnlyInputErrors([&] {
    YAML::Node node = YAML::Load("{type: occupancy_image, image: image.bin, resolution: 0.5}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]"}, out);
  });
  return 0;
}
