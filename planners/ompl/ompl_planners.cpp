// The OMPL 1.5.2 adapter behind the Planner interface (issue 3): registers every row of the type table
// (type_table.h) as a planner type, and plans with it, in 2D and in 3D (one template over the point
// type: R^2 or R^3, docs/3d.md). Each plan() builds a fresh state space,
// SpaceInformation (state_space_bridge.h), problem and planner, so the result depends only on (space,
// params, request) and a re-seeded OMPL RNG; see "Determinism".
//
// Determinism: OMPL seeds every RNG instance from one process-wide seed generator. ompl::RNG::setSeed
// re-seeds that generator (OMPL logs an error when RNGs already exist, but re-seeds anyway; verified on
// 1.5.2), so calling it right before constructing the planner makes every RNG of this plan derive from
// the request seed. A process-wide mutex keeps concurrent plan() calls from interleaving RNG creation.
// The stopping rule must not depend on the clock either: a plan is reproducible when it ends by the
// planner's own rule (first solution, stop_on_first, max_iterations, FMT's sample count) before the
// time budget. PRM is driven from one thread with counted phases for that (patched_planners.h).
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/param_spec.h"
#include "core/rng.h"
#include "planners/ompl/ompl_planners.h"
#include "planners/ompl/state_space_bridge.h"
#include "planners/ompl/type_table.h"
#include "planners/registry.h"

namespace swarmform::ompl_planners {

using namespace swarmform::planners;  // the adapters implement the planners core interface

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

std::mutex& omplMutex() {
  static std::mutex m;
  return m;
}

void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

// OMPL takes a non-zero 32-bit seed; mix the 64-bit request seed so nearby seeds give unrelated streams.
std::uint_fast32_t omplSeed(std::uint64_t seed) {
  return static_cast<std::uint_fast32_t>(core::splitmix64(seed) % 0xffffffffULL) + 1;  // [1, 2^32 - 1]
}

struct AdapterConfig {
  AlgorithmFactory make = nullptr;
  bool simplify = true;
  bool stop_on_first = false;
  long max_iterations = 0;
  long improve_iterations = 0;
  bool allow_approximate = false;
  std::string objective = "path_length";
  std::vector<std::pair<std::string, std::string>> ompl_params;  // name -> value as OMPL parses it
};

class OmplPlanner : public Planner {
 public:
  OmplPlanner(const PlanningSpace& space, AdapterConfig config) : space_(space), config_(std::move(config)) {}

  PlanResult plan(const PlanRequest& request) override { return planIn(request); }
  PlanResult3 plan3(const PlanRequest3& request) override { return planIn(request); }
  // Every plan() starts from a fresh OMPL planner, so there is nothing to forget.
  void clear() override {}

 private:
  template <class Point>
  BasicPlanResult<Point> planIn(const BasicPlanRequest<Point>& request);
  template <class Point>
  BasicPlanResult<Point> planLocked(const BasicPlanRequest<Point>& request, const CollisionModel& model,
                                    Clock::time_point t0);

  PlanningSpace space_;
  AdapterConfig config_;
};

template <class Point>
BasicPlanResult<Point> OmplPlanner::planIn(const BasicPlanRequest<Point>& request) {
  const auto t0 = Clock::now();
  BasicPlanResult<Point> result;
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  CollisionModel model;
  model.world = space_.world;
  model.grid = space_.grid;
  model.bounds = space_.bounds;
  model.clearance = request.clearance;
  model.solids = space_.solids;
  model.bounds3 = space_.bounds3;
  if (!std::isfinite(request.clearance) || request.clearance < 0.0)
    return finish(PlanStatus::kInvalidStart, "clearance must be finite and >= 0");
  // The clearance is named, so the message says what to change (planner.clearance).
  const std::string at_clearance = " is not clear of obstacles at the clearance " +
                                   core::messageNumber(request.clearance) + " m (planner.clearance)";
  if (!model.pointFree(request.start))
    return finish(PlanStatus::kInvalidStart, model.inBounds(request.start) ? "start" + at_clearance
                                                                           : "start is outside the map bounds");
  if (!model.pointFree(request.goal))
    return finish(PlanStatus::kInvalidGoal, model.inBounds(request.goal) ? "goal" + at_clearance
                                                                         : "goal is outside the map bounds");
  if (request.cancel != nullptr && request.cancel->load()) return finish(PlanStatus::kCancelled, "cancelled");
  if (request.start == request.goal) {
    result.path = {request.start, request.goal};
    return finish(PlanStatus::kExact, "");
  }
  std::lock_guard<std::mutex> lock(omplMutex());
  try {
    result = planLocked(request, model, t0);
  } catch (const std::exception& e) {
    // Parameters were checked when the planner was made; anything OMPL throws now is a failed plan.
    result = BasicPlanResult<Point>{};
    return finish(PlanStatus::kNoPath, std::string("OMPL error: ") + e.what());
  }
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

template <class Point>
BasicPlanResult<Point> OmplPlanner::planLocked(const BasicPlanRequest<Point>& request, const CollisionModel& model,
                                               Clock::time_point t0) {
  constexpr bool k3d = std::is_same_v<Point, Vec3>;
  silenceOmpl();
  ompl::RNG::setSeed(omplSeed(request.seed));  // before any RNG of this plan exists

  ob::SpaceInformationPtr si;
  if constexpr (k3d)
    si = makeSpaceInformation(model.bounds3, &model);
  else
    si = makeSpaceInformation(model.bounds, &model);

  ob::ScopedState<ob::RealVectorStateSpace> start(si), goal(si);
  start[0] = request.start.x;
  start[1] = request.start.y;
  goal[0] = request.goal.x;
  goal[1] = request.goal.y;
  if constexpr (k3d) {
    start[2] = request.start.z;
    goal[2] = request.goal.z;
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  ob::OptimizationObjectivePtr objective;
  if (config_.objective == "max_min_clearance")
    objective = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
  else
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // Any path satisfies an infinite threshold: the optimising planners then stop at their first solution.
  if (config_.stop_on_first) objective->setCostThreshold(objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  MadePlanner made = config_.make(si);
  const ob::PlannerPtr& planner = made.planner;
  for (const auto& [name, value] : config_.ompl_params)
    if (!planner->params().setParam(name, value))
      throw std::invalid_argument("planner " + planner->getName() + ": OMPL rejected parameter " + name + " = " +
                                  value);
  planner->setProblemDefinition(pdef);
  planner->setup();

  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  // A NaN or negative budget ends at once; an infinite one is capped so the deadline stays representable.
  double remaining = request.time_budget_s - elapsed;
  remaining = std::isnan(remaining) ? 0.0 : std::clamp(remaining, 0.0, 1e7);
  const std::atomic<bool>* cancel = request.cancel;
  // Iterations = evaluations of the termination condition (once per planner-loop step). Counting them,
  // not the clock, is what makes a plan reproducible.
  struct Count {
    long total = 0;
    long first_solution = -1;  // iteration at which the probe first saw a solution
  };
  auto count = std::make_shared<Count>();
  const long max_iterations = config_.max_iterations;
  const long improve_iterations = config_.stop_on_first ? 0 : config_.improve_iterations;
  const std::function<bool()> has_solution = made.has_solution;
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(remaining), ob::PlannerTerminationCondition([=] {
        if (cancel != nullptr && cancel->load()) return true;
        const long i = ++count->total;
        if (max_iterations > 0 && i > max_iterations) return true;
        if (improve_iterations > 0 && has_solution) {
          if (count->first_solution < 0 && has_solution()) count->first_solution = i;
          if (count->first_solution >= 0 && i - count->first_solution >= improve_iterations) return true;
        }
        return false;
      }));
  const ob::PlannerStatus status = planner->solve(ptc);

  BasicPlanResult<Point> result;
  if (made.size) {
    result.expansions = made.size();
  } else {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    result.expansions = data.numVertices();
  }
  const bool time_up = !(std::chrono::duration<double>(Clock::now() - t0).count() < request.time_budget_s);
  if (cancel != nullptr && cancel->load()) {
    result.status = PlanStatus::kCancelled;
    result.message = "cancelled";
    return result;
  }
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
  const bool approx = !exact && pdef->hasSolution() && config_.allow_approximate;
  if (!exact && !approx) {
    result.status = time_up ? PlanStatus::kTimeout : PlanStatus::kNoPath;
    result.message = std::string(planner->getName()) + ": no solution (" + status.asString() +
                     (time_up ? ", time budget spent)" : ", planner stopped by its iteration/sample limit)");
    return result;
  }

  auto* geometric = pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathGeometric path(*geometric);
  auto toPolyline = [](const og::PathGeometric& p) {
    std::vector<Point> out;
    out.reserve(p.getStateCount());
    for (std::size_t i = 0; i < p.getStateCount(); ++i) {
      if constexpr (k3d)
        out.push_back(toVec3(p.getState(i)));
      else
        out.push_back(toVec(p.getState(i)));
    }
    return out;
  };
  auto allFree = [&](const std::vector<Point>& poly) {
    for (std::size_t i = 1; i < poly.size(); ++i)
      if (!model.segmentFree(poly[i - 1], poly[i])) return false;
    return true;
  };
  std::vector<Point> polyline = toPolyline(path);
  if (config_.simplify && path.getStateCount() > 2) {
    og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
    // A few rounds of OMPL's randomised shortcutting (each round is cheap on a 2D path), until a round
    // gains less than 0.1%; then a greedy pass keeping only the farthest visible vertex.
    double before = path.length();
    for (int round = 0; round < 8; ++round) {
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      const double after = path.length();
      if (after > before * (1.0 - 1e-3)) break;
      before = after;
    }
    std::vector<Point> simplified = greedyShortcut(toPolyline(path), model);
    // The simplifier only uses the exact validator, so this guard should never fire.
    if (simplified.size() >= 2 && simplified.front() == polyline.front() && allFree(simplified))
      polyline = std::move(simplified);
  }
  // Never hand out a path that the exact check rejects (approximate paths included).
  if (!allFree(polyline)) {
    result.status = PlanStatus::kNoPath;
    result.message = std::string(planner->getName()) + ": solution failed the exact segment check";
    return result;
  }
  // Approximate solutions end near, not at, the goal.
  result.status = exact ? PlanStatus::kExact : PlanStatus::kApproximate;
  if (!exact)
    result.message = std::string(planner->getName()) + ": approximate solution, " +
                     std::to_string(distance(polyline.back(), request.goal)) + " m short of the goal";
  result.path = std::move(polyline);
  result.length = pathLength(result.path);
  return result;
}

// Applies the parameters to a throwaway planner (and sets it up) so that a value OMPL refuses, or a
// combination it throws on, fails when the planner is made, not in the middle of a run.
void checkOmplParams(const std::string& id, const AdapterConfig& config, const core::Bounds& b) {
  std::lock_guard<std::mutex> lock(omplMutex());  // creates OMPL RNGs; every plan() re-seeds anyway
  silenceOmpl();
  try {
    const ob::SpaceInformationPtr si = makeSpaceInformation(b, nullptr);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    MadePlanner made = config.make(si);
    for (const auto& [name, value] : config.ompl_params)
      if (!made.planner->params().setParam(name, value))
        throw std::invalid_argument("OMPL rejected " + name + " = " + value);
    made.planner->setProblemDefinition(pdef);
    made.planner->setup();
  } catch (const std::exception& e) {
    throw std::invalid_argument(id + ": " + e.what());
  }
}

}  // namespace

void registerOmplPlanners(PlannerRegistry& registry) {
  silenceOmpl();
  for (const OmplPlannerType& def : omplPlannerTypes()) {
    if (registry.find(def.id) != nullptr) continue;
    PlannerType type;
    type.type = def.id;
    type.description = def.description;
    type.capabilities = def.capabilities;
    type.capabilities.plans_3d = true;  // every OMPL planner here plans in R^2 and R^3
    type.params = def.ompl_params;
    for (ParamSpec& p : commonParams(def)) type.params.push_back(std::move(p));
    const AlgorithmFactory make = def.make;
    const std::vector<ParamSpec> specs = type.params;
    type.factory = [make, specs, id = def.id](const PlanningSpace& space,
                                              const Params& params) -> std::unique_ptr<Planner> {
      if (space.dimensions == 3) {
        const core::Bounds3& b = space.bounds3;
        if (space.solids == nullptr) throw std::invalid_argument(id + ": the 3D planning space has no solid world");
        if (!(b.max_x > b.min_x) || !(b.max_y > b.min_y) || !(b.max_z > b.min_z))
          throw std::invalid_argument(id + ": the planning space bounds are empty");
      } else {
        if ((space.world == nullptr) == (space.grid == nullptr))
          throw std::invalid_argument(id + ": the planning space needs exactly one of an obstacle world or a grid");
        if (!(space.bounds.max_x > space.bounds.min_x) || !(space.bounds.max_y > space.bounds.min_y))
          throw std::invalid_argument(id + ": the planning space bounds are empty");
      }
      AdapterConfig config;
      config.make = make;
      for (const ParamSpec& spec : specs) {
        const std::string& name = spec.name;
        if (name == "simplify") {
          config.simplify = params.boolean(name);
        } else if (name == "stop_on_first") {
          config.stop_on_first = params.boolean(name);
        } else if (name == "max_iterations") {
          config.max_iterations = params.integer(name);
        } else if (name == "improve_iterations") {
          config.improve_iterations = params.integer(name);
        } else if (name == "allow_approximate") {
          config.allow_approximate = params.boolean(name);
        } else if (name == "objective") {
          config.objective = params.text(name);
          if (config.objective == "max_min_clearance" && space.world == nullptr && space.solids == nullptr)
            throw std::invalid_argument(id + ": objective max_min_clearance needs an obstacle world, not a grid");
        } else if (!isCommonParam(name)) {
          // OMPL parses booleans as 0/1; reals and ints go through as validated text.
          std::string value = spec.kind == ParamKind::kBool ? (params.boolean(name) ? "1" : "0") : params.text(name);
          config.ompl_params.emplace_back(name, std::move(value));
        }
      }
      checkOmplParams(id, config, space.bounds);
      return std::make_unique<OmplPlanner>(space, std::move(config));
    };
    registry.add(std::move(type));
  }
}

}  // namespace swarmform::ompl_planners
