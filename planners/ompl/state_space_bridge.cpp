#include "planners/ompl/state_space_bridge.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <memory>
#include <type_traits>
#include <utility>

#include "collision/solid_world.h"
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

bool CollisionModel::pointFree(core::Vec3 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !bounds3.contains(p)) return false;
  return solids->sphereFree(p, clearance);
}

bool CollisionModel::segmentFree(core::Vec3 a, core::Vec3 b) const {
  if (!bounds3.contains(a) || !bounds3.contains(b)) return false;
  return solids->segmentFree(a, b, clearance);
}

double CollisionModel::clearanceAt(Vec2 p) const {
  return world == nullptr ? 0.0 : world->nearest(p).distance - clearance;
}

double CollisionModel::clearanceAt(core::Vec3 p) const { return solids->distance(p) - clearance; }

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

core::Vec3 toVec3(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

namespace {

template <class Point>
Point toPoint(const ob::State* s) {
  if constexpr (std::is_same_v<Point, Vec2>)
    return toVec(s);
  else
    return toVec3(s);
}

template <class Point>
std::vector<Point> shortcut(const std::vector<Point>& path, const CollisionModel& model) {
  if (path.size() <= 2) return path;
  std::vector<Point> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !model.segmentFree(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

template <class Point>
class ValidityChecker : public ob::StateValidityChecker {
 public:
  ValidityChecker(const ob::SpaceInformationPtr& si, const CollisionModel& model)
      : ob::StateValidityChecker(si), model_(model) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* state) const override { return model_.pointFree(toPoint<Point>(state)); }
  // Distance to the nearest obstacle beyond the clearance (used by the max_min_clearance objective).
  double clearance(const ob::State* state) const override { return model_.clearanceAt(toPoint<Point>(state)); }

 private:
  const CollisionModel& model_;
};

// Exact motion check: the swept disc (sphere), not samples along the motion.
template <class Point>
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const CollisionModel& model)
      : ob::MotionValidator(si), model_(model) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = model_.segmentFree(toPoint<Point>(s1), toPoint<Point>(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  // Bisection on the free prefix: a->p(t) free implies a->p(t') free for t' < t, so the fraction
  // returned is free (conservative within 1e-6 of the motion).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Point a = toPoint<Point>(s1), b = toPoint<Point>(s2);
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

template <class Point>
SpaceInformationPtr spaceInformation(const std::vector<std::pair<double, double>>& ranges, const CollisionModel* model) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(ranges.size()));
  ob::RealVectorBounds bounds(static_cast<unsigned>(ranges.size()));
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    bounds.setLow(static_cast<unsigned>(i), ranges[i].first);
    bounds.setHigh(static_cast<unsigned>(i), ranges[i].second);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  if (model != nullptr) {
    si->setStateValidityChecker(std::make_shared<ValidityChecker<Point>>(si, *model));
    si->setMotionValidator(std::make_shared<ExactMotionValidator<Point>>(si, *model));
  } else {
    si->setStateValidityChecker([](const ob::State*) { return true; });
  }
  si->setup();
  return si;
}

}  // namespace

std::vector<Vec2> greedyShortcut(const std::vector<Vec2>& path, const CollisionModel& model) {
  return shortcut(path, model);
}
std::vector<core::Vec3> greedyShortcut(const std::vector<core::Vec3>& path, const CollisionModel& model) {
  return shortcut(path, model);
}

SpaceInformationPtr makeSpaceInformation(const core::Bounds& b, const CollisionModel* model) {
  return spaceInformation<Vec2>({{b.min_x, b.max_x}, {b.min_y, b.max_y}}, model);
}

SpaceInformationPtr makeSpaceInformation(const core::Bounds3& b, const CollisionModel* model) {
  return spaceInformation<core::Vec3>({{b.min_x, b.max_x}, {b.min_y, b.max_y}, {b.min_z, b.max_z}}, model);
}

}  // namespace swarmform::ompl_planners
