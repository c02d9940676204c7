#pragma once
// MovingAI 3D voxel benchmark files (Brewer & Sturtevant 2018, the "Warframe" maps): `.3dmap`
// voxel maps and `.3dscen` problem lists with optimal lengths. A map becomes a VoxelGrid in voxel
// units (resolution 1, origin 0); MovingAI (x, y, z) is voxel (x, y, z), no axis flipped.
#include <iosfwd>
#include <string>
#include <vector>

#include "collision/occupancy_grid.h"

namespace swarmform::planners {

using collision::VoxelCell;
using collision::VoxelGrid;

// `voxel X Y Z`, then one blocked voxel `x y z` per line (0 <= x < X, ...; blank lines ignored).
// The grid's memory is checked against collision::kMaxGridPlanningBytes before it is allocated.
// Throws core::InputError ("file:line: ...") on anything else.
VoxelGrid parseMovingAi3dMap(std::istream& in, const std::string& file);
VoxelGrid loadMovingAi3dMap(const std::string& path);

struct MovingAi3dProblem {
  VoxelCell start;
  VoxelCell goal;
  double optimal = 0.0;  // 26-neighbour optimum (sqrt 2, sqrt 3 diagonals, no corner cutting)
  double ratio = 0.0;    // the published optimal / straight-line ratio, kept as read
  int line = 0;          // line in the .3dscen file, for messages
};

struct MovingAi3dScenario {
  std::string map;  // the map name as written on line 2
  std::vector<MovingAi3dProblem> problems;
};

// `version 1`, the map name, then one problem per line, separated by blanks or tabs:
// sx sy sz gx gy gz optimal ratio.
MovingAi3dScenario parseMovingAi3dScenario(std::istream& in, const std::string& file);
MovingAi3dScenario loadMovingAi3dScenario(const std::string& path);

// Refuses (core::InputError at the problem's line of `file`) a problem whose start or goal is off
// the grid or blocked: the benchmark's problems are all solvable.
void checkMovingAi3dProblems(const MovingAi3dScenario& scenario, const VoxelGrid& grid, const std::string& file);

}  // namespace swarmform::planners
