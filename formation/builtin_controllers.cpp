// The built-in formation controllers. Adding one: write formation/<name>_controller.cpp defining
// `void register<Name>Controller(ControllerRegistry&)` and add X(<Name>) to the list below. The
// first entry is the default controller.
#include "formation/controller.h"

// clang-format off
#define SWARMFORM_BUILTIN_CONTROLLERS(X) \
  X(Guided)                              \
  X(Paper)                               \
  X(ShapeAssembly)
// clang-format on

namespace swarmform::formation {

#define SWARMFORM_DECLARE(Name) void register##Name##Controller(ControllerRegistry& registry);
SWARMFORM_BUILTIN_CONTROLLERS(SWARMFORM_DECLARE)
#undef SWARMFORM_DECLARE

void registerBuiltinControllers(ControllerRegistry& registry) {
#define SWARMFORM_REGISTER(Name) register##Name##Controller(registry);
  SWARMFORM_BUILTIN_CONTROLLERS(SWARMFORM_REGISTER)
#undef SWARMFORM_REGISTER
}

}  // namespace swarmform::formation
