#pragma once
// What the planners/ompl/ files share about OMPL without including it (only .cpp files include OMPL
// headers): forward declarations, and the made planner with its probes. Internal to planners/ompl/.
#include <cstddef>
#include <functional>
#include <memory>

namespace ompl::base {
class MotionValidator;
class Planner;
class SpaceInformation;
class State;
class StateValidityChecker;
}  // namespace ompl::base

namespace swarmform::ompl_planners {

// The same types as OMPL's ob::SpaceInformationPtr / ob::PlannerPtr.
using SpaceInformationPtr = std::shared_ptr<ompl::base::SpaceInformation>;
using OmplPlannerPtr = std::shared_ptr<ompl::base::Planner>;

// The planner, and a probe telling whether it holds a solution yet (null for the planners that stop at
// their first solution or run a fixed batch anyway). Probes run inside the termination condition, on
// the planning thread.
struct MadePlanner {
  OmplPlannerPtr planner;
  std::function<bool()> has_solution;
  // Graph size for PlanResult::expansions; null = count PlannerData vertices (too slow for roadmaps
  // of a few 10^4 milestones, which PRM grows in a second).
  std::function<std::size_t()> size;
};

// Makes a fresh OMPL planner over `si` (a plain function: a table row holds a capture-less lambda).
using AlgorithmFactory = MadePlanner (*)(const SpaceInformationPtr& si);

}  // namespace swarmform::ompl_planners
