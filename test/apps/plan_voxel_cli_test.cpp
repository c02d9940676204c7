// `swarmform plan --scen FILE.3dscen`: the 2D --scen CSV with start_z and goal_z added, --first K
// in 2D and 3D, and bad 3D input as one error line, exit 2, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"
#include "sim/sim_fixtures.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;

const std::string kMaps = SWARMFORM_SOURCE_DIR "/data/maps/";

CliResult run(const std::string& args) {
  return swarmform::test::runSwarmform(args, swarmform::test::tempDir("plan_voxel_io"));
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(PlanVoxelCli, ScenCsvAddsZAndMatchesTheFixture) {
  const CliResult r = run("plan --scen '" + kMaps + "floor4.3dmap.3dscen'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "index,start_x,start_y,start_z,goal_x,goal_y,goal_z,optimal,length,status,time_s");
  EXPECT_EQ(lines(r.out), 5u);
  // Row 1: (0,0,0) -> (0,0,3) through the hole, 5 sqrt 2 + 2 + sqrt 3 = 10.80311862.
  EXPECT_NE(r.out.find("\n1,0,0,0,0,0,3,10.80311862,10.80311862,exact,"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("matched 4/4 optimal lengths"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
}

TEST(PlanVoxelCli, FirstSolvesOnlyTheFirstK) {
  const CliResult r3 = run("plan --scen '" + kMaps + "floor4.3dmap.3dscen' --first 2");
  ASSERT_EQ(r3.code, 0) << r3.err;
  EXPECT_EQ(lines(r3.out), 3u) << r3.out;
  EXPECT_NE(r3.err.find("matched 2/2"), std::string::npos) << r3.err;
  const CliResult r2 = run("plan --scen '" + kMaps + "rooms64.map.scen' --first 3");
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(lines(r2.out), 4u) << r2.out;
  EXPECT_NE(r2.err.find("matched 3/3"), std::string::npos) << r2.err;
  // More than there are: all of them.
  EXPECT_NE(run("plan --scen '" + kMaps + "floor4.3dmap.3dscen' --first 99").err.find("matched 4/4"),
            std::string::npos);
  const CliResult zero = run("plan --scen '" + kMaps + "floor4.3dmap.3dscen' --first 0");
  EXPECT_EQ(zero.code, 2);
  EXPECT_EQ(lines(zero.err), 1u) << zero.err;
  const CliResult map_form = run("plan --map '" + kMaps + "rooms64.map' --start 1,1 --goal 2,2 --first 1");
  EXPECT_EQ(map_form.code, 2);
  EXPECT_NE(map_form.err.find("error: --first: does not apply to this form"), std::string::npos) << map_form.err;
}

TEST(PlanVoxelCli, BadVoxelInputIsOneLineExitTwoNothingWritten) {
  const fs::path dir = swarmform::test::tempDir("plan_voxel_bad");
  write(dir / "out.3dmap", "voxel 4 4 4\n0 0 0\n4 1 1\n");
  write(dir / "ok.3dmap", "voxel 4 4 4\n1 1 1\n");
  write(dir / "huge.3dmap", "voxel 896 390 2550\n");
  auto scen = [&](const std::string& name, const std::string& map, const std::string& row) {
    write(dir / name, "version 1\n" + map + "\n" + row + "\n");
    return "'" + (dir / name).string() + "'";
  };
  const std::string csv = (dir / "r.csv").string();
  struct Case {
    std::string args, message;
  } cases[] = {
      {scen("a.3dscen", "out.3dmap", "0 1 0 3 3 3 5 1"), "out.3dmap:3: voxel 4 1 1 is outside the header's 4 x 4 x 4"},
      {scen("b.3dscen", "huge.3dmap", "0 1 0 3 3 3 5 1"),
       "huge.3dmap:1: voxel grid of 896 x 390 x 2550 = 891072000 voxels needs 12.48 GB to plan (limit 2.00 GB)"},
      {scen("c.3dscen", "ok.3dmap", "1 1 1 3 3 3 5 1"), "c.3dscen:3: start voxel (1, 1, 1) is blocked"},
      {scen("d.3dscen", "ok.3dmap", "0 0 0 3 3 9 5 1"), "d.3dscen:3: goal voxel (3, 3, 9) is outside the 4 x 4 x 4"},
      {scen("e.3dscen", "ok.3dmap", "0 0 0 3 3 3"), "e.3dscen:3: 6 fields in '0 0 0 3 3 3'"},
      {scen("f.3dscen", "ok.3dmap", "0 0 0 3 3 3 5 1") + " --planner rrt_star", "--planner rrt_star: does not plan"},
      {scen("g.3dscen", "missing.3dmap", "0 0 0 3 3 3 5 1"), "cannot find the map 'missing.3dmap'"},
  };
  for (const Case& c : cases) {
    const CliResult r = run("plan --scen " + c.args + " --out '" + csv + "'");
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(csv)) << c.args;
  }
}

}  // namespace
