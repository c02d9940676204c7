#pragma once
// Built with -DSWARMFORM_WITH_OMPL=OFF, the OMPL planner types are not registered, and a bundled
// scenario that declares an OMPL planner instance cannot load. Tests of such scenarios skip, saying why.
#include <fstream>
#include <iterator>
#include <string>

#include "planners/registry.h"

namespace swarmform::test {

inline bool omplPlannersRegistered() {
  return planners::PlannerRegistry::instance().find("ompl_rrtstar") != nullptr;
}

// Whether the scenario file declares a planner instance of an OMPL type ("type: ompl_...").
inline bool declaresOmplPlanner(const std::string& scenario_file) {
  std::ifstream in(scenario_file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("type: ompl_") != std::string::npos;
}

inline constexpr const char* kNoOmplReason =
    "built without OMPL (SWARMFORM_WITH_OMPL=OFF) and the scenario declares an OMPL planner instance";

}  // namespace swarmform::test
