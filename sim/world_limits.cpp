#include "sim/world_limits.h"

#include <algorithm>
#include <cmath>

#include "core/param_spec.h"

namespace swarmform::sim {

using core::Vec2;

namespace {
// Named apart from other files' helpers: the sim library is a unity build.
std::string reachNum(double v) { return core::messageNumber(v); }
std::string reachPoint(Vec2 p) { return "(" + reachNum(p.x) + ", " + reachNum(p.y) + ")"; }
bool insideRegion(const core::Bounds& b, Vec2 p) { return b.contains(p); }  // false for NaN too
}  // namespace

double reachMargin(const core::Bounds& map) {
  return std::max({map.width(), map.height(), kMinReachMargin});
}

core::Bounds reachRegion(const core::Bounds& map) {
  const double m = reachMargin(map);
  return {map.min_x - m, map.min_y - m, map.max_x + m, map.max_y + m};
}

double reachSpan(const core::Bounds& map) {
  const core::Bounds r = reachRegion(map);
  return std::max(r.width(), r.height());
}

std::string mapBoundsProblem(const core::Bounds& map) {
  for (double v : {map.min_x, map.min_y, map.max_x, map.max_y})
    if (!(std::fabs(v) <= kMaxMapCoordinate))
      return "map.bounds value " + reachNum(v) + " is beyond +-" + reachNum(kMaxMapCoordinate) + " m";
  return "";
}

std::string reachExpected(const core::Bounds& map) {
  return "positions within " + reachNum(reachMargin(map)) + " m of map.bounds: the margin is the larger map side, at least " +
         reachNum(kMinReachMargin) + " m";
}

std::string pointReachProblem(Vec2 p, const std::string& what, const core::Bounds& map) {
  if (insideRegion(reachRegion(map), p)) return "";
  return what + " " + reachPoint(p) + " is far outside the map [" + reachNum(map.min_x) + ", " + reachNum(map.min_y) + ", " +
         reachNum(map.max_x) + ", " + reachNum(map.max_y) + "]";
}

ReachProblem obstacleReachProblem(const collision::Obstacle& o, const std::string& label, const core::Bounds& map) {
  const core::Bounds region = reachRegion(map);
  auto far = [&](Vec2 p) { return !insideRegion(region, p); };
  ReachProblem r;
  auto fail = [&](const std::string& what) {
    r.what = what;
    return r;
  };
  for (const collision::Circle& c : o.circles) {
    const std::string centre = pointReachProblem(c.center, label + " circle centre", map);
    if (!centre.empty()) return fail(centre);
    if (far(c.center + Vec2{c.radius, c.radius}) || far(c.center - Vec2{c.radius, c.radius}))
      return fail(label + " circle of radius " + reachNum(c.radius) + " m reaches far outside the map");
  }
  for (const collision::ConvexPolygon& piece : o.convex_pieces)
    for (Vec2 v : piece.vertices)
      if (far(v)) return fail(pointReachProblem(v, label + " vertex", map));
  for (const auto& ring : o.outline)
    for (Vec2 v : ring)
      if (far(v)) return fail(pointReachProblem(v, label + " vertex", map));
  const collision::Motion& m = o.motion;
  const std::string speed_limit = " m/s is above the limit " + reachNum(kMaxSpeed) + " m/s";
  if (m.kind == collision::Motion::Kind::kVelocity && !(std::hypot(m.velocity.x, m.velocity.y) <= kMaxSpeed))
    return fail(label + ".motion.velocity " + reachPoint(m.velocity) + ": speed " + reachNum(std::hypot(m.velocity.x, m.velocity.y)) +
                speed_limit);
  if (m.kind == collision::Motion::Kind::kWaypoints) {
    if (!(m.speed <= kMaxSpeed)) return fail(label + ".motion.speed " + reachNum(m.speed) + speed_limit);
    for (std::size_t k = 0; k < m.waypoints.size(); ++k)
      if (far(m.waypoints[k]))
        return fail(pointReachProblem(m.waypoints[k], label + ".motion.waypoints[" + std::to_string(k) + "]", map));
  }
  if (m.kind == collision::Motion::Kind::kTrajectory) {
    r.file = m.trajectory_file;
    for (std::size_t k = 0; k < m.samples.size(); ++k) {
      const collision::TrajectorySample& s = m.samples[k];
      r.line = s.line;
      if (!(std::fabs(s.t) <= kMaxTrajectoryTime))
        return fail("trajectory time " + reachNum(s.t) + " s is beyond +-" + reachNum(kMaxTrajectoryTime) + " s (" + label + ")");
      if (!(std::fabs(s.theta) <= kMaxTrajectoryTheta))
        return fail("trajectory theta " + reachNum(s.theta) + " rad is beyond +-" + reachNum(kMaxTrajectoryTheta) + " rad (" +
                    label + ")");
      if (far({s.x, s.y})) return fail(pointReachProblem({s.x, s.y}, "trajectory position", map) + " (" + label + ")");
      if (k > 0) {
        const collision::TrajectorySample& a = m.samples[k - 1];
        const double v = std::hypot(s.x - a.x, s.y - a.y) / (s.t - a.t);
        if (!(v <= kMaxSpeed))
          return fail("trajectory speed " + reachNum(v) + speed_limit + " (" + label + ", from the row before)");
      }
    }
    r.file.clear();
    r.line = 0;
  }
  return r;
}

}  // namespace swarmform::sim
