#pragma once
// The OMPL planner types as data (no OMPL include): one row per type with its id, the factory of its
// OMPL algorithm, description, capabilities, its own OMPL parameters and the defaults of the common
// ones. Adding an OMPL planner is adding one row in type_table.cpp; registerOmplPlanners turns every
// row into a registry type, and the tests in test/planners_ompl iterate the table.
#include <string>
#include <vector>

#include "planners/ompl/ompl_forward.h"
#include "planners/registry.h"

namespace swarmform::ompl_planners {

struct OmplPlannerType {
  std::string id;  // "ompl_rrtstar"
  AlgorithmFactory make;
  std::string description;  // one line
  planners::Capabilities capabilities;
  std::vector<planners::ParamSpec> ompl_params = {};  // OMPL names, handed to planner->params()
  // Defaults of the common parameters (commonParams):
  bool stop_on_first_default = false;
  long improve_default = 0;  // 0: the type does not declare improve_iterations
  bool has_stop = true;      // planners that stop at their first solution anyway do not declare stop_on_first
};

// Every OMPL planner type, in a fixed order.
const std::vector<OmplPlannerType>& omplPlannerTypes();

// The adapter's own (non-OMPL) parameters for one row: simplify, stop_on_first (if has_stop),
// max_iterations, improve_iterations (if improve_default > 0), allow_approximate, objective.
std::vector<planners::ParamSpec> commonParams(const OmplPlannerType& type);
// Whether `name` is one of the common parameters (handled by the adapter, not passed to OMPL).
bool isCommonParam(const std::string& name);

}  // namespace swarmform::ompl_planners
