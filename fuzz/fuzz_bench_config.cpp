// libFuzzer target: the benchmark configuration (benchmark::loadBenchConfig). The config is written next
// to a copy of the tiny test scenario so `file: tiny.yaml` entries resolve.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_util.h"
#include "benchmark/sweep_config.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  swarmform::fuzz::copyIntoScratch("test/fixtures/bench/tiny.yaml", "tiny.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("plugins") != std::string::npos) return 0;  // no dlopen of arbitrary paths
  const std::string path = swarmform::fuzz::writeFile("bench.yaml", data, size);
  swarmform::fuzz::expectOnlyInputErrors([&] { swarmform::benchmark::loadBenchConfig(path); });
  return 0;
}
