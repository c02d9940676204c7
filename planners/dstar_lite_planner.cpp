#include "planners/dstar_lite_planner.h"

#include <memory>
#include <utility>

namespace swarmform::planners {

DStarLitePlanner::DStarLitePlanner(const PlanningSpace& space, GridAStarPlannerOptions options)
    : GridAStarPlanner(space, options), dstar_(GridCostRule{options.connectivity, options.corner_cutting}) {
  refresh_rasters_ = true;
}

void DStarLitePlanner::clear() {
  GridAStarPlanner::clear();
  dstar_.release();
  last_changed_ = 0;
  last_reused_ = false;
}

GridSearchResult DStarLitePlanner::searchGrid(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                              const GridSearchLimits& limits) {
  const OccupancyGrid& known = dstar_.grid();
  const bool reuse = dstar_.initialized() && dstar_.goal() == goal && known.width == grid.width &&
                     known.height == grid.height && known.resolution == grid.resolution &&
                     known.origin == grid.origin;
  last_changed_ = 0;
  last_reused_ = reuse;
  if (reuse) {
    last_changed_ = dstar_.updateTo(grid);
  } else {
    dstar_.reset(grid, goal);
  }
  return dstar_.search(start, limits);
}

void registerDStarLitePlanner(PlannerRegistry& registry) {
  PlannerType t;
  t.type = "dstar_lite";
  t.description =
      "D* Lite on an occupancy grid: grid_astar's optimal paths, repaired incrementally when cells change between plans";
  t.capabilities.deterministic = true;
  t.params = gridPlannerParams();
  t.factory = [](const PlanningSpace& space, const Params& p) -> std::unique_ptr<Planner> {
    return std::make_unique<DStarLitePlanner>(space, gridPlannerOptions(p));
  };
  registry.add(std::move(t));
}

}  // namespace swarmform::planners
