// Replays fuzz/regressions/fuzz_movingai/ through the MovingAI .map and .scen parsers, as the fuzz
// target does: only core::InputError may escape.
#include "test/common/fuzz_regressions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "planners/movingai.h"

namespace swarmform::planners {
namespace {

TEST(FuzzRegressions, MovingAi) {
  for (const std::filesystem::path& f : test::fuzzRegressionInputs("fuzz_movingai")) {
    const std::string text = test::fileBytes(f);
    test::expectOnlyInputError(f, [&] {
      std::istringstream in(text);
      (void)parseMovingAiMap(in, "fuzz.map");
    });
    test::expectOnlyInputError(f, [&] {
      std::istringstream in(text);
      (void)parseMovingAiScenario(in, "fuzz.scen");
    });
  }
}

}  // namespace
}  // namespace swarmform::planners
