// libFuzzer target: an OctoMap file ({type: octomap, file: t.<ext>}) through OctoMap's readers and
// FCL's octree; the first input byte picks .bt (binary) or .ot (full).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/solid_world.h"
#include "collision/yaml_entry_reader.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  if (size == 0) return 0;
  const std::string name = data[0] % 2 ? "t.ot" : "t.bt";
  fuzz::writeFile(name, data + 1, size - 1);
  fuzz::expectOnlyInputErrors([&] {
    YAML::Node node = YAML::Load("{type: octomap, file: " + name + "}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]", 3, 0.0, 10.0}, out);
    collision::SolidWorld world;
    for (const collision::Obstacle& o : out) world.add(o);
    world.sphereFree({1, 1, 1}, 0.5);
  });
  return 0;
}
