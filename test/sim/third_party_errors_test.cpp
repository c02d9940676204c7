// Scenario inputs that make yaml-cpp throw or return what a reader must refuse: a huge integer, a NaN
// written as text, invalid UTF-8, deep nesting, a truncated file, a --set path through a scalar. Each
// is one core::InputError line naming the scenario file (or the --set argument).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "sim/scenario.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

class ScenarioThirdPartyErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("scenario_third_party");
    base = test::minimalScenario(dir);
  }
  std::string error(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
      loadScenarioFromString(text, "test.yaml", dir.string(), overrides);
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      return msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
      return "";
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  std::string with(const std::string& from, const std::string& to) const {
    std::string s = base;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }
  std::filesystem::path dir;
  std::string base;
};

TEST_F(ScenarioThirdPartyErrors, HugeIntegers) {
  EXPECT_EQ(error(with("seed: 3", "seed: 99999999999999999999")),
            "test.yaml:2: seed = 99999999999999999999 is too large (expected a whole number below 9.2e18)");
  EXPECT_EQ(error(with("n: 12", "n: 1e999999999")),
            "test.yaml:9: swarm.n = '1e999999999' is not an integer (expected a whole number)");
}

TEST_F(ScenarioThirdPartyErrors, NumberOverflowAndNaNAsText) {
  // yaml-cpp refuses a double that overflows (a conversion failure) and reads .inf / .nan as values.
  EXPECT_EQ(error(with("dt: 0.01", "dt: 1e999999999")),
            "test.yaml:11: dt = '1e999999999' is not a number (expected a real number)");
  EXPECT_EQ(error(with("dt: 0.01", "dt: .inf")),
            "test.yaml:11: dt = '.inf' is not finite (expected a finite real number)");
  EXPECT_EQ(error(with("dt: 0.01", "dt: .nan")),
            "test.yaml:11: dt = '.nan' is not finite (expected a finite real number)");
  EXPECT_EQ(error(with("dt: 0.01", "dt: nan")), "test.yaml:11: dt = 'nan' is not a number (expected a real number)");
  EXPECT_EQ(error(with("[8, 8]", "[8, NaN]")),
            "test.yaml:6: start[1] = 'NaN' is not a number (expected a real number)");
}

TEST_F(ScenarioThirdPartyErrors, InvalidUtf8DeepNestingTruncation) {
  EXPECT_EQ(error(with("map: {bounds: [0, 0, 30, 30]}", "map: \xff\xfe")).rfind("test.yaml:3: map is not a mapping", 0),
            0u);
  // yaml-cpp's own message for nesting past its limit is "bad file".
  const std::string deep = error("name: " + std::string(5000, '[') + "\n");
  EXPECT_EQ(deep.rfind("test.yaml:", 0), 0u) << deep;
  EXPECT_NE(deep.find(": bad YAML: nesting reaches 500 levels"), std::string::npos) << deep;
  EXPECT_EQ(error(base.substr(0, base.find("swarm:"))), "test.yaml:1: missing key 'swarm' (expected swarm: {n: ...})");
  EXPECT_EQ(error(with("name: mini", "name: 'mini")).rfind("test.yaml:", 0), 0u);
}

// yaml-cpp throws BadSubscript for a key path through a scalar document; it is an input error of the file.
TEST_F(ScenarioThirdPartyErrors, OverridePathThroughAScalarDocument) {
  EXPECT_EQ(error("5\n", {"a.b=1"}).rfind("test.yaml", 0), 0u);
}

}  // namespace
}  // namespace swarmform::sim
