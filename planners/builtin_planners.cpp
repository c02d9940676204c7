#include "planners/grid_astar_planner.h"
#include "planners/registry.h"

namespace swarmform::planners {

void registerBuiltinPlanners(PlannerRegistry& registry) {
  registerGridAStarPlanner(registry);
  registerStraightPlanner(registry);
}

}  // namespace swarmform::planners
