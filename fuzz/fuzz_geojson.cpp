// libFuzzer target: GeoJSON obstacles through the registry ({type: geojson, file: ...}), then the
// obstacles into a world and one query, so bad geometry that parses is caught too.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/world.h"
#include "collision/yaml_entry_reader.h"
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  fuzz::writeFile("fuzz.geojson", data, size);
  fuzz::expectOnlyInputErrors([&] {
    YAML::Node node = YAML::Load("{type: geojson, file: fuzz.geojson}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]"}, out);
    if (out.size() > 64) return;  // keep each input cheap
    collision::ObstacleWorld world;
    for (collision::Obstacle& o : out) world.add(std::move(o));
    (void)world.discFree({0.5, 0.5}, 0.2);
  });
  return 0;
}
