// libFuzzer target: a triangle mesh file ({type: mesh, file: m.<ext>}) through assimp, the
// watertight check and the 3D world; the first input byte picks the extension (STL, OBJ, PLY).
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
  const char* ext[] = {"stl", "obj", "ply"};
  const std::string name = std::string("m.") + ext[data[0] % 3];
  fuzz::writeFile(name, data + 1, size - 1);
  fuzz::expectOnlyInputErrors([&] {
    YAML::Node node = YAML::Load("{type: mesh, file: " + name + "}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]", 3, 0.0, 10.0}, out);
    collision::SolidWorld world;
    for (const collision::Obstacle& o : out) world.add(o);
    world.segmentFree({-1, -1, -1}, {2, 2, 2}, 0.1);
  });
  return 0;
}
