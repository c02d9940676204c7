// Test fixture: the entry point throws.
#include <stdexcept>

#include "planners/registry.h"

extern "C" int swarmform_register_planners(swarmform::planners::PlannerRegistry*) {
  throw std::runtime_error("fixture refuses to register");
}
