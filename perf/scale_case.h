#pragma once
// Shared set-up of the large-swarm benchmarks (issue 6): loads data/scenarios/scale_<N>.yaml (or
// paper.yaml for N = 30), plans with the scenario's planner, builds the Simulation and warms it up, so
// the timed steps see a swarm already moving in the shape (the whole law active). Header-only: each
// bench/*_bench.cpp is its own executable.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "collision/world.h"
#include "planners/registry.h"
#include "sim/plan_request.h"
#include "core/rng.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::perf {
using namespace swarmform::core;

inline std::string scenarioDir() {
  return (std::filesystem::path(SWARMFORM_SOURCE_DIR) / "data" / "scenarios").string();
}

// scale_<n>.yaml; n = 30 is the paper scenario itself (its raster defines the black-cells-per-agent ratio).
inline std::string scaleScenarioPath(std::size_t n) {
  return scenarioDir() + (n == 30 ? std::string("/paper.yaml") : "/scale_" + std::to_string(n) + ".yaml");
}

// One simulation with everything it references (stable addresses: always held by unique_ptr).
struct ScaleCase {
  sim::Scenario scenario;
  collision::ObstacleWorld world;
  std::vector<core::Vec2> path;
  std::unique_ptr<sim::Simulation> sim;
  double setup_s = 0.0;

  ScaleCase(const sim::Scenario& s, int threads, std::size_t warmup_steps) : scenario(s) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const collision::Obstacle& o : scenario.obstacles) world.add(o);
    planners::PlanningSpace space;
    space.world = &world;
    space.bounds = scenario.bounds;
    const planners::PlanRequest req = sim::planRequest(scenario, scenario.seed);
    auto planner = planners::PlannerRegistry::instance().create(scenario.planner.type, scenario.planner.params, space);
    const planners::PlanResult plan = planner->plan(req);
    if (!planners::solved(plan.status) || plan.path.empty())
      throw std::runtime_error(scenario.name + ": the planner found no path");
    path = plan.path;
    sim = std::make_unique<sim::Simulation>(scenario, world, path, threads);
    for (std::size_t k = 0; k < warmup_steps; ++k) {
      sim->advance();
      sim->evaluate();
    }
    setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // One full step as runScenario does it with metrics every step: advance + shape metrics.
  void step() {
    sim->advance();
    last = sim->evaluate();
  }
  sim::StateMetrics last;
};

// `controller` empty: the scenario's own (the default law); otherwise that law on the same agents.
inline std::unique_ptr<ScaleCase> makeScaleCase(std::size_t n, int threads, std::size_t warmup_steps,
                                                const std::string& controller = {}) {
  sim::Scenario s = sim::loadScenario(scaleScenarioPath(n));
  if (!controller.empty()) s.controller = controller;
  return std::make_unique<ScaleCase>(s, threads, warmup_steps);
}

// Warm-up used by every benchmark: 0.5 s of simulated time (the grid has started to spread into the
// shape, agents are moving, exploration and avoidance are all active).
inline constexpr std::size_t kWarmupSteps = 50;

}  // namespace swarmform::perf
