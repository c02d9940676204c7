#pragma once
// One validated setup per run, built once and shared by `swarmform run`, `swarmform plan` and the
// benchmark pipeline: the scenario's values plus what they describe, built in one place: the obstacle
// world, the shape layers, the controller made for them, and the planner's validated parameters.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "formation/controller.h"
#include "formation/shape_layers.h"
#include "planners/planner.h"
#include "planners/registry.h"
#include "sim/scenario.h"

namespace swarmform::collision {
class ObstacleWorld;
class SolidWorld;
}

namespace swarmform::sim {

struct RunSetup {
  Scenario scenario;
  std::shared_ptr<const collision::ObstacleWorld> world;  // scenario.obstacles (2D scenarios)
  std::shared_ptr<const collision::SolidWorld> solids;    // scenario.obstacles (3D scenarios)
  std::shared_ptr<const formation::ShapeLayers> layers;   // scenario.shape for scenario.n agents
  std::shared_ptr<const formation::Controller> controller;
  planners::Params planner_params;  // scenario.planner.type's parameters: validated, defaults filled in
};

// Changes a loaded scenario before its planner is resolved (another planner instance, seed, duration,
// success rule). It must not change what the world, layers or controller were built from (obstacles,
// swarm, shape, controller, gains, dt): loadRunSetup refuses that with std::logic_error.
using ScenarioEdit = std::function<void(Scenario&)>;

// loadScenario (which builds the world, layers and controller while it validates them), then `edit`,
// then the planner parameters validated once. Throws core::InputError on bad input.
RunSetup loadRunSetup(const std::string& path, const std::vector<std::string>& overrides = {},
                      const ScenarioEdit& edit = {});
// The same from YAML text (`file` names it in messages, `base_dir` resolves its relative paths).
RunSetup loadRunSetupFromString(const std::string& yaml_text, const std::string& file, const std::string& base_dir,
                                const std::vector<std::string>& overrides = {}, const ScenarioEdit& edit = {});
// The same parts for an in-memory scenario (a library user's, or one changed after loading).
RunSetup makeRunSetup(Scenario scenario);

// The swarm flies in 2D only (3D part 2 is to come): a run of a 3D scenario is refused with one line
// (InputError naming the scenario file), before anything is written. `swarmform plan` plans it.
void requirePlanarRun(const Scenario& scenario);

// The setup's planner on `space` (its factory with the validated parameters). A factory's
// std::invalid_argument becomes InputError "file:0: planner 'id': ...".
std::unique_ptr<planners::Planner> makePlanner(const RunSetup& setup, const planners::PlanningSpace& space);

// The plan `swarmform plan` makes of the setup's scenario with `seed`: the run's first plan (on the
// swarm's map at t = 0, so unknown obstacles are left out; the run's request). 2D scenarios only.
planners::PlanResult planScenario(const RunSetup& setup, std::uint64_t seed);
// The same for a 3D scenario: the planner on its solid world, start and goal with their heights.
planners::PlanResult3 planScenario3(const RunSetup& setup, std::uint64_t seed);

}  // namespace swarmform::sim
