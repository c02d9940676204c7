// libFuzzer target: what `swarmform replay DIR...` reads from each run folder's replay.html
// (report::extractReplayData): the run data between the page's markers, which must be one JSON
// object of the replay format. The only exception allowed is core::InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_util.h"
#include "report/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputErrors([&] { (void)report::extractReplayData(text, "replay.html"); });
  return 0;
}
