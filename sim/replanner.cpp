#include "sim/replanner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "collision/world.h"
#include "core/rng.h"
#include "sim/scenario.h"

namespace swarmform::sim {

namespace {

// Calls f(a, b) for the pieces of `path` between arc lengths s0 and s1 (s0 <= s1), in order.
template <typename F>
void forEachStretch(const PathReference& path, double s0, double s1, F&& f) {
  const std::vector<Vec2>& pts = path.points();
  if (pts.size() < 2) return;
  double cum = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = distance(pts[i], pts[i + 1]);
    const double a = std::max(s0, cum), b = std::min(s1, cum + len);
    if (a <= b && len > 0.0) {
      const Vec2 pa = pts[i] + (pts[i + 1] - pts[i]) * ((a - cum) / len);
      const Vec2 pb = pts[i] + (pts[i + 1] - pts[i]) * ((b - cum) / len);
      if (f(pa, pb)) return;
    }
    cum += len;
    if (cum > s1) return;
  }
}

Vec2 snapshotCentroid(const SwarmSnapshot& s) { return healthyCentroid(s.positions, s.health); }

}  // namespace

Vec2 healthyCentroid(std::span<const Vec2> positions, std::span<const FaultKind> health) {
  Vec2 c;
  std::size_t k = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!health.empty() && health[i] != FaultKind::kHealthy) continue;
    c += positions[i];
    ++k;
  }
  return k ? c / static_cast<double>(k) : c;
}

void buildSwarmMap(const Scenario& s, collision::ObstacleWorld& out) {
  for (const collision::Obstacle& o : s.obstacles) {
    const std::size_t i = out.add(o);
    if (!o.known) out.setHidden(i, true);
  }
}

bool hasUnknownObstacles(const Scenario& s) {
  for (const collision::Obstacle& o : s.obstacles)
    if (!o.known) return true;
  return false;
}

Replanner::Replanner(const Scenario& s, collision::ObstacleWorld& map, const collision::ObstacleWorld& truth,
                     planners::Planner& planner, planners::PlanRequest request)
    : spec_(s.replan),
      body_radius_(s.agents.body_radius),
      sense_range_(s.replan.sense_range >= 0.0 ? s.replan.sense_range : s.agents.r_sense),
      map_(map),
      truth_(truth),
      planner_(planner),
      request_(std::move(request)) {
  unknown_.assign(map_.size(), 0);
  for (std::size_t i = 0; i < map_.size(); ++i) {
    if (map_.obstacles()[i].known) continue;
    unknown_[i] = 1;
    ++undiscovered_;
    map_.setHidden(i, true);
  }
}

double Replanner::planningTime() const {
  double t = 0.0;
  for (const PlanRecord& p : plans_) t += p.result.time_s;
  return t;
}

const PlanRecord& Replanner::planInitial() {
  map_.setTime(0.0);
  PlanRecord rec;
  rec.trigger = "initial";
  rec.start = request_.start;
  rec.result = planner_.plan(request_);
  rec.adopted = planners::solved(rec.result.status) && !rec.result.path.empty();
  plans_.push_back(std::move(rec));
  return plans_.back();
}

void Replanner::discover(const SwarmSnapshot& state) {
  std::vector<collision::NearestPoint> near;
  for (std::size_t i = 0; i < state.positions.size() && undiscovered_ > 0; ++i) {
    if (!state.health.empty() && state.health[i] != FaultKind::kHealthy) continue;
    truth_.nearestWithin(state.positions[i], sense_range_, near);
    for (const collision::NearestPoint& q : near) {
      if (!unknown_[q.obstacle]) continue;
      unknown_[q.obstacle] = 0;
      --undiscovered_;
      map_.setHidden(q.obstacle, false);
      discoveries_.push_back({state.t, q.obstacle, i});
    }
  }
}

// The stretch from the swarm (or the reference, whichever is behind) to lookahead_m past the
// reference, checked for a body on the map.
bool Replanner::windowBlocked(const SwarmSnapshot& state, double swarm_arc) const {
  bool blocked = false;
  const double s0 = std::min(swarm_arc, state.reference_arc), s1 = state.reference_arc + spec_.lookahead_m;
  forEachStretch(*state.path, s0, s1, [&](Vec2 a, Vec2 b) {
    blocked = !map_.segmentFree(a, b, body_radius_);
    return blocked;
  });
  return blocked;
}

std::string Replanner::trigger(const SwarmSnapshot& state, double& plan_time) {
  plan_time = state.t;
  const double swarm_arc = state.path->project(snapshotCentroid(state));
  progress_.emplace_back(state.t, swarm_arc);
  while (progress_.size() > 1 && state.t - progress_[1].first >= spec_.stall_s) progress_.erase(progress_.begin());
  // Blocked: the window turned blocked since the last check (a door closed, an obstacle was found or
  // came into the window). A window that stays blocked after a replan (no other way) does not fire
  // again; the stall trigger covers it.
  const bool blocked = windowBlocked(state, swarm_arc);
  const bool fire_blocked = blocked && !was_blocked_;
  was_blocked_ = blocked;
  if (fire_blocked) return "blocked";
  if (spec_.horizon_s > 0.0 && !blocked) {
    // Moving obstacles where their (known) motion puts them over the horizon.
    std::string out;
    for (int j = 1; j <= 4 && out.empty(); ++j) {
      const double tj = state.t + spec_.horizon_s * j / 4.0;
      map_.setTime(tj);
      if (windowBlocked(state, swarm_arc)) {
        out = "predicted";
        plan_time = tj;
      }
    }
    map_.setTime(state.t);
    if (!out.empty()) return out;
  }
  if (spec_.stall_s > 0.0) {
    // The oldest sample at least stall_s old, and the progress made since.
    const auto it = std::find_if(progress_.rbegin(), progress_.rend(),
                                 [&](const auto& p) { return state.t - p.first >= spec_.stall_s - 1e-9; });
    if (it != progress_.rend() && swarm_arc - it->second < spec_.stall_progress_m &&
        state.reference_arc - swarm_arc > spec_.stall_lag_m)
      return "stall";
  }
  if (spec_.period_s > 0.0 && !state.formed && state.t - last_adopted_ >= spec_.period_s - 1e-9) return "period";
  return "";
}

std::vector<Vec2> Replanner::startCandidates(Vec2 start, bool& inside) const {
  // The start, then rings of 16 points 0.25 m apart out to twice the clearance (angle order on each
  // ring, so it is deterministic), each free at the clearance and reachable from the start in a
  // straight line. The planner decides which is valid (a grid planner also needs the start's cell).
  // A start inside an obstacle (one that appeared over the swarm) has no straight line out of it:
  // the rings then reach twice as far and need only be free themselves.
  inside = !map_.discFree(start, body_radius_) && map_.nearest(start).distance < 0.0;
  std::vector<Vec2> out;
  if (!inside) out.push_back(start);
  const double c = request_.clearance, step = 0.25, reach = (inside ? 4.0 : 2.0) * c;
  for (double r = step; r <= reach + 1e-9; r += step)
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 16.0;
      const Vec2 q = start + Vec2{std::cos(a), std::sin(a)} * r;
      if (map_.discFree(q, c) && (inside || map_.segmentFree(start, q, body_radius_))) out.push_back(q);
    }
  return out;
}

PlanRecord Replanner::plan(const SwarmSnapshot& state, const std::string& why, double map_time, double swarm_arc) {
  if (map_time != state.t) map_.setTime(map_time);
  const Vec2 centroid = snapshotCentroid(state);
  // From the negotiated reference; when it is not where the swarm is (an obstacle between the swarm
  // and it, or farther from the centroid than the swarm's own extent: estimates that a delayed or
  // isolated agent dragged away), from the swarm's own point on the path, then from its centroid.
  double extent = 2.0 * request_.clearance;
  for (std::size_t i = 0; i < state.positions.size(); ++i)
    if (state.health.empty() || state.health[i] == FaultKind::kHealthy)
      extent = std::max(extent, distance(state.positions[i], centroid));
  const bool centroid_free = map_.discFree(centroid, body_radius_);
  auto nearSwarm = [&](Vec2 q) {
    return distance(q, centroid) <= extent + 1e-9 && (!centroid_free || map_.segmentFree(centroid, q, body_radius_));
  };
  std::vector<Vec2> starts;
  // A stall means the reference ran ahead of a stuck swarm: a plan from the reference (at the goal,
  // often) would not help the swarm, so a stall plan starts where the swarm is.
  if (why != "stall" && nearSwarm(state.reference)) starts.push_back(state.reference);
  const Vec2 on_path = state.path->pointAt(swarm_arc);
  if (nearSwarm(on_path)) starts.push_back(on_path);
  starts.push_back(centroid);
  planners::PlanRequest req = request_;
  req.seed = core::splitmix64(request_.seed + plans_.size());
  PlanRecord rec;
  rec.t_s = state.t;
  rec.trigger = why;
  planner_.mapChanged();
  for (const Vec2& start : starts) {
    // A swarm pressed against an obstacle has its reference within the clearance of it: the plan
    // then starts from the nearest point that keeps the clearance, with the start itself prepended
    // (not when the start lies inside an obstacle: the plan then starts outside it).
    bool inside = false;
    const std::vector<Vec2> candidates = startCandidates(start, inside);
    for (const Vec2& q : candidates) {
      req.start = q;
      rec.start = inside ? q : start;
      rec.result = planner_.plan(req);
      if (rec.result.status == planners::PlanStatus::kInvalidStart) continue;
      if (planners::solved(rec.result.status) && q != start && !inside && !rec.result.path.empty()) {
        rec.result.path.insert(rec.result.path.begin(), start);
        rec.result.length = planners::pathLength(rec.result.path);
      }
      break;
    }
    if (candidates.empty()) rec.result.status = planners::PlanStatus::kInvalidStart;
    if (rec.result.status != planners::PlanStatus::kInvalidStart) break;
  }
  rec.adopted = planners::solved(rec.result.status) && !rec.result.path.empty();
  if (map_time != state.t) map_.setTime(state.t);
  return rec;
}

std::optional<std::vector<Vec2>> Replanner::update(const SwarmSnapshot& state) {
  if (state.t + 1e-9 < next_check_) return std::nullopt;
  next_check_ = state.t + spec_.check_period_s;
  map_.setTime(state.t);
  if (undiscovered_ > 0) discover(state);
  if (!spec_.enabled || !state.path) return std::nullopt;
  double map_time = state.t;
  const std::string why = trigger(state, map_time);
  if (why.empty()) return std::nullopt;
  if (state.t - last_attempt_ < spec_.min_interval_s - 1e-9) {
    // Refused by the interval: a blocked window is not yet answered, so it must fire again at the
    // first check the interval allows (it would otherwise stay "already blocked" for good).
    if (why == "blocked") was_blocked_ = false;
    return std::nullopt;
  }
  last_attempt_ = state.t;
  const double swarm_arc = progress_.empty() ? 0.0 : progress_.back().second;
  plans_.push_back(plan(state, why, map_time, swarm_arc));
  const PlanRecord& rec = plans_.back();
  if (why == "stall") progress_.clear();  // the next stall needs stall_s of its own
  if (!rec.adopted) return std::nullopt;
  last_adopted_ = state.t;
  progress_.clear();
  was_blocked_ = false;
  return rec.result.path;
}

}  // namespace swarmform::sim
