// Test fixture: registers "example_visibility", the type the example plugin registers, so loading both
// into one registry must fail on the second with a duplicate-type error.
#include "planners/registry.h"

extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry* registry) {
  swarmform::planners::PlannerType t;
  t.type = "example_visibility";
  t.description = "duplicate of the example plugin's type";
  t.factory = [](const swarmform::planners::PlanningSpace&, const swarmform::planners::Params&) {
    return std::unique_ptr<swarmform::planners::Planner>();
  };
  registry->add(std::move(t));
  return 0;
}
