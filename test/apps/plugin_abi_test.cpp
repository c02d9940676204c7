// The one plugin mechanism through the CLI (issue 28): a library built for another plugin ABI is
// refused with one line naming it and both versions; a geometry plugin's declared ranges are checked
// by the registry before its builder runs; `list` names each type's origin; --plugin finds a bare
// name in SWARMFORM_PLUGIN_PATH.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;

const std::string kFixtures = SWARMFORM_BINARY_DIR "/examples/test_plugins";
std::string fixture(const std::string& name) { return kFixtures + "/lib" + name + "_plugin.so"; }

CliResult run(const std::string& args) {
  return swarmform::test::runSwarmform(args, swarmform::test::tempDir("plugin_abi_io"));
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(PluginAbi, AnotherAbiVersionIsRefusedWithOneLine) {
  const std::string lib = fixture("abi_mismatch");
  ASSERT_TRUE(fs::exists(lib)) << lib;
  const CliResult r = run("--plugin '" + lib + "' list geometries");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err, "error: plugin " + lib +
                       ": built for plugin ABI version 1, this swarmform has version 2 (rebuild the plugin against "
                       "this swarmform's headers)\n");
  EXPECT_EQ(r.out, "");  // refused before its entry function could register anything
}

TEST(PluginAbi, AGeometryPluginsOutOfRangeKeyGetsTheRegistrysError) {
  const fs::path dir = swarmform::test::tempDir("plugin_abi_range");
  std::string text = swarmform::test::minimalScenario(dir);
  // Line 5 is the first obstacle entry; side 9 is outside the declared [0.5, 4].
  text.replace(text.find("  - {type: point, position: [15, 12]}"), 37,
               "  - {type: checked_square, center: [15, 12], side: 9}");
  swarmform::test::writeText(dir / "range.yaml", text);
  const CliResult r = run("--plugin '" + fixture("checking_geometry") + "' plan '" + (dir / "range.yaml").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("range.yaml:5: obstacles[0] (checked_square): side 9 is out of range [0.5, 4] (expected a "
                       "number in [0.5, 4])"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("the plugin's own check"), std::string::npos) << r.err;
  // In range it builds and plans.
  text.replace(text.find("side: 9"), 7, "side: 2");
  swarmform::test::writeText(dir / "ok.yaml", text);
  const CliResult ok = run("--plugin '" + fixture("checking_geometry") + "' plan '" + (dir / "ok.yaml").string() + "'");
  EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST(PluginAbi, ListNamesEachTypesOrigin) {
  const std::string lib = fixture("checking_geometry");
  const CliResult text = run("--plugin '" + lib + "' list geometries");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("checked_square\n  test only: an axis-aligned square, side in [0.5, 4]\n  origin: plugin " +
                          lib + "\n"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("box\n  a rectangle, axis-aligned or rotated by angle about its centre\n  origin: built-in\n"),
            std::string::npos)
      << text.out;
  const CliResult json = run("--plugin '" + lib + "' list geometries --json");
  ASSERT_EQ(json.code, 0) << json.err;
  std::size_t plugin = 0, builtin = 0;
  for (const auto& g : nlohmann::json::parse(json.out)) {
    if (g["id"] == "checked_square") {
      EXPECT_EQ(g["origin"], lib);
      ++plugin;
    }
    if (g["origin"] == "built-in") ++builtin;
  }
  EXPECT_EQ(plugin, 1u);
  EXPECT_EQ(builtin, 10u);  // point circle box polygon polyline ellipse occupancy_image ros_map geojson movingai_map
  // The version-1 planner plugin's type is its file's too.
  const std::string legacy = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";
  const CliResult planners = run("--plugin '" + legacy + "' list planners");
  ASSERT_EQ(planners.code, 0) << planners.err;
  EXPECT_NE(planners.out.find("capabilities: deterministic\n  origin: plugin " + legacy + "\n"), std::string::npos)
      << planners.out;
}

TEST(PluginAbi, ABareNameIsFoundInTheSearchPath) {
  ::setenv("SWARMFORM_PLUGIN_PATH", ("/nonexistent:" + kFixtures).c_str(), 1);
  const CliResult r = run("--plugin checking_geometry_plugin list geometries");
  ::unsetenv("SWARMFORM_PLUGIN_PATH");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("origin: plugin " + kFixtures + "/libchecking_geometry_plugin.so"), std::string::npos) << r.out;
  // Not on the path: the name as given, and the loader's one-line error.
  const CliResult missing = run("--plugin checking_geometry_plugin list geometries");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(lines(missing.err), 1u) << missing.err;
  EXPECT_NE(missing.err.find("plugin checking_geometry_plugin: cannot load"), std::string::npos) << missing.err;
}

}  // namespace
