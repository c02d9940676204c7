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

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::planners {

using core::Vec2;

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
// Exactly one of `world` (continuous obstacles; grid planners rasterise it) or `grid` (a given
// occupancy grid, e.g. a MovingAI map) is set; `bounds` is always set.
struct PlanningSpace {
  const collision::ObstacleWorld* world = nullptr;  // not owned; outlives the planner
  const collision::OccupancyGrid* grid = nullptr;   // not owned; outlives the planner
  core::Bounds bounds;
};

struct PlanRequest {
  Vec2 start;
  Vec2 goal;
  // Every point of the returned path keeps at least this distance to obstacles (a disc of this
  // radius swept along the path is collision-free). Typically agent radius + margin.
  double clearance = 0.0;
  // Wall-clock budget; the planner returns kTimeout (or its best path, kApproximate) past it.
  double time_budget_s = 1.0;
  // Raised by another thread to stop planning early (kCancelled). May be null.
  const std::atomic<bool>* cancel = nullptr;
  // Seed for randomised planners; the same seed gives the same path.
  std::uint64_t seed = 1;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Vec2> path;      // start ... goal, empty unless solved()
  double length = 0.0;         // metres, sum of segment lengths
  double time_s = 0.0;         // wall time spent in plan()
  std::size_t expansions = 0;  // node expansions (A*) or graph size / vertices (sampling planners)
  std::string message;         // human-readable detail for failures
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult plan(const PlanRequest& request) = 0;
  // Forget everything learned from previous plan() calls (roadmaps, trees, caches).
  virtual void clear() = 0;
  // The world of the planning space changed (obstacles moved, appeared or were discovered; a replan
  // during a run follows): forget what was derived from it. The default forgets everything; an
  // incremental planner keeps its search and repairs it.
  virtual void mapChanged() { clear(); }
};

double pathLength(const std::vector<Vec2>& path);

}  // namespace swarmform::planners
