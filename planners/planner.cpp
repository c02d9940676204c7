#include "planners/planner.h"

namespace swarmform::planners {

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kExact:
      return "exact";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kInvalidGoal:
      return "invalid_goal";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

namespace {
template <class Point>
double polylineLength(const std::vector<Point>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  return length;
}
}  // namespace

double pathLength(const std::vector<Vec2>& path) { return polylineLength(path); }
double pathLength(const std::vector<Vec3>& path) { return polylineLength(path); }

PlanResult3 Planner::plan3(const PlanRequest3&) {
  PlanResult3 result;
  result.status = PlanStatus::kNoPath;
  result.message = "this planner plans in 2D only";
  return result;
}

}  // namespace swarmform::planners
