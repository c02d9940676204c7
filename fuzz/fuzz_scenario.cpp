// libFuzzer target: scenario YAML (sim::loadScenarioFromString), relative paths resolved against
// data/scenarios/ so the seed corpus's shape files are found.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_util.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A scenario may name planner plugins (dlopen): not something to fuzz.
  if (text.find("plugins") != std::string::npos) return 0;
  swarmform::fuzz::expectOnlyInputErrors([&] {
    swarmform::sim::loadScenarioFromString(text, "fuzz.yaml", std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios");
  });
  return 0;
}
