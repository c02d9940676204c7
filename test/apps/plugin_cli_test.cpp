// Scenario plugins through the CLI: the loader records the paths, the executable loads them (each
// library once, however it is named), and a library that cannot load is a one-line file:line error.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;

const std::string kExample = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";

CliResult run(const std::string& args) {
  return swarmform::test::runSwarmform(args, swarmform::test::tempDir("plugin_cli_io"));
}

TEST(PluginCli, AScenarioPluginNamedTwiceLoadsOnce) {
  if (!fs::exists(kExample)) GTEST_SKIP() << "examples not built";
  const fs::path dir = swarmform::test::tempDir("plugin_cli");
  // The same library by two spellings in the scenario, and once more with --plugin.
  const std::string twice = SWARMFORM_BINARY_DIR "/examples/../examples/libexample_plugin.so";
  std::string text = swarmform::test::minimalScenario(dir);
  text.replace(text.find("  id: astar\n"), 12, "  id: vis\n  instances: {vis: {type: example_visibility}}\n");
  swarmform::test::writeText(dir / "two.yaml", text + "plugins: ['" + kExample + "', '" + twice +
                                                  "']\nsuccess: {entering: 0, coverage: 0}\n");
  const CliResult plan = run("--plugin '" + kExample + "' plan '" + (dir / "two.yaml").string() + "'");
  EXPECT_EQ(plan.code, 0) << plan.err;
  EXPECT_NE(plan.out.find("vis (example_visibility)"), std::string::npos) << plan.out;
  const CliResult go =
      run("run '" + (dir / "two.yaml").string() + "' --quiet --no-figures --force --out '" + (dir / "out").string() +
          "'");
  EXPECT_EQ(go.code, 0) << go.err;
}

TEST(PluginCli, APluginThatCannotLoadIsAnInputError) {
  const fs::path dir = swarmform::test::tempDir("plugin_cli_bad");
  swarmform::test::writeText(dir / "bad.yaml", swarmform::test::minimalScenario(dir) + "plugins: [absent.so]\n");
  for (const char* command : {"plan", "run"}) {
    const CliResult r =
        run(std::string(command) + " '" + (dir / "bad.yaml").string() + "' --out '" + (dir / "out").string() + "'");
    EXPECT_EQ(r.code, 2) << command;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex("^error: .*bad\\.yaml:18: plugin .*absent\\.so: cannot load")))
        << r.err;
  }
}

}  // namespace
