#include "planners/ompl/type_table.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cmath>
#include <memory>
#include <utility>

#include "planners/ompl/patched_planners.h"

namespace swarmform::ompl_planners {

using planners::ParamKind;
using planners::ParamSpec;

namespace og = ompl::geometric;

namespace {

// A stock optimising planner, probed through its best cost (finite once it holds a solution).
template <typename P>
MadePlanner withBestCostProbe(std::shared_ptr<P> p) {
  P* raw = p.get();
  return {p, [raw] { return std::isfinite(raw->bestCost().value()); }, nullptr};
}

ParamSpec real(std::string name, std::string def, double lo, double hi, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kReal;
  p.default_value = std::move(def);
  p.min = lo;
  p.max = hi;
  p.description = std::move(desc);
  return p;
}
ParamSpec integer(std::string name, std::string def, double lo, double hi, std::string desc) {
  ParamSpec p = real(std::move(name), std::move(def), lo, hi, std::move(desc));
  p.kind = ParamKind::kInt;
  return p;
}
ParamSpec boolean(std::string name, bool def, std::string desc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = ParamKind::kBool;
  p.default_value = def ? "true" : "false";
  p.description = std::move(desc);
  return p;
}

std::vector<ParamSpec> rrtstarParams(bool informed) {
  std::vector<ParamSpec> ps;
  ps.push_back(real("range", "0", 0, 1e4,
                    "longest tree edge, m (0 = OMPL's default, 0.2 x map diagonal): short edges hug obstacles "
                    "but grow slowly"));
  ps.push_back(
      real("goal_bias", "0.05", 0, 1, "probability of sampling the goal: faster first solution, less exploration"));
  ps.push_back(
      real("rewire_factor", "1.1", 1, 2, "scales the rewiring radius / k: better paths, more checks per iteration"));
  ps.push_back(boolean("use_k_nearest", true, "rewire k nearest instead of a radius"));
  ps.push_back(boolean("delay_collision_checking", true, "check edges only when they would improve a cost: faster"));
  ps.push_back(real("prune_threshold", "0.05", 0, 1, "fractional cost improvement before the tree is pruned"));
  ps.push_back(integer("number_sampling_attempts", "100", 10, 100000, "attempts to draw an informed/rejection sample"));
  if (!informed) {
    ps.push_back(boolean("tree_pruning", false, "prune tree branches that cannot improve the solution"));
    ps.push_back(boolean("informed_sampling", false, "sample only the informed ellipse once a solution exists"));
    ps.push_back(boolean("sample_rejection", false, "reject samples that cannot improve the solution"));
    ps.push_back(boolean("new_state_rejection", false, "reject new states that cannot improve the solution"));
    ps.push_back(boolean("focus_search", false, "tree pruning + informed sampling + new-state rejection together"));
  }
  return ps;
}

std::vector<ParamSpec> rrtconnectParams() {
  return {real("range", "0", 0, 1e4, "longest tree edge, m (0 = OMPL's default, 0.2 x map diagonal)"),
          boolean("intermediate_states", false, "keep the states along each extension (denser path)")};
}

std::vector<ParamSpec> prmParams() {
  return {integer("max_nearest_neighbors", "10", 1, 1000,
                  "roadmap neighbours tried per milestone: denser graph, more checks")};
}

std::vector<ParamSpec> bitstarParams() {
  return {
      real("rewire_factor", "1.1", 1, 3, "scales the connection radius / k"),
      integer("samples_per_batch", "100", 1, 1000000, "samples added per batch: fewer batches, coarser search"),
      boolean("use_k_nearest", true, "k-nearest instead of radius connections"),
      boolean("use_graph_pruning", true, "prune samples that cannot improve the solution"),
      real("prune_threshold_as_fractional_cost_change", "0.05", 0, 1, "cost improvement that triggers pruning"),
      boolean("delay_rewiring_to_first_solution", false, "skip rewiring until a solution exists: faster first path"),
      boolean("use_just_in_time_sampling", false, "sample only where needed (unbounded spaces)"),
      boolean("drop_unconnected_samples_on_prune", false, "drop unconnected samples when pruning"),
      boolean("stop_on_each_solution_improvement", false, "return after each improvement (debugging)"),
      boolean("use_strict_queue_ordering", true, "keep the edge queue exactly ordered: better paths, more work"),
      boolean("find_approximate_solutions", false, "track the vertex closest to the goal")};
}

std::vector<ParamSpec> fmtParams() {
  return {integer("num_samples", "1000", 10, 1000000, "samples in the single batch: better paths, more time"),
          real("radius_multiplier", "1.1", 0.1, 50, "scales the connection radius"),
          boolean("use_k_nearest", true, "k-nearest instead of radius connections"),
          boolean("cache_cc", true, "cache collision checks"),
          boolean("heuristics", false, "expand toward the goal first (A*-like)"),
          boolean("extended_fmt", true, "add samples when the batch fails to connect")};
}

// Capabilities {optimizing, anytime, deterministic}.
constexpr planners::Capabilities kOptimizingAnytime{true, true, false};
constexpr planners::Capabilities kFeasibleOnly{false, false, false};

std::vector<OmplPlannerType> makeTable() {
  return {
      {.id = "ompl_rrtstar",
       .make = [](const SpaceInformationPtr& si) { return withBestCostProbe(std::make_shared<og::RRTstar>(si)); },
       .description = "OMPL RRT*: asymptotically optimal tree, rewired towards short paths",
       .capabilities = kOptimizingAnytime,
       .ompl_params = rrtstarParams(false),
       .improve_default = 1000},
      {.id = "ompl_informed_rrtstar",
       .make =
           [](const SpaceInformationPtr& si) { return withBestCostProbe(std::make_shared<og::InformedRRTstar>(si)); },
       .description = "OMPL Informed RRT*: RRT* that samples only the ellipse able to improve the current path",
       .capabilities = kOptimizingAnytime,
       .ompl_params = rrtstarParams(true),
       .improve_default = 1000},
      {.id = "ompl_rrtconnect",
       .make = [](const SpaceInformationPtr& si) { return makeCountedRrtConnect(si); },
       .description = "OMPL RRT-Connect: two trees grown toward each other; fast first solution, not optimising",
       .capabilities = kFeasibleOnly,
       .ompl_params = rrtconnectParams(),
       .has_stop = false},
      {.id = "ompl_prm",
       .make = [](const SpaceInformationPtr& si) { return makeSeededPrm(si, false); },
       .description = "OMPL PRM: probabilistic roadmap of k-nearest connections (multi-query)",
       .capabilities = kFeasibleOnly,
       .ompl_params = prmParams(),
       .stop_on_first_default = true,
       .improve_default = 1000},
      {.id = "ompl_prmstar",
       .make = [](const SpaceInformationPtr& si) { return makeSeededPrm(si, true); },
       .description = "OMPL PRM*: roadmap with the asymptotically optimal k(n) connections",
       .capabilities = kOptimizingAnytime,
       .improve_default = 1000},
      {.id = "ompl_lazyprmstar",
       .make = [](const SpaceInformationPtr& si) { return makeProbedLazyPrmStar(si); },
       .description = "OMPL LazyPRM*: PRM* that checks edges only on the candidate path",
       .capabilities = kOptimizingAnytime,
       .improve_default = 300},
      {.id = "ompl_bitstar",
       .make = [](const SpaceInformationPtr& si) { return withBestCostProbe(std::make_shared<og::BITstar>(si)); },
       .description = "OMPL BIT*: batch informed trees, heuristic search over growing random geometric graphs",
       .capabilities = kOptimizingAnytime,
       .ompl_params = bitstarParams(),
       .improve_default = 3000},
      {.id = "ompl_fmt",
       .make =
           [](const SpaceInformationPtr& si) {
             return MadePlanner{std::make_shared<og::FMT>(si), nullptr, nullptr};
           },
       .description = "OMPL FMT*: fast marching tree over one batch of samples (runs to completion)",
       .capabilities = {true, false, false},
       .ompl_params = fmtParams(),
       .has_stop = false},
  };
}

// The adapter's own (non-OMPL) parameters, common to every type.
const char* const kCommonParams[] = {"simplify",           "stop_on_first",     "max_iterations",
                                     "improve_iterations", "allow_approximate", "objective"};

}  // namespace

const std::vector<OmplPlannerType>& omplPlannerTypes() {
  static const std::vector<OmplPlannerType> table = makeTable();
  return table;
}

bool isCommonParam(const std::string& name) {
  for (const char* p : kCommonParams)
    if (name == p) return true;
  return false;
}

std::vector<ParamSpec> commonParams(const OmplPlannerType& type) {
  std::vector<ParamSpec> ps;
  ps.push_back(
      boolean("simplify", true,
              "OMPL PathSimplifier (reduceVertices + shortcutPath, exact checks): shorter paths, a little time"));
  if (type.has_stop)
    ps.push_back(
        boolean("stop_on_first", type.stop_on_first_default,
                "stop at the first solution (fast, longer path) instead of optimising for improve_iterations"));
  ps.push_back(integer("max_iterations", "0", 0, 1e9,
                       "hard cap on planner iterations, found or not (0 = none; then an unreachable goal uses the "
                       "whole time budget): ending here, not on the clock, is reproducible"));
  if (type.improve_default > 0)
    ps.push_back(integer("improve_iterations", std::to_string(type.improve_default), 0, 1e9,
                         "iterations spent improving after the first solution (0 = until the time budget, not "
                         "reproducible): shorter paths, more time"));
  ps.push_back(boolean("allow_approximate", false,
                       "return a path ending near the goal (kApproximate) when no exact one was found"));
  ParamSpec obj;
  obj.name = "objective";
  obj.kind = ParamKind::kEnum;
  obj.default_value = "path_length";
  obj.choices = {"path_length", "max_min_clearance"};
  obj.description =
      "what optimising planners optimise: the path length, or (obstacle worlds only) the smallest "
      "obstacle clearance along the path, maximised (safer, longer paths)";
  ps.push_back(obj);
  return ps;
}

}  // namespace swarmform::ompl_planners
