// libFuzzer target: the positions CSV of `swarmform score` (x,y[,t] with a header row).
// The parser is internal to apps/cmd_score.cpp (an anonymous namespace), so this target compiles
// that file into itself; when the parser moves to sim/, this include becomes its header.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "apps/cmd_score.cpp"  // NOLINT(bugprone-suspicious-include)
#include "fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string path = fuzz::writeFile("positions.csv", data, size);
  for (const std::optional<double>& t : {std::optional<double>{}, std::optional<double>{1.0}}) {
    fuzz::expectOnlyInputErrors([&] {
      const std::vector<core::Vec2> pos = apps::readPositions(path, t);
      for (const core::Vec2& p : pos) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) __builtin_trap();  // the parser promises finite values
      }
    });
  }
  return 0;
}
