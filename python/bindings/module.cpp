// swarmform._core: the compiled half of `import swarmform` (python/swarmform/__init__.py is the other).
#include <pybind11/pybind11.h>

#include "planners/registry.h"
#include "python/bindings/bindings.h"
#if SWARMFORM_WITH_OMPL
#include "planners/ompl/ompl_planners.h"
#endif

PYBIND11_MODULE(_core, m) {
  using namespace swarmform::python;
  m.doc() = "swarmform's C++ core (use the swarmform package, not this module)";
  m.attr("version") = SWARMFORM_VERSION;
#if SWARMFORM_WITH_OMPL
  // As the executables do at start-up: the OMPL planner types join the registry.
  swarmform::ompl_planners::registerOmplPlanners(swarmform::planners::PlannerRegistry::instance());
#endif
  bindErrors(m);
  bindScenario(m);
  bindRun(m);
  bindSimulation(m);
  bindPlanning(m);
  bindPythonPlanner(m);
  bindPythonController(m);
  bindBench(m);
}
