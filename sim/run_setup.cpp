#include "sim/run_setup.h"

#include <stdexcept>

#include "collision/world.h"
#include "core/error.h"
#include "sim/plan_request.h"
#include "sim/replanner.h"

namespace swarmform::sim {

using core::InputError;

namespace {

// The planner instance's values checked against its type (unknown type, unknown or bad value): by the
// loader for a declared instance the scenario still selects unchanged, else here.
planners::Params validatedPlannerParams(const Scenario& s) {
  const PlannerSpec& ps = s.planner;
  const auto checked = ps.validated.find(ps.id);
  if (checked != ps.validated.end()) {
    for (const planners::PlannerInstance& inst : ps.instances) {
      if (inst.id == ps.id && inst.type == ps.type && inst.params == ps.params) return checked->second;
    }
  }
  try {
    return planners::PlannerRegistry::instance().validate(s.planner.type, s.planner.params);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, std::string("planner '") + s.planner.id + "': " + e.what());
  }
}

// What the world, layers and controller were built from (obstacles by count: an edit has no reason to
// touch them at all).
bool sameBuildInputs(const Scenario& a, const Scenario& b) {
  const formation::AgentParams &x = a.agents, &y = b.agents;
  return a.n == b.n && a.dt == b.dt && x.body_radius == y.body_radius && x.r_avoid == y.r_avoid &&
         x.r_sense == y.r_sense && x.v_max == y.v_max && a.controller == b.controller && a.gains == b.gains &&
         a.shape.K == b.shape.K && a.shape.raster.width == b.shape.raster.width &&
         a.shape.raster.height == b.shape.raster.height && a.shape.raster.black == b.shape.raster.black &&
         a.obstacles.size() == b.obstacles.size();
}

}  // namespace

namespace {

RunSetup finishSetup(RunSetup setup, ScenarioParts parts, const ScenarioEdit& edit) {
  if (edit) {
    const Scenario before = setup.scenario;
    edit(setup.scenario);
    if (!sameBuildInputs(before, setup.scenario))
      throw std::logic_error("loadRunSetup: the edit changed what the world, layers or controller were built from");
  }
  setup.world = std::move(parts.world);
  setup.solids = std::move(parts.solids);
  setup.layers = std::move(parts.layers);
  setup.controller = std::move(parts.controller);
  setup.planner_params = validatedPlannerParams(setup.scenario);
  return setup;
}

}  // namespace

RunSetup loadRunSetup(const std::string& path, const std::vector<std::string>& overrides, const ScenarioEdit& edit) {
  ScenarioParts parts;
  RunSetup setup;
  setup.scenario = loadScenario(path, overrides, &parts);
  return finishSetup(std::move(setup), std::move(parts), edit);
}

RunSetup loadRunSetupFromString(const std::string& yaml_text, const std::string& file, const std::string& base_dir,
                                const std::vector<std::string>& overrides, const ScenarioEdit& edit) {
  ScenarioParts parts;
  RunSetup setup;
  setup.scenario = loadScenarioFromString(yaml_text, file, base_dir, overrides, &parts);
  return finishSetup(std::move(setup), std::move(parts), edit);
}

void requirePlanarRun(const Scenario& s) {
  if (s.dimensions == 3)
    throw InputError(s.file, 0, "the scenario is 3D (map.bounds has 6 numbers); the swarm flies in 2D only",
                     "a 2D scenario for run and bench; swarmform plan plans a 3D one");
}

RunSetup makeRunSetup(Scenario scenario) {
  RunSetup setup;
  setup.scenario = std::move(scenario);
  const Scenario& s = setup.scenario;
  requirePlanarRun(s);
  auto world = std::make_shared<collision::ObstacleWorld>();
  for (const collision::Obstacle& o : s.obstacles) world->add(o);
  setup.world = std::move(world);
  // The order a run met these errors in before: planner, then layers, then controller.
  setup.planner_params = validatedPlannerParams(s);
  auto layers = std::make_shared<const formation::ShapeLayers>(s.shape.raster, s.shape.K, s.n, s.agents.r_avoid);
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  try {
    setup.controller = formation::makeController(s.controller, s.gains, *layers, agents);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, std::string("controller: ") + e.what());
  }
  setup.layers = std::move(layers);
  return setup;
}

std::unique_ptr<planners::Planner> makePlanner(const RunSetup& setup, const planners::PlanningSpace& space) {
  const Scenario& s = setup.scenario;
  const planners::PlannerType* type = planners::PlannerRegistry::instance().find(s.planner.type);
  if (type == nullptr || !type->factory) throw std::logic_error("planner type '" + s.planner.type + "' has no factory");
  if (space.dimensions == 3 && !type->capabilities.plans_3d)
    throw InputError(s.file, 0, "planner '" + s.planner.id + "' plans in 2D only, the scenario is 3D",
                     "a planner that plans in 3D (swarmform list planners: dimensions)");
  try {
    return type->factory(space, setup.planner_params);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.file, 0, std::string("planner '") + s.planner.id + "': " + e.what());
  }
}

planners::PlanResult planScenario(const RunSetup& setup, std::uint64_t seed) {
  const Scenario& s = setup.scenario;
  collision::ObstacleWorld map;
  const bool unknown = hasUnknownObstacles(s);
  if (unknown) buildSwarmMap(s, map);
  const planners::PlanningSpace space{unknown ? &map : setup.world.get(), nullptr, s.bounds};
  return makePlanner(setup, space)->plan(planRequest(s, seed));
}

planners::PlanResult3 planScenario3(const RunSetup& setup, std::uint64_t seed) {
  const Scenario& s = setup.scenario;
  planners::PlanningSpace space;
  space.dimensions = 3;
  space.solids = setup.solids.get();
  space.bounds = s.bounds;
  space.bounds3 = bounds3(s);
  return makePlanner(setup, space)->plan3(planRequest3(s, seed));
}

}  // namespace swarmform::sim
