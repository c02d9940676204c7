#pragma once
// Figures of a planned path, for the run-figure table (sim/metric_table.h).
#include <cstddef>
#include <limits>
#include <vector>

#include "core/vec2.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::sim {

struct PathMetrics {
  double length = 0.0;
  // min over segments of the largest r for which the disc of radius r swept along the segment is
  // collision-free (exact capsule test, bisected to 1e-6 m); infinite without obstacles or with a
  // null world. Negative (the deepest sampled penetration) when a segment crosses an obstacle.
  double clearance = std::numeric_limits<double>::infinity();
  std::size_t waypoints = 0;
  double smoothness = 0.0;  // sum over interior vertices of |turning angle| (rad); 0 for <= 2 vertices
};
PathMetrics computePathMetrics(const std::vector<core::Vec2>& path, const collision::ObstacleWorld* world);

}  // namespace swarmform::sim
