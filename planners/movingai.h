#pragma once
// MovingAI grid benchmark files (https://movingai.com/benchmarks/formats.html): `.map` occupancy
// grids and `.scen` problem lists with optimal lengths. Parsed into an OccupancyGrid in cell units
// (resolution 1, origin 0). MovingAI counts rows from the top; the grid counts y from the bottom, so
// MovingAI (x, y) is grid cell (x, height - 1 - y).
#include <iosfwd>
#include <string>
#include <vector>

#include "collision/occupancy_grid.h"

namespace swarmform::planners {

using collision::GridCell;
using collision::OccupancyGrid;

// Refuse maps larger than this before allocating (cells).
inline constexpr long long kMaxMovingAiCells = 100'000'000;

// `type octile`, `height H`, `width W`, `map`, then H rows of W characters: '.', 'G', 'S' free;
// '@', 'O', 'T', 'W' blocked. Throws core::InputError ("file:line: ...") on anything else.
OccupancyGrid parseMovingAiMap(std::istream& in, const std::string& file);
OccupancyGrid loadMovingAiMap(const std::string& path);

struct MovingAiProblem {
  int bucket = 0;
  std::string map;  // the map path as written in the .scen file
  int map_width = 0;
  int map_height = 0;
  int start_x = 0;  // MovingAI coordinates: column, row from the top
  int start_y = 0;
  int goal_x = 0;
  int goal_y = 0;
  double optimal = 0.0;  // octile optimum (diagonal sqrt(2), no corner cutting)
  int line = 0;          // line in the .scen file, for messages
};

// `version 1` (or 1.0) then one problem per line, tab-separated:
// bucket, map, map width, map height, start x, start y, goal x, goal y, optimal length.
std::vector<MovingAiProblem> parseMovingAiScenario(std::istream& in, const std::string& file);
std::vector<MovingAiProblem> loadMovingAiScenario(const std::string& path);

// MovingAI (column, row from top) -> grid cell, and back.
inline GridCell fromMovingAi(const OccupancyGrid& grid, int x, int y) { return {x, grid.height - 1 - y}; }
inline GridCell toMovingAi(const OccupancyGrid& grid, GridCell c) { return {c.x, grid.height - 1 - c.y}; }

}  // namespace swarmform::planners
