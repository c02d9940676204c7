#pragma once
// The global-planner interface (docs/architecture.md): a small interface, capabilities as data, failures as a
// status enum, a time budget and a cancellation flag passed in, clear() to start fresh.
// The formation controller consumes PlanResult::path, whoever produced it.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "collision/occupancy_grid.h"
#include "core/vec2.h"
#include "core/vec3.h"

namespace swarmform::collision {
class ObstacleWorld;
class SolidWorld;
}

namespace swarmform::planners {

using core::Vec2;
using core::Vec3;

enum class PlanStatus {
  kExact,          // a path that reaches the goal
  kApproximate,    // a path that ends near, not at, the goal (sampling planners)
  kTimeout,        // the time budget ran out before any solution
  kInvalidStart,   // start outside the map or not clear of obstacles at the clearance
  kInvalidGoal,    // goal outside the map or not clear of obstacles at the clearance
  kNoPath,         // the search proved (or concluded) that no path exists
  kCancelled,      // the cancel flag was raised
};

// "exact", "approximate", "timeout", "invalid_start", "invalid_goal", "no_path", "cancelled".
std::string_view toString(PlanStatus status);
inline bool solved(PlanStatus s) { return s == PlanStatus::kExact || s == PlanStatus::kApproximate; }

// What a planner plans in. A planner is built for one problem space and may precompute on it.
// A 2D space (dimensions == 2) sets exactly one of `world` (continuous obstacles; grid planners
// rasterise it) or `grid` (a given occupancy grid, e.g. a MovingAI map), and `bounds`. A 3D space
// (dimensions == 3) sets `solids` (the 3D obstacle world, collision/solid_world.h) and `bounds3`
// (`bounds` is its xy part); 3D grids are added beside these by the voxel-grid work.
struct PlanningSpace {
  const collision::ObstacleWorld* world = nullptr;  // not owned; outlives the planner
  const collision::OccupancyGrid* grid = nullptr;   // not owned; outlives the planner
  core::Bounds bounds;
  int dimensions = 2;                               // 2 or 3
  const collision::SolidWorld* solids = nullptr;    // 3D only; not owned; outlives the planner
  core::Bounds3 bounds3;                            // 3D only
};

// One request and one result over the dimension: Point is core::Vec2 (PlanRequest, PlanResult) or
// core::Vec3 (PlanRequest3, PlanResult3). The fields mean the same in both.
template <class Point>
struct BasicPlanRequest {
  Point start;
  Point goal;
  // Every point of the returned path keeps at least this distance to obstacles (a disc, in 3D a
  // sphere, of this radius swept along the path is collision-free). Typically agent radius + margin.
  double clearance = 0.0;
  // Wall-clock budget; the planner returns kTimeout (or its best path, kApproximate) past it.
  double time_budget_s = 1.0;
  // Raised by another thread to stop planning early (kCancelled). May be null.
  const std::atomic<bool>* cancel = nullptr;
  // Seed for randomised planners; the same seed gives the same path.
  std::uint64_t seed = 1;
};

template <class Point>
struct BasicPlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Point> path;     // start ... goal, empty unless solved()
  double length = 0.0;         // metres, sum of segment lengths
  double time_s = 0.0;         // wall time spent in plan()
  std::size_t expansions = 0;  // node expansions (A*) or graph size / vertices (sampling planners)
  std::string message;         // human-readable detail for failures
};

using PlanRequest = BasicPlanRequest<Vec2>;
using PlanResult = BasicPlanResult<Vec2>;
using PlanRequest3 = BasicPlanRequest<Vec3>;
using PlanResult3 = BasicPlanResult<Vec3>;

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult plan(const PlanRequest& request) = 0;
  // The 3D request, for a planner built on a 3D space. Only called when the planner's type declares
  // Capabilities::plans_3d (the registry refuses the others on a 3D space); the default answers
  // kNoPath, so a 2D-only planner (or a plugin built before 3D) needs nothing.
  virtual PlanResult3 plan3(const PlanRequest3& request);
  // Forget everything learned from previous plan() calls (roadmaps, trees, caches).
  virtual void clear() = 0;
  // The world of the planning space changed (obstacles moved, appeared or were discovered; a replan
  // during a run follows): forget what was derived from it. The default forgets everything; an
  // incremental planner keeps its search and repairs it.
  virtual void mapChanged() { clear(); }
};

double pathLength(const std::vector<Vec2>& path);
double pathLength(const std::vector<Vec3>& path);

}  // namespace swarmform::planners
