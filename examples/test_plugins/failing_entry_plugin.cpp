// Test fixture: the entry point reports failure (returns 3) after registering a type.
#include "planners/registry.h"

extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry* registry) {
  swarmform::planners::PlannerType t;
  t.type = "failing_fixture";
  t.description = "never registered: the entry point fails";
  t.factory = [](const swarmform::planners::PlanningSpace&, const swarmform::planners::Params&) {
    return std::unique_ptr<swarmform::planners::Planner>();
  };
  registry->add(std::move(t));
  return 3;
}
