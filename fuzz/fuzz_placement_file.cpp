// libFuzzer target: the positions CSV of `swarm.placement: {type: file}` (sim/placement_file.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_util.h"
#include "sim/placement_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string path = fuzz::writeFile("placement.csv", data, size);
  for (std::size_t n : {std::size_t{1}, std::size_t{3}}) {
    fuzz::expectOnlyInputErrors([&] {
      const std::vector<core::Vec2> pos = sim::readPlacementFile(path, n, 0.2);
      if (pos.size() != n) __builtin_trap();  // the reader promises exactly n rows
      for (const core::Vec2& p : pos) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) __builtin_trap();  // and finite values
      }
    });
  }
  return 0;
}
