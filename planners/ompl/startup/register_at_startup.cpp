// Linked into test, benchmark and fuzz executables (never into the libraries): registers the OMPL
// adapters before main(), as apps/main.cpp does explicitly for the CLI.
#include "planners/ompl/ompl_planners.h"
#include "planners/registry.h"

namespace {

const bool kRegistered = [] {
  swarmform::ompl_planners::registerOmplPlanners(swarmform::planners::PlannerRegistry::instance());
  return true;
}();

}  // namespace
