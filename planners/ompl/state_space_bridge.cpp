#include "planners/ompl/state_space_bridge.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <memory>
#include <utility>

#include "collision/world.h"
#include "planners/ompl/grid_collision.h"

namespace swarmform::ompl_planners {

using core::Vec2;

namespace ob = ompl::base;

bool CollisionModel::pointFree(Vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !bounds.contains(p)) return false;
  return world != nullptr ? world->discFree(p, clearance) : gridDiscFree(*grid, p, clearance);
}

bool CollisionModel::segmentFree(Vec2 a, Vec2 b) const {
  if (!bounds.contains(a) || !bounds.contains(b)) return false;
  return world != nullptr ? world->segmentFree(a, b, clearance) : gridSegmentFree(*grid, a, b, clearance);
}

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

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

namespace {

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

}  // namespace

SpaceInformationPtr makeSpaceInformation(const core::Bounds& b, const CollisionModel* model) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, b.min_x);
  bounds.setHigh(0, b.max_x);
  bounds.setLow(1, b.min_y);
  bounds.setHigh(1, b.max_y);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  if (model != nullptr) {
    si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, *model));
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, *model));
  } else {
    si->setStateValidityChecker([](const ob::State*) { return true; });
  }
  si->setup();
  return si;
}

}  // namespace swarmform::ompl_planners
