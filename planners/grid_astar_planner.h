#pragma once
// The "grid_astar" planner type: a thin adapter from a PlanningSpace to the GridAStar core.
// With a world it rasterises (per clearance, cached) so that moves between free centres keep the
// clearance, then plans start -> cell centres -> goal and shortcuts with the world's exact swept-disc
// test. With a given grid (e.g. a MovingAI map) it plans on that grid in the grid's units; a
// clearance > 0 there blocks every cell whose square comes closer than it to a blocked square.
#include <map>
#include <memory>
#include <vector>

#include "planners/grid_astar.h"
#include "planners/planner.h"
#include "planners/registry.h"

namespace swarmform::planners {

struct GridAStarPlannerOptions {
  double resolution = 0.5;  // m, world mode only: finer = shorter paths through gaps, more cells
  int connectivity = 8;     // 4 or 8
  bool corner_cutting = false;
  bool smooth = true;                    // line-of-sight shortcutting after the search
  long max_cells = 16L * 1024L * 1024L;  // refuse grids larger than this (memory ~14 bytes/cell)
};

class GridAStarPlanner : public Planner {
 public:
  // Throws std::invalid_argument when the space is unusable (no world/grid, empty bounds, raster
  // larger than max_cells).
  GridAStarPlanner(const PlanningSpace& space, GridAStarPlannerOptions options);
  PlanResult plan(const PlanRequest& request) override;
  void clear() override;
  // Drops the cached rasters only (the next plan() rasterises the world as it is now).
  void mapChanged() override;

  // The cell path of the last successful plan() (before smoothing), for tests and the CLI.
  const std::vector<GridCell>& lastCells() const { return last_cells_; }
  // The grid searched for the given clearance (the given grid, its cached inflation, or the cached
  // raster of the world); builds it on first use.
  const OccupancyGrid& gridFor(double clearance);

 protected:
  // The search on the (rasterised) grid; D* Lite overrides it to reuse its search.
  virtual GridSearchResult searchGrid(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                      const GridSearchLimits& limits);
  // true: every plan() rasterises the world (or inflates the grid) afresh, so a world or grid
  // that changed since the last plan() is seen; false: the raster is cached per clearance.
  bool refresh_rasters_ = false;

 private:
  PlanningSpace space_;
  GridAStarPlannerOptions options_;
  GridAStar astar_;
  std::map<double, OccupancyGrid> rasters_;  // by clearance (world rasters or inflated grids)
  std::vector<GridCell> last_cells_;
};

// The given grid with every cell blocked whose square comes closer than `clearance` (grid units x
// resolution) to a blocked cell's square; moves between free centres then keep the clearance.
OccupancyGrid inflateGrid(const OccupancyGrid& grid, double clearance);

// The parameters shared by the grid planner types (grid_astar, dstar_lite) and their options.
std::vector<ParamSpec> gridPlannerParams();
GridAStarPlannerOptions gridPlannerOptions(const Params& params);

// Registers "grid_astar" (resolution, connectivity, corner_cutting, smooth, max_cells).
void registerGridAStarPlanner(PlannerRegistry& registry);
// Registers "straight": the segment start -> goal with no obstacle knowledge (baseline).
void registerStraightPlanner(PlannerRegistry& registry);

}  // namespace swarmform::planners
