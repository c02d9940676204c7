#include "report/dynamic_obstacles.h"

#include <algorithm>
#include <cmath>

#include "collision/world.h"

namespace swarmform::report {

using core::Vec2;

std::vector<ObstacleTimeline> obstacleTimelines(const sim::Scenario& s, const sim::RunResult& r,
                                                const std::vector<double>& times) {
  std::vector<ObstacleTimeline> out;
  if (!r.dynamic) return out;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const collision::Obstacle& o = s.obstacles[i];
    if (!o.motion.active() && o.known) continue;
    ObstacleTimeline tl;
    tl.obstacle = i;
    tl.moves = o.motion.moves();
    tl.timed = o.motion.timed();
    tl.known = o.known;
    // The anchor as the run's world sets it (the centre of the obstacle's bounding box as written).
    collision::ObstacleWorld world;
    const std::size_t at = world.add(o);
    const collision::Motion& motion = world.obstacles()[at].motion;
    tl.anchor = motion.anchor;
    tl.poses.reserve(times.size());
    for (double t : times) tl.poses.push_back(collision::poseAt(motion, t));
    for (const sim::Discovery& d : r.discoveries) {
      if (d.obstacle != i) continue;
      tl.discovered_s = d.t_s;
      tl.discovered_by = d.agent;
      break;
    }
    out.push_back(std::move(tl));
  }
  return out;
}

collision::Obstacle posedObstacle(const collision::Obstacle& obstacle, Vec2 anchor, const collision::Pose& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  auto moved = [&](Vec2 v) {
    const Vec2 d = v - anchor;
    return Vec2{anchor.x + c * d.x - s * d.y, anchor.y + s * d.x + c * d.y} + pose.offset;
  };
  collision::Obstacle o = obstacle;
  for (collision::Circle& ci : o.circles) ci.center = moved(ci.center);
  for (collision::ConvexPolygon& p : o.convex_pieces)
    for (Vec2& v : p.vertices) v = moved(v);
  for (auto& ring : o.outline)
    for (Vec2& v : ring) v = moved(v);
  return o;
}

std::optional<std::size_t> lastPresent(const std::vector<collision::Pose>& poses) {
  for (std::size_t k = poses.size(); k-- > 0;)
    if (poses[k].present) return k;
  return std::nullopt;
}

std::vector<const sim::PlanRecord*> adoptedPlans(const sim::RunResult& r) {
  std::vector<const sim::PlanRecord*> out;
  for (const sim::PlanRecord& p : r.plans)
    if (p.adopted && p.result.path.size() >= 2) out.push_back(&p);
  return out;
}

std::optional<std::size_t> planAt(const std::vector<double>& plan_times, double t) {
  const auto it = std::upper_bound(plan_times.begin(), plan_times.end(), t);
  if (it == plan_times.begin()) return std::nullopt;
  return static_cast<std::size_t>(it - plan_times.begin()) - 1;
}

Vec2 agentPositionAt(const sim::RunResult& r, std::size_t agent, double t) {
  const std::size_t n = r.n;
  const std::size_t frames = n == 0 ? 0 : std::min(r.record_t.size(), r.record_pos.size() / n);
  if (frames == 0 || agent >= n) return {};
  if (!(t > r.record_t.front())) return r.record_pos[agent];
  if (t >= r.record_t[frames - 1]) return r.record_pos[(frames - 1) * n + agent];
  const auto it = std::upper_bound(r.record_t.begin(), r.record_t.begin() + static_cast<std::ptrdiff_t>(frames), t);
  const std::size_t k1 = static_cast<std::size_t>(it - r.record_t.begin()), k0 = k1 - 1;
  const double span = r.record_t[k1] - r.record_t[k0];
  const double f = span > 0.0 ? (t - r.record_t[k0]) / span : 0.0;
  const Vec2 a = r.record_pos[k0 * n + agent], b = r.record_pos[k1 * n + agent];
  return a + (b - a) * f;
}

}  // namespace swarmform::report
