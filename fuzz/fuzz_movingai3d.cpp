// libFuzzer target: MovingAI 3D .3dmap and .3dscen (planners/movingai3d.h). The same bytes are read
// as a map and as a scenario; when both parse and the map is small, the problems are checked against
// the map and searched with voxel A* (which must not throw for a checked problem).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz/fuzz_util.h"
#include "planners/grid_astar.h"
#include "planners/movingai3d.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmform;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A header may ask for up to the 2 GB planning limit; the fuzzer's memory limit is lower, so
  // large headers are only parsed up to the size check (which needs no allocation).
  const bool small_header = [&] {
    std::istringstream head(text.substr(0, text.find('\n')));
    std::string word;
    long long w = 0, h = 0, d = 0;
    head >> word >> w >> h >> d;
    return !head || w <= 0 || h <= 0 || d <= 0 || (w <= 64 && h <= 64 && d <= 64);
  }();
  planners::VoxelGrid grid;
  bool have_grid = false;
  if (small_header)
    fuzz::expectOnlyInputErrors([&] {
      std::istringstream in(text);
      grid = planners::parseMovingAi3dMap(in, "fuzz.3dmap");
      have_grid = true;
    });
  fuzz::expectOnlyInputErrors([&] {
    std::istringstream in(text);
    const planners::MovingAi3dScenario scen = planners::parseMovingAi3dScenario(in, "fuzz.3dscen");
    // The scenario against a fixed 5 x 5 x 5 map with its centre blocked.
    planners::VoxelGrid g = collision::makeVoxelGrid(5, 5, 5);
    g.blocked[g.index(2, 2, 2)] = 1;
    planners::checkMovingAi3dProblems(scen, have_grid ? grid : g, "fuzz.3dscen");
    planners::VoxelAStar astar;
    int searched = 0;
    for (const auto& p : scen.problems) {
      if (++searched > 16) break;
      (void)astar.search(have_grid ? grid : g, p.start, p.goal);
    }
  });
  return 0;
}
