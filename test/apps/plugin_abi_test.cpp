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
#include <sstream>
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
      EXPECT_EQ(g["dimensions"], "2D, 3D extruded");  // a plugin geometry is 2D unless it declares kSolid
      ++plugin;
    }
    if (g["origin"] == "built-in") ++builtin;
  }
  EXPECT_EQ(plugin, 1u);
  // point circle box polygon polyline ellipse occupancy_image ros_map geojson movingai_map, and the 3D
  // ones: sphere cuboid cylinder capsule cone polyhedron mesh octomap
  EXPECT_EQ(builtin, 18u);
  // The version-1 planner plugin's type is its file's too.
  const std::string legacy = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";
  const CliResult planners = run("--plugin '" + legacy + "' list planners");
  ASSERT_EQ(planners.code, 0) << planners.err;
  EXPECT_NE(planners.out.find("capabilities: deterministic\n  dimensions: 2D\n  origin: plugin " + legacy + "\n"), std::string::npos)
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

namespace {

// The minimal scenario (12 agents) with the fixture's shape source instead of the image.
std::string blockScenario(const fs::path& dir, const std::string& cells) {
  std::string text = swarmform::test::minimalScenario(dir);
  text.replace(text.find("shape:\n  file: square.pgm\n"), 26, "shape:\n  type: test_block\n  cells: " + cells + "\n");
  return text + "success: {entering: 0, coverage: 0}\n";
}

TEST(PluginAbi, APluginMetricIsAColumnOfEveryOutputAndAShapeSourceMakesTheShape) {
  const std::string lib = fixture("metric_shape");
  const fs::path dir = swarmform::test::tempDir("plugin_abi_metric");
  swarmform::test::writeText(dir / "block.yaml", blockScenario(dir, "16"));
  const CliResult go = run("--plugin '" + lib + "' run '" + (dir / "block.yaml").string() +
                           "' --quiet --no-figures --force --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(go.code, 0) << go.err;
  // metrics.csv: the column after the built-in ones; 12 agents in every recorded state.
  std::istringstream csv(swarmform::test::slurp(dir / "out" / "metrics.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,coverage,entering,uniformity,polarisation,min_separation,agents_seen");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(line.substr(line.rfind(',') + 1), "12.000000") << line;
    ++rows;
  }
  EXPECT_GT(rows, 1u);
  const auto summary = nlohmann::json::parse(swarmform::test::slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["final"]["agents_seen"], 12.0);

  // A bench: runs.csv's final_agents_seen, and the tables' column.
  swarmform::test::writeText(dir / "bench.yaml",
                             "name: metric\nseeds: \"1-2\"\nplanners:\n  astar: {type: grid_astar}\nscenarios:\n"
                             "  - file: block.yaml\n    time_limit_s: 0.5\n");
  const CliResult bench =
      run("--plugin '" + lib + "' bench '" + (dir / "bench.yaml").string() + "' --quiet --out '" +
          (dir / "bench").string() + "'");
  ASSERT_EQ(bench.code, 0) << bench.err;
  std::istringstream runs(swarmform::test::slurp(dir / "bench" / "runs.csv"));
  std::getline(runs, line);
  EXPECT_NE(line.find(",sim_wall_s,final_agents_seen,error"), std::string::npos) << line;
  std::size_t bench_rows = 0;
  while (std::getline(runs, line)) {
    EXPECT_NE(line.find(",12,"), std::string::npos) << line;  // formatNumber(12) before the empty error
    ++bench_rows;
  }
  EXPECT_EQ(bench_rows, 2u);
  EXPECT_NE(swarmform::test::slurp(dir / "bench" / "summary.csv").find("final_agents_seen_median"), std::string::npos);
  EXPECT_NE(swarmform::test::slurp(dir / "bench" / "summary.md").find("| agents_seen |"), std::string::npos);
}

TEST(PluginAbi, AShapeSourcesParametersAreCheckedByTheRegistry) {
  const std::string lib = fixture("metric_shape");
  const fs::path dir = swarmform::test::tempDir("plugin_abi_shape");
  swarmform::test::writeText(dir / "tiny.yaml", blockScenario(dir, "1"));
  const CliResult r = run("--plugin '" + lib + "' plan '" + (dir / "tiny.yaml").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  // Line 14 is `type: test_block` (the minimal scenario's shape: is line 13).
  EXPECT_NE(r.err.find("tiny.yaml:14: shape source 'test_block': parameter 'cells' = 1 is out of range [2, 100]"),
            std::string::npos)
      << r.err;
  swarmform::test::writeText(dir / "half.yaml", blockScenario(dir, "2.5"));
  const CliResult half = run("--plugin '" + lib + "' plan '" + (dir / "half.yaml").string() + "'");
  EXPECT_EQ(half.code, 2);
  EXPECT_NE(half.err.find("parameter 'cells' = 2.5 is not an integer"), std::string::npos) << half.err;
  // Without the plugin the type is unknown, and the message says where to look.
  const CliResult unknown = run("plan '" + (dir / "tiny.yaml").string() + "'");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("tiny.yaml:14: unknown shape source 'test_block' (expected one of none"),
            std::string::npos)
      << unknown.err;
}

}  // namespace
