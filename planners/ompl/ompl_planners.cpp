// OMPL 1.5.2 adapters behind the Planner interface (issue 3). The only translation unit that includes
// OMPL. Each plan() builds a fresh 2D RealVectorStateSpace, SpaceInformation, problem and planner, so
// the result depends only on (space, params, request) and a re-seeded OMPL RNG; see "Determinism".
//
// Collision: state validity is the disc of the clearance radius (ObstacleWorld::discFree, or the grid
// test), and the motion validator is exact: the swept disc (ObstacleWorld::segmentFree), never
// sampled along the motion.
//
// Determinism: OMPL seeds every RNG instance from one process-wide seed generator. ompl::RNG::setSeed
// re-seeds that generator (OMPL logs an error when RNGs already exist, but re-seeds anyway; verified on
// 1.5.2), so calling it right before constructing the planner makes every RNG of this plan derive from
// the request seed. A process-wide mutex keeps concurrent plan() calls from interleaving RNG creation.
// The stopping rule must not depend on the clock either: a plan is reproducible when it ends by the
// planner's own rule (first solution, stop_on_first, max_iterations, FMT's sample count) before the
// time budget. PRM's stock solve() grows the roadmap in one thread while another thread checks for a
// solution, and switches grow/expand phases on a timer; SeededPRM below drives the same protected PRM
// steps from one thread with counted phases instead.
#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "collision/world.h"
#include "planners/ompl/grid_collision.h"
#include "planners/ompl/ompl_planners.h"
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
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<std::uint_fast32_t>(z % 0xffffffffULL) + 1;  // [1, 2^32 - 1]
}

// What "free" means for one plan: the world (continuous) or the grid, at the request's clearance.
struct CollisionModel {
  const collision::ObstacleWorld* world = nullptr;
  const collision::OccupancyGrid* grid = nullptr;
  core::Bounds bounds;
  double clearance = 0.0;

  bool pointFree(Vec2 p) const {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !bounds.contains(p)) return false;
    return world != nullptr ? world->discFree(p, clearance) : gridDiscFree(*grid, p, clearance);
  }
  // Both ends inside the (convex) bounds keep the whole segment inside.
  bool segmentFree(Vec2 a, Vec2 b) const {
    if (!bounds.contains(a) || !bounds.contains(b)) return false;
    return world != nullptr ? world->segmentFree(a, b, clearance) : gridSegmentFree(*grid, a, b, clearance);
  }
};

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

// Keeps, from each kept vertex, the farthest later vertex it sees (exact segment check): O(n^2)
// checks at worst, a few dozen vertices in practice.
std::vector<Vec2> greedyShortcut(const std::vector<Vec2>& path, const CollisionModel& model) {
  if (path.size() <= 2) return path;
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !model.segmentFree(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, const CollisionModel& model)
      : ob::StateValidityChecker(si), model_(model) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* state) const override { return model_.pointFree(toVec(state)); }
  // Distance to the nearest obstacle beyond the clearance (used by the max_min_clearance objective).
  double clearance(const ob::State* state) const override {
    if (model_.world == nullptr) return 0.0;
    return model_.world->nearest(toVec(state)).distance - model_.clearance;
  }

 private:
  const CollisionModel& model_;
};

// Exact motion check: the swept disc, not samples along the motion.
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const CollisionModel& model)
      : ob::MotionValidator(si), model_(model) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = model_.segmentFree(toVec(s1), toVec(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  // Bisection on the free prefix: a->p(t) free implies a->p(t') free for t' < t, so the fraction
  // returned is free (conservative within 1e-6 of the motion).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Vec2 a = toVec(s1), b = toVec(s2);
    if (model_.segmentFree(a, b)) {
      valid_++;
      return true;
    }
    invalid_++;
    double lo = 0.0, hi = 1.0;
    if (!model_.pointFree(a)) hi = 0.0;
    while (hi - lo > 1e-6) {
      const double mid = 0.5 * (lo + hi);
      if (model_.segmentFree(a, a + (b - a) * mid))
        lo = mid;
      else
        hi = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
  }

 private:
  const CollisionModel& model_;
};

// PRM / PRM* driven from one thread with counted phases (see the file comment). One iteration = one
// grow step (one new milestone) or one expansion step, in OMPL's 2:1 ratio.
class SeededPRM : public og::PRM {
 public:
  SeededPRM(const ob::SpaceInformationPtr& si, bool star) : og::PRM(si, star) { setName(star ? "PRMstar" : "PRM"); }
  bool hasSolution() const { return has_solution_; }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
    if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (goalM_.empty()) {
      if (const ob::State* st = pis_.nextGoal(ptc)) goalM_.push_back(addMilestone(si_->cloneState(st)));
      if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    }
    if (!sampler_) sampler_ = si_->allocValidStateSampler();
    if (!simpleSampler_) simpleSampler_ = si_->allocStateSampler();

    std::vector<ob::State*> bounce(5);  // PRM's random-bounce work states
    si_->allocStates(bounce);
    ob::State* work = si_->allocState();
    ob::PathPtr best;
    bool satisfied = false;
    bool connected = false;
    unsigned long round = 0;
    auto check = [&] {
      ob::PathPtr sol;
      satisfied = maybeConstructSolution(startM_, goalM_, sol);
      if (sol) best = sol;
      has_solution_ = has_solution_ || static_cast<bool>(sol);
    };
    while (!ptc && !satisfied) {
      ++round;
      if (round % 3 != 0) {
        // Grow by one milestone; the sample loop is bounded so a map with no free space still stops.
        const std::size_t target = milestoneCount() + 1;
        unsigned tries = 0;
        growRoadmap(
            ob::PlannerTerminationCondition([&] { return ptc() || milestoneCount() >= target || ++tries > 64; }), work);
      } else {
        bool once = false;
        expandRoadmap(ob::PlannerTerminationCondition([&] { return ptc() || std::exchange(once, true); }), bounce);
      }
      const bool now_connected = sameComponent(startM_.front(), goalM_.front());
      // Reconstruct on first connection, then every 64 rounds (A* over the whole roadmap is not free).
      if (now_connected && (!connected || round % 64 == 0)) check();
      connected = now_connected;
    }
    if (connected && !satisfied) check();
    si_->freeState(work);
    si_->freeStates(bounce);
    if (!best) return ob::PlannerStatus::TIMEOUT;
    ob::PlannerSolution psol(best);
    psol.setPlannerName(getName());
    pdef_->addSolutionPath(psol);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  bool has_solution_ = false;
};

// RRT-Connect with its tree sizes readable: its two trees grow fast, and PlannerData for 10^5
// vertices costs a noticeable part of a second.
class CountedRRTConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;
  std::size_t treeSize() const { return (tStart_ ? tStart_->size() : 0) + (tGoal_ ? tGoal_->size() : 0); }
};

// LazyPRM* with its best cost readable (to count iterations after the first solution).
class ProbedLazyPRMstar : public og::LazyPRMstar {
 public:
  using og::LazyPRMstar::LazyPRMstar;
  ~ProbedLazyPRMstar() override { clear(); }
  bool hasSolution() const { return std::isfinite(bestCost_.value()); }
};

enum class Algo { kRRTstar, kRRTConnect, kInformedRRTstar, kPRM, kPRMstar, kLazyPRMstar, kBITstar, kFMT };

// The planner, and a probe telling whether it holds a solution yet (null for the planners that stop at
// their first solution or run a fixed batch anyway). Probes run inside the termination condition, on
// the planning thread.
struct MadePlanner {
  ob::PlannerPtr planner;
  std::function<bool()> has_solution;
  // Graph size for PlanResult::expansions; null = count PlannerData vertices (too slow for roadmaps
  // of a few 10^4 milestones, which PRM grows in a second).
  std::function<std::size_t()> size;
};

MadePlanner makeOmplPlanner(Algo algo, const ob::SpaceInformationPtr& si) {
  switch (algo) {
    case Algo::kRRTstar:
    case Algo::kInformedRRTstar: {
      std::shared_ptr<og::RRTstar> p;
      if (algo == Algo::kRRTstar)
        p = std::make_shared<og::RRTstar>(si);
      else
        p = std::make_shared<og::InformedRRTstar>(si);
      og::RRTstar* raw = p.get();
      return {p, [raw] { return std::isfinite(raw->bestCost().value()); }, nullptr};
    }
    case Algo::kRRTConnect: {
      auto p = std::make_shared<CountedRRTConnect>(si);
      CountedRRTConnect* raw = p.get();
      return {p, nullptr, [raw] { return raw->treeSize(); }};
    }
    case Algo::kPRM:
    case Algo::kPRMstar: {
      auto p = std::make_shared<SeededPRM>(si, algo == Algo::kPRMstar);
      SeededPRM* raw = p.get();
      return {p, [raw] { return raw->hasSolution(); }, [raw] { return raw->milestoneCount(); }};
    }
    case Algo::kLazyPRMstar: {
      auto p = std::make_shared<ProbedLazyPRMstar>(si);
      ProbedLazyPRMstar* raw = p.get();
      return {p, [raw] { return raw->hasSolution(); }, [raw] { return raw->milestoneCount(); }};
    }
    case Algo::kBITstar: {
      auto p = std::make_shared<og::BITstar>(si);
      og::BITstar* raw = p.get();
      return {p, [raw] { return std::isfinite(raw->bestCost().value()); }, nullptr};
    }
    case Algo::kFMT:
      return {std::make_shared<og::FMT>(si), nullptr, nullptr};
  }
  throw std::logic_error("unknown OMPL algorithm");
}

// Our own (non-OMPL) parameters, common to every adapter.
const char* const kCommonParams[] = {"simplify",           "stop_on_first",     "max_iterations",
                                     "improve_iterations", "allow_approximate", "objective"};

bool isCommonParam(const std::string& name) {
  for (const char* p : kCommonParams)
    if (name == p) return true;
  return false;
}

struct AdapterConfig {
  Algo algo;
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

  PlanResult plan(const PlanRequest& request) override;
  // Every plan() starts from a fresh OMPL planner, so there is nothing to forget.
  void clear() override {}

 private:
  PlanResult planLocked(const PlanRequest& request, const CollisionModel& model, Clock::time_point t0);

  PlanningSpace space_;
  AdapterConfig config_;
};

PlanResult OmplPlanner::plan(const PlanRequest& request) {
  const auto t0 = Clock::now();
  PlanResult result;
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
  if (!std::isfinite(request.clearance) || request.clearance < 0.0)
    return finish(PlanStatus::kInvalidStart, "clearance must be finite and >= 0");
  if (!model.pointFree(request.start))
    return finish(PlanStatus::kInvalidStart, model.bounds.contains(request.start)
                                                 ? "start is not clear of obstacles at the clearance"
                                                 : "start is outside the map bounds");
  if (!model.pointFree(request.goal))
    return finish(PlanStatus::kInvalidGoal, model.bounds.contains(request.goal)
                                                ? "goal is not clear of obstacles at the clearance"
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
    result = PlanResult{};
    return finish(PlanStatus::kNoPath, std::string("OMPL error: ") + e.what());
  }
  result.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

PlanResult OmplPlanner::planLocked(const PlanRequest& request, const CollisionModel& model, Clock::time_point t0) {
  silenceOmpl();
  ompl::RNG::setSeed(omplSeed(request.seed));  // before any RNG of this plan exists

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, model.bounds.min_x);
  bounds.setHigh(0, model.bounds.max_x);
  bounds.setLow(1, model.bounds.min_y);
  bounds.setHigh(1, model.bounds.max_y);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, model));
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, model));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = request.start.x;
  start[1] = request.start.y;
  goal[0] = request.goal.x;
  goal[1] = request.goal.y;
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

  MadePlanner made = makeOmplPlanner(config_.algo, si);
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

  PlanResult result;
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
    std::vector<Vec2> out;
    out.reserve(p.getStateCount());
    for (std::size_t i = 0; i < p.getStateCount(); ++i) out.push_back(toVec(p.getState(i)));
    return out;
  };
  auto allFree = [&](const std::vector<Vec2>& poly) {
    for (std::size_t i = 1; i < poly.size(); ++i)
      if (!model.segmentFree(poly[i - 1], poly[i])) return false;
    return true;
  };
  std::vector<Vec2> polyline = toPolyline(path);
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
    std::vector<Vec2> simplified = greedyShortcut(toPolyline(path), model);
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
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, b.min_x);
    bounds.setHigh(0, b.max_x);
    bounds.setLow(1, b.min_y);
    bounds.setHigh(1, b.max_y);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    MadePlanner made = makeOmplPlanner(config.algo, si);
    for (const auto& [name, value] : config.ompl_params)
      if (!made.planner->params().setParam(name, value))
        throw std::invalid_argument("OMPL rejected " + name + " = " + value);
    made.planner->setProblemDefinition(pdef);
    made.planner->setup();
  } catch (const std::exception& e) {
    throw std::invalid_argument(id + ": " + e.what());
  }
}

// --- registration ----------------------------------------------------------------------------------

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

std::vector<ParamSpec> commonParams(bool stop_on_first_default, long improve_default, bool has_stop) {
  std::vector<ParamSpec> ps;
  ps.push_back(
      boolean("simplify", true,
              "OMPL PathSimplifier (reduceVertices + shortcutPath, exact checks): shorter paths, a little time"));
  if (has_stop)
    ps.push_back(
        boolean("stop_on_first", stop_on_first_default,
                "stop at the first solution (fast, longer path) instead of optimising for improve_iterations"));
  ps.push_back(integer("max_iterations", "0", 0, 1e9,
                       "hard cap on planner iterations, found or not (0 = none; then an unreachable goal uses the "
                       "whole time budget): ending here, not on the clock, is reproducible"));
  if (improve_default > 0)
    ps.push_back(integer("improve_iterations", std::to_string(improve_default), 0, 1e9,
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

struct TypeDef {
  const char* id;
  Algo algo;
  const char* description;
  Capabilities caps;
  std::vector<ParamSpec> ompl_params;
  bool stop_on_first_default;
  long improve_default;  // 0: the type does not declare improve_iterations
  bool has_stop;         // planners that stop at their first solution anyway do not declare stop_on_first
};

std::vector<TypeDef> typeDefs() {
  std::vector<TypeDef> defs;
  defs.push_back({"ompl_rrtstar",
                  Algo::kRRTstar,
                  "OMPL RRT*: asymptotically optimal tree, rewired towards short paths",
                  {true, true, false},
                  rrtstarParams(false),
                  false,
                  1000,
                  true});
  defs.push_back({"ompl_informed_rrtstar",
                  Algo::kInformedRRTstar,
                  "OMPL Informed RRT*: RRT* that samples only the ellipse able to improve the current path",
                  {true, true, false},
                  rrtstarParams(true),
                  false,
                  1000,
                  true});
  {
    std::vector<ParamSpec> ps;
    ps.push_back(real("range", "0", 0, 1e4, "longest tree edge, m (0 = OMPL's default, 0.2 x map diagonal)"));
    ps.push_back(boolean("intermediate_states", false, "keep the states along each extension (denser path)"));
    defs.push_back({"ompl_rrtconnect",
                    Algo::kRRTConnect,
                    "OMPL RRT-Connect: two trees grown toward each other; fast first solution, not optimising",
                    {false, false, false},
                    ps,
                    false,
                    0,
                    false});
  }
  {
    std::vector<ParamSpec> ps;
    ps.push_back(integer("max_nearest_neighbors", "10", 1, 1000,
                         "roadmap neighbours tried per milestone: denser graph, more checks"));
    defs.push_back({"ompl_prm",
                    Algo::kPRM,
                    "OMPL PRM: probabilistic roadmap of k-nearest connections (multi-query)",
                    {false, false, false},
                    ps,
                    true,
                    1000,
                    true});
  }
  defs.push_back({"ompl_prmstar",
                  Algo::kPRMstar,
                  "OMPL PRM*: roadmap with the asymptotically optimal k(n) connections",
                  {true, true, false},
                  {},
                  false,
                  1000,
                  true});
  defs.push_back({"ompl_lazyprmstar",
                  Algo::kLazyPRMstar,
                  "OMPL LazyPRM*: PRM* that checks edges only on the candidate path",
                  {true, true, false},
                  {},
                  false,
                  300,
                  true});
  {
    std::vector<ParamSpec> ps;
    ps.push_back(real("rewire_factor", "1.1", 1, 3, "scales the connection radius / k"));
    ps.push_back(
        integer("samples_per_batch", "100", 1, 1000000, "samples added per batch: fewer batches, coarser search"));
    ps.push_back(boolean("use_k_nearest", true, "k-nearest instead of radius connections"));
    ps.push_back(boolean("use_graph_pruning", true, "prune samples that cannot improve the solution"));
    ps.push_back(
        real("prune_threshold_as_fractional_cost_change", "0.05", 0, 1, "cost improvement that triggers pruning"));
    ps.push_back(
        boolean("delay_rewiring_to_first_solution", false, "skip rewiring until a solution exists: faster first path"));
    ps.push_back(boolean("use_just_in_time_sampling", false, "sample only where needed (unbounded spaces)"));
    ps.push_back(boolean("drop_unconnected_samples_on_prune", false, "drop unconnected samples when pruning"));
    ps.push_back(boolean("stop_on_each_solution_improvement", false, "return after each improvement (debugging)"));
    ps.push_back(
        boolean("use_strict_queue_ordering", true, "keep the edge queue exactly ordered: better paths, more work"));
    ps.push_back(boolean("find_approximate_solutions", false, "track the vertex closest to the goal"));
    defs.push_back({"ompl_bitstar",
                    Algo::kBITstar,
                    "OMPL BIT*: batch informed trees, heuristic search over growing random geometric graphs",
                    {true, true, false},
                    ps,
                    false,
                    3000,
                    true});
  }
  {
    std::vector<ParamSpec> ps;
    ps.push_back(integer("num_samples", "1000", 10, 1000000, "samples in the single batch: better paths, more time"));
    ps.push_back(real("radius_multiplier", "1.1", 0.1, 50, "scales the connection radius"));
    ps.push_back(boolean("use_k_nearest", true, "k-nearest instead of radius connections"));
    ps.push_back(boolean("cache_cc", true, "cache collision checks"));
    ps.push_back(boolean("heuristics", false, "expand toward the goal first (A*-like)"));
    ps.push_back(boolean("extended_fmt", true, "add samples when the batch fails to connect"));
    defs.push_back({"ompl_fmt",
                    Algo::kFMT,
                    "OMPL FMT*: fast marching tree over one batch of samples (runs to completion)",
                    {true, false, false},
                    ps,
                    false,
                    0,
                    false});
  }
  return defs;
}

}  // namespace

void registerOmplPlanners(PlannerRegistry& registry) {
  silenceOmpl();
  for (TypeDef& def : typeDefs()) {
    if (registry.find(def.id) != nullptr) continue;
    PlannerType type;
    type.type = def.id;
    type.description = def.description;
    type.capabilities = def.caps;
    type.params = def.ompl_params;
    for (ParamSpec& p : commonParams(def.stop_on_first_default, def.improve_default, def.has_stop))
      type.params.push_back(std::move(p));
    const Algo algo = def.algo;
    const std::vector<ParamSpec> specs = type.params;
    type.factory = [algo, specs, id = std::string(def.id)](const PlanningSpace& space,
                                                           const Params& params) -> std::unique_ptr<Planner> {
      if ((space.world == nullptr) == (space.grid == nullptr))
        throw std::invalid_argument(id + ": the planning space needs exactly one of an obstacle world or a grid");
      if (!(space.bounds.max_x > space.bounds.min_x) || !(space.bounds.max_y > space.bounds.min_y))
        throw std::invalid_argument(id + ": the planning space bounds are empty");
      AdapterConfig config;
      config.algo = algo;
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
          if (config.objective == "max_min_clearance" && space.world == nullptr)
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
