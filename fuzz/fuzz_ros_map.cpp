// libFuzzer target: the ROS map_server YAML ({type: ros_map, file: map.yaml}); its `image:` key
// normally names the seed image copied next to it.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  swarmform::fuzz::copyIntoScratch("test/fixtures/collision/grid.pgm", "grid.pgm");
  swarmform::fuzz::copyIntoScratch("test/fixtures/collision/grid.png", "grid.png");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  fuzz::writeFile("map.yaml", data, size);
  fuzz::expectOnlyInputErrors([&] {
    YAML::Node node = YAML::Load("{type: ros_map, file: map.yaml}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]"}, out);
  });
  return 0;
}
