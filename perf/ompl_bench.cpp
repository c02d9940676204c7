// OMPL adapters on the paper map (50 m x 50 m, 10 point obstacles walling off the straight line from
// (10,10) to (40,40), clearance 2.0 m, as in data/scenarios/paper.yaml): time to the FIRST solution (stop_on_first, no
// simplification, no iteration cap), and the default configuration (what the swarm pipeline runs: iteration caps,
// simplification). Each benchmark iteration plans with a new seed; counters report the mean path
// length and the fraction of exact solutions.
//   build/bench/ompl_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "collision/world.h"
#include "planners/ompl/ompl_planners.h"
#include "planners/registry.h"

namespace {

using swarmform::collision::Circle;
using swarmform::collision::Obstacle;
using swarmform::collision::ObstacleWorld;
using namespace swarmform::planners;
using namespace swarmform::core;

// The obstacles and clearance of data/scenarios/paper.yaml (10 points 1.1 m apart across the diagonal,
// planner clearance 2.0 m), copied here so the benchmark does not depend on the scenario loader.
constexpr double kClearance = 2.0;
const ObstacleWorld& paperWorld() {
  static const ObstacleWorld* world = [] {
    auto* w = new ObstacleWorld;
    const double xs[10] = {21.04, 21.82, 22.60, 23.37, 24.15, 24.93, 25.71, 26.48, 27.26, 28.04};
    for (int i = 0; i < 10; ++i)
      w->add(Obstacle{"point", std::to_string(i), {Circle{{xs[i], 50.0 - xs[i]}, 0.0}}, {}, {}});
    return w;
  }();
  return *world;
}

PlannerRegistry& omplRegistry() {
  static PlannerRegistry* r = [] {
    auto* reg = new PlannerRegistry;
    swarmform::ompl_planners::registerOmplPlanners(*reg);
    return reg;
  }();
  return *r;
}

void run(benchmark::State& state, const std::string& type, const ParamValues& params) {
  const PlanningSpace space{&paperWorld(), nullptr, {0, 0, 50, 50}};
  auto planner = omplRegistry().create(type, params, space);
  PlanRequest req;
  req.start = {10, 10};
  req.goal = {40, 40};
  req.clearance = kClearance;
  req.time_budget_s = 10.0;
  std::uint64_t seed = 0;
  double length = 0.0, graph = 0.0;
  long exact = 0;
  for (auto _ : state) {
    req.seed = ++seed;
    const PlanResult r = planner->plan(req);
    benchmark::DoNotOptimize(r.path.data());
    if (r.status == PlanStatus::kExact) {
      ++exact;
      length += r.length;
    }
    graph += static_cast<double>(r.expansions);
  }
  state.counters["length_m"] = exact > 0 ? length / exact : 0.0;
  state.counters["exact_frac"] = static_cast<double>(exact) / static_cast<double>(seed);
  state.counters["graph_size"] = graph / static_cast<double>(seed);
}

void firstSolution(benchmark::State& state, const std::string& type) {
  ParamValues p{{"simplify", "false"}, {"max_iterations", "0"}};
  if (type != "ompl_rrtconnect" && type != "ompl_fmt") p["stop_on_first"] = "true";
  run(state, type, p);
}

void defaults(benchmark::State& state, const std::string& type) { run(state, type, {}); }

#define OMPL_BENCH(id)                                                                   \
  BENCHMARK_CAPTURE(firstSolution, id, std::string(#id))->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(defaults, id, std::string(#id))->Unit(benchmark::kMillisecond)

OMPL_BENCH(ompl_rrtconnect);
OMPL_BENCH(ompl_rrtstar);
OMPL_BENCH(ompl_informed_rrtstar);
OMPL_BENCH(ompl_prm);
OMPL_BENCH(ompl_prmstar);
OMPL_BENCH(ompl_lazyprmstar);
OMPL_BENCH(ompl_bitstar);
OMPL_BENCH(ompl_fmt);

}  // namespace

BENCHMARK_MAIN();
