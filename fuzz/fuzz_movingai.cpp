// libFuzzer target: MovingAI .map and .scen (planners/movingai.h), and the same bytes as a .map
// through the movingai_map obstacle builder (collision/).
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "collision/geometry_registry.h"
#include "collision/yaml_entry_reader.h"
#include "fuzz/fuzz_util.h"
#include "planners/movingai.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputErrors([&] {
    std::istringstream in(text);
    const planners::OccupancyGrid g = planners::parseMovingAiMap(in, "fuzz.map");
    (void)g;
  });
  fuzz::expectOnlyInputErrors([&] {
    std::istringstream in(text);
    planners::parseMovingAiScenario(in, "fuzz.scen");
  });
  fuzz::expectOnlyInputErrors([&] {
    fuzz::writeFile("fuzz.map", data, size);
    YAML::Node node = YAML::Load("{type: movingai_map, file: fuzz.map, resolution: 0.5}");
    std::vector<collision::Obstacle> out;
    collision::buildObstacles(node, {"fuzz.yaml", fuzz::scratchDir().string(), "obstacles[0]"}, out);
  });
  return 0;
}
