#include "planners/ompl/patched_planners.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace swarmform::ompl_planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// PRM / PRM* driven from one thread with counted phases (see the header). One iteration = one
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

}  // namespace

MadePlanner makeSeededPrm(const SpaceInformationPtr& si, bool star) {
  auto p = std::make_shared<SeededPRM>(si, star);
  SeededPRM* raw = p.get();
  return {p, [raw] { return raw->hasSolution(); }, [raw] { return raw->milestoneCount(); }};
}

MadePlanner makeCountedRrtConnect(const SpaceInformationPtr& si) {
  auto p = std::make_shared<CountedRRTConnect>(si);
  CountedRRTConnect* raw = p.get();
  return {p, nullptr, [raw] { return raw->treeSize(); }};
}

MadePlanner makeProbedLazyPrmStar(const SpaceInformationPtr& si) {
  auto p = std::make_shared<ProbedLazyPRMstar>(si);
  ProbedLazyPRMstar* raw = p.get();
  return {p, [raw] { return raw->hasSolution(); }, [raw] { return raw->milestoneCount(); }};
}

}  // namespace swarmform::ompl_planners
