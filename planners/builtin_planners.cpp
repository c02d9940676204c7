// The core's planner types. Adding one: write planners/<name>_planner.cpp defining
// `void register<Name>Planner(PlannerRegistry&)` and add X(<Name>) to the list below. OMPL planners
// are rows of planners/ompl/type_table.cpp instead; plugins register at run time (docs/plugins.md).
#include "planners/registry.h"

// clang-format off
#define SWARMFORM_BUILTIN_PLANNERS(X) \
  X(GridAStar)                        \
  X(DStarLite)                        \
  X(Straight)
// clang-format on

namespace swarmform::planners {

#define SWARMFORM_DECLARE(Name) void register##Name##Planner(PlannerRegistry& registry);
SWARMFORM_BUILTIN_PLANNERS(SWARMFORM_DECLARE)
#undef SWARMFORM_DECLARE

void registerBuiltinPlanners(PlannerRegistry& registry) {
#define SWARMFORM_REGISTER(Name) register##Name##Planner(registry);
  SWARMFORM_BUILTIN_PLANNERS(SWARMFORM_REGISTER)
#undef SWARMFORM_REGISTER
}

}  // namespace swarmform::planners
