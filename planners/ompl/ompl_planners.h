#pragma once
// The OMPL 1.5.2 adapters as planner types (ompl_rrtstar, ompl_prm, ...). No OMPL include here.
namespace swarmform::planners {
class PlannerRegistry;
}

namespace swarmform::ompl_planners {

// Adds every OMPL planner type to `registry`. Idempotent: types already present are left as they are.
void registerOmplPlanners(planners::PlannerRegistry& registry);

}  // namespace swarmform::ompl_planners
