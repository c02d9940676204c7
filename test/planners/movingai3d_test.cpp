// MovingAI 3D .3dmap / .3dscen reading, and voxel A* reproducing the optima of the bundled fixture
// data/maps/floor4.3dmap (4 x 4 x 4, the z = 1 layer blocked but for (3, 3, 1); optima worked by
// hand in its .3dscen and below).
#include "planners/movingai3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "planners/grid_astar.h"

namespace swarmform::planners {
namespace {

const std::string kMap = SWARMFORM_SOURCE_DIR "/data/maps/floor4.3dmap";
const std::string kScen = SWARMFORM_SOURCE_DIR "/data/maps/floor4.3dmap.3dscen";

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string mapError(const std::string& text) {
  return errorOf([&] {
    std::istringstream in(text);
    parseMovingAi3dMap(in, "m.3dmap");
  });
}
std::string scenError(const std::string& text) {
  return errorOf([&] {
    std::istringstream in(text);
    parseMovingAi3dScenario(in, "s.3dscen");
  });
}

TEST(MovingAi3d, ReadsTheFixtureMap) {
  const VoxelGrid g = loadMovingAi3dMap(kMap);
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 4);
  EXPECT_EQ(g.depth, 4);
  int blocked = 0;
  for (auto b : g.blocked) blocked += b;
  EXPECT_EQ(blocked, 15);
  EXPECT_TRUE(g.isBlocked(0, 0, 1));
  EXPECT_FALSE(g.isBlocked(3, 3, 1));
  EXPECT_FALSE(g.isBlocked(0, 0, 0));
}

TEST(MovingAi3d, FixtureOptimaByHand) {
  const MovingAi3dScenario scen = loadMovingAi3dScenario(kScen);
  const VoxelGrid g = loadMovingAi3dMap(kMap);
  checkMovingAi3dProblems(scen, g, kScen);
  EXPECT_EQ(scen.map, "floor4.3dmap");
  ASSERT_EQ(scen.problems.size(), 4u);
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0);
  // (0,0,0) -> (3,3,0): three face diagonals. (0,0,0) -> (0,0,3): 3 sqrt 2 to (3,3,0), straight up
  // twice through the hole (a diagonal through it would span blocked voxels of the layer), then
  // (3,3,2) -> (0,0,3) in the free top: sqrt 3 + 2 sqrt 2. (1,2,3) -> (3,0,2): sqrt 3 + sqrt 2.
  const double want[4] = {3 * s2, 5 * s2 + 2 + s3, s3 + s2, 0.0};
  VoxelAStar astar;
  for (int i = 0; i < 4; ++i) {
    const MovingAi3dProblem& p = scen.problems[i];
    EXPECT_NEAR(p.optimal, want[i], 1e-8) << i;
    const VoxelSearchResult r = astar.search(g, p.start, p.goal);
    ASSERT_EQ(r.status, GridSearchStatus::kFound) << i;
    EXPECT_NEAR(r.cost, p.optimal, 1e-8) << i;
  }
  EXPECT_EQ(scen.problems[1].line, 4);
}

TEST(MovingAi3d, MapErrorsNameTheLine) {
  EXPECT_EQ(mapError(""), "m.3dmap:1: empty voxel map (expected 'voxel X Y Z')");
  EXPECT_EQ(mapError("voxels 4 4 4\n"), "m.3dmap:1: 'voxels 4 4 4' is not a voxel map header (expected 'voxel X Y Z')");
  EXPECT_EQ(mapError("voxel 4 4\n"), "m.3dmap:1: 'voxel 4 4' is not a voxel map header (expected 'voxel X Y Z')");
  EXPECT_EQ(mapError("voxel 4 x 4\n"), "m.3dmap:1: size Y 'x' is not an integer");
  EXPECT_EQ(mapError("voxel 4 0 4\n"),
            "m.3dmap:1: size Y 0 is not positive (expected voxel X Y Z with X, Y, Z >= 1)");
  EXPECT_EQ(mapError("voxel 4 4 4\n0 0 0\n\n1 2\n"),
            "m.3dmap:4: '1 2' is not a voxel (expected three integers 'x y z')");
  EXPECT_EQ(mapError("voxel 4 4 4\n1 2 z\n"), "m.3dmap:2: '1 2 z' is not a voxel (expected three integers 'x y z')");
  EXPECT_EQ(mapError("voxel 4 4 4\n0 0 0\n1 4 0\n"),
            "m.3dmap:3: voxel 1 4 0 is outside the header's 4 x 4 x 4 (expected y from 0 to 3)");
  EXPECT_EQ(mapError("voxel 4 4 4\n-1 0 0\n"),
            "m.3dmap:2: voxel -1 0 0 is outside the header's 4 x 4 x 4 (expected x from 0 to 3)");
  // Too large for memory: refused from the header, nothing allocated.
  EXPECT_EQ(mapError("voxel 100000 100000 100000\n"),
            "m.3dmap:1: voxel grid of 100000 x 100000 x 100000 = 1000000000000000 voxels needs 14000000.00 GB to "
            "plan (limit 2.00 GB)");
  // Windows line ends and tabs are fine.
  std::istringstream in("voxel 2 2 2\r\n1\t1 1\r\n");
  EXPECT_TRUE(parseMovingAi3dMap(in, "w").isBlocked(1, 1, 1));
}

TEST(MovingAi3d, ScenarioErrorsNameTheLine) {
  EXPECT_EQ(scenError(""), "s.3dscen:1: empty scenario file (expected 'version 1')");
  EXPECT_EQ(scenError("version 2\n"), "s.3dscen:1: 'version 2' is not a supported version line (expected 'version 1')");
  EXPECT_EQ(scenError("version 1\n"), "s.3dscen:2: the file ends before the map name (expected a map file name)");
  EXPECT_EQ(scenError("version 1\nm.3dmap\n0 0 0 1 1 1 1.7\n"),
            "s.3dscen:3: 7 fields in '0 0 0 1 1 1 1.7' (expected 8 numbers: sx sy sz gx gy gz optimal ratio)");
  EXPECT_EQ(scenError("version 1\nm.3dmap\n0 0 q 1 1 1 1.7 1\n"), "s.3dscen:3: start z 'q' is not an integer");
  EXPECT_EQ(scenError("version 1\nm.3dmap\n0 0 0 1 -1 1 1.7 1\n"),
            "s.3dscen:3: goal y -1 is negative or too large (expected a voxel coordinate >= 0)");
  EXPECT_EQ(scenError("version 1\nm.3dmap\n0 0 0 1 1 1 nan 1\n"),
            "s.3dscen:3: optimal length 'nan' is not a number >= 0");
}

TEST(MovingAi3d, ProblemsOffTheMapOrBlockedAreRefused) {
  const VoxelGrid g = loadMovingAi3dMap(kMap);
  auto check = [&](const std::string& row) {
    return errorOf([&] {
      std::istringstream in("version 1\nfloor4.3dmap\n0 0 0 3 3 0 4.24264069 1\n" + row + "\n");
      checkMovingAi3dProblems(parseMovingAi3dScenario(in, "s.3dscen"), g, "s.3dscen");
    });
  };
  EXPECT_EQ(check("0 0 0 4 0 0 4 1"),
            "s.3dscen:4: goal voxel (4, 0, 0) is outside the 4 x 4 x 4 map (expected x < 4, y < 4, z < 4)");
  EXPECT_EQ(check("0 0 1 0 0 0 1 1"), "s.3dscen:4: start voxel (0, 0, 1) is blocked (expected a free voxel)");
}

}  // namespace
}  // namespace swarmform::planners
