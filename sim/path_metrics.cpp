#include "sim/path_metrics.h"

#include <algorithm>
#include <cmath>

#include "collision/world.h"

namespace swarmform::sim {

using core::Vec2;

PathMetrics computePathMetrics(const std::vector<Vec2>& path, const collision::ObstacleWorld* world) {
  PathMetrics m;
  m.waypoints = path.size();
  for (std::size_t i = 1; i < path.size(); ++i) m.length += distance(path[i - 1], path[i]);
  // Turning angles between consecutive non-degenerate segments.
  Vec2 prev{};
  bool have_prev = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    if (d.norm() <= 1e-12) continue;
    if (have_prev) m.smoothness += std::abs(std::atan2(prev.cross(d), prev.dot(d)));
    prev = d;
    have_prev = true;
  }
  if (world == nullptr || world->empty() || path.empty()) return m;
  double clearance = std::numeric_limits<double>::infinity();
  for (const Vec2& p : path) clearance = std::min(clearance, world->nearest(p).distance);
  for (std::size_t i = 1; i < path.size() && clearance > 0.0; ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    // The vertices bound the segment's clearance from above; bisect below the current minimum.
    if (world->segmentFree(a, b, clearance)) continue;
    if (!world->segmentFree(a, b, 0.0)) {
      // The segment crosses an obstacle: report the deepest penetration at 1 cm samples.
      const double len = distance(a, b);
      const int n = std::max(1, static_cast<int>(std::ceil(len / 0.01)));
      for (int k = 0; k <= n; ++k)
        clearance = std::min(clearance, world->nearest(a + (b - a) * (double(k) / n)).distance);
      clearance = std::min(clearance, 0.0);
      continue;
    }
    double lo = 0.0, hi = clearance;  // free at lo, not free at hi
    while (hi - lo > 1e-7) {
      const double mid = 0.5 * (lo + hi);
      (world->segmentFree(a, b, mid) ? lo : hi) = mid;
    }
    clearance = lo;
  }
  m.clearance = clearance;
  return m;
}

}  // namespace swarmform::sim
