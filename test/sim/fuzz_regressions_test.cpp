// Replays fuzz/regressions/fuzz_scenario/ through sim::loadScenarioFromString as the fuzz target does
// (relative paths under data/scenarios): only core::InputError may escape.
#include "test/common/fuzz_regressions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/scenario.h"

namespace swarmform::sim {
namespace {

TEST(FuzzRegressions, Scenario) {
  for (const std::filesystem::path& f : test::fuzzRegressionInputs("fuzz_scenario")) {
    const std::string text = test::fileBytes(f);
    if (text.find("plugins") != std::string::npos) continue;  // the target skips plugin loading too
    test::expectOnlyInputError(
        f, [&] { loadScenarioFromString(text, "fuzz.yaml", std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios"); });
  }
}

}  // namespace
}  // namespace swarmform::sim
