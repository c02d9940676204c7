#pragma once
// The "dstar_lite" planner type: the grid planner (same raster, smoothing and checks as
// grid_astar) with D* Lite as its search. Every plan() rasterises the world afresh and hands only
// the cells that changed since the previous plan() to the kept search, so replanning after a door
// closes or a wall is discovered repairs the search instead of starting over. A new goal, clearance
// or grid size starts from scratch.
#include "planners/dstar_lite.h"
#include "planners/grid_astar_planner.h"

namespace swarmform::planners {

class DStarLitePlanner : public GridAStarPlanner {
 public:
  DStarLitePlanner(const PlanningSpace& space, GridAStarPlannerOptions options);
  void clear() override;
  // Cells handed to the kept search by the last plan() (0 after a fresh start), for tests.
  std::size_t lastChangedCells() const { return last_changed_; }
  bool lastReused() const { return last_reused_; }

 protected:
  GridSearchResult searchGrid(const OccupancyGrid& grid, GridCell start, GridCell goal,
                              const GridSearchLimits& limits) override;

 private:
  DStarLite dstar_;
  std::size_t last_changed_ = 0;
  bool last_reused_ = false;
};

// Registers "dstar_lite" (the grid_astar parameters).
void registerDStarLitePlanner(PlannerRegistry& registry);

}  // namespace swarmform::planners
