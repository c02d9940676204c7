// The navigation function on the swarm's map (sim/navigation_field.h).
#include "sim/navigation_field.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>

#include "collision/world.h"

namespace swarmform::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

NavigationField::NavigationField(core::Bounds bounds, double resolution) : bounds_(bounds), res_(resolution) {
  w_ = std::max(1, static_cast<int>(std::ceil(bounds.width() / resolution - 1e-9)));
  h_ = std::max(1, static_cast<int>(std::ceil(bounds.height() / resolution - 1e-9)));
  dist_.assign(static_cast<std::size_t>(w_) * h_, kInf);
}

int NavigationField::cellOf(Vec2 p) const {
  const int c = static_cast<int>(std::floor((p.x - bounds_.min_x) / res_));
  const int r = static_cast<int>(std::floor((p.y - bounds_.min_y) / res_));
  if (c < 0 || r < 0 || c >= w_ || r >= h_) return -1;
  return r * w_ + c;
}

Vec2 NavigationField::centre(int cell) const {
  return {bounds_.min_x + (cell % w_ + 0.5) * res_, bounds_.min_y + (cell / w_ + 0.5) * res_};
}

void NavigationField::build(const collision::ObstacleWorld& map, Vec2 goal, double clearance) {
  const std::size_t cells = dist_.size();
  std::vector<std::uint8_t> free(cells, 1);
  std::vector<collision::NearestPoint> near;
  for (std::size_t k = 0; k < cells; ++k) {
    map.nearestWithin(centre(static_cast<int>(k)), clearance, near);
    for (const collision::NearestPoint& q : near)
      if (!map.obstacles()[q.obstacle].motion.moves()) free[k] = 0;
  }
  dist_.assign(cells, kInf);
  built_ = true;
  goal_ = goal;
  const int g = cellOf(goal);
  if (g < 0) return;
  // The goal's cell is the source even when an obstacle's clearance covers it.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist_[static_cast<std::size_t>(g)] = 0.0;
  open.push({0.0, g});
  while (!open.empty()) {
    const auto [d, cell] = open.top();
    open.pop();
    if (d > dist_[static_cast<std::size_t>(cell)]) continue;
    const int c = cell % w_, r = cell / w_;
    for (int k = 0; k < 8; ++k) {
      const int nc = c + kDc[k], nr = r + kDr[k];
      if (nc < 0 || nr < 0 || nc >= w_ || nr >= h_) continue;
      const int n = nr * w_ + nc;
      if (!free[static_cast<std::size_t>(n)]) continue;
      // A diagonal step needs both cells beside it free (no corner cutting past an obstacle).
      if (k >= 4 && (!free[static_cast<std::size_t>(r * w_ + nc)] || !free[static_cast<std::size_t>(nr * w_ + c)]))
        continue;
      const double nd = d + (k >= 4 ? std::numbers::sqrt2 : 1.0) * res_;
      if (nd < dist_[static_cast<std::size_t>(n)]) {
        dist_[static_cast<std::size_t>(n)] = nd;
        open.push({nd, n});
      }
    }
  }
}

int NavigationField::descend(int cell) const {
  const int c = cell % w_, r = cell / w_;
  int best = -1;
  double bd = dist_[static_cast<std::size_t>(cell)];
  for (int k = 0; k < 8; ++k) {
    const int nc = c + kDc[k], nr = r + kDr[k];
    if (nc < 0 || nr < 0 || nc >= w_ || nr >= h_) continue;
    const int n = nr * w_ + nc;
    if (dist_[static_cast<std::size_t>(n)] < bd) bd = dist_[static_cast<std::size_t>(n)], best = n;
  }
  return best;
}

Vec2 NavigationField::direction(Vec2 p, int lookahead) const {
  int cell = cellOf(p);
  if (cell < 0 || !built_) return {};
  if (!std::isfinite(dist_[static_cast<std::size_t>(cell)])) {
    // Pressed against an obstacle, the agent's own cell may be within the clearance: the nearest
    // reachable cell within 2 cells (the smallest distance on ties, then the lowest index) instead.
    const int c = cell % w_, r = cell / w_;
    int best = -1;
    double bd2 = kInf, bdist = kInf;
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc) {
        const int nc = c + dc, nr = r + dr;
        if (nc < 0 || nr < 0 || nc >= w_ || nr >= h_) continue;
        const int n = nr * w_ + nc;
        const double dn = dist_[static_cast<std::size_t>(n)];
        if (!std::isfinite(dn)) continue;
        const double d2 = (centre(n) - p).squaredNorm();
        if (d2 < bd2 - 1e-12 || (d2 < bd2 + 1e-12 && dn < bdist)) bd2 = d2, bdist = dn, best = n;
      }
    if (best < 0) return {};
    cell = best;
  }
  int at = cell;
  for (int k = 0; k < lookahead; ++k) {
    const int next = descend(at);
    if (next < 0) break;
    at = next;
  }
  const Vec2 to = centre(at) - p;
  return to.squaredNorm() > 1e-12 ? to.normalized() : Vec2{};
}

bool NavigationField::lineClear(Vec2 a, Vec2 b) const {
  if (!built_) return false;
  const double len = distance(a, b);
  const int samples = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res_))));
  for (int k = 0; k <= samples; ++k) {
    const int cell = cellOf(a + (b - a) * (static_cast<double>(k) / samples));
    if (cell < 0 || !std::isfinite(dist_[static_cast<std::size_t>(cell)])) return false;
  }
  return true;
}

double NavigationField::distanceToGoal(Vec2 p) const {
  const int cell = cellOf(p);
  return cell < 0 ? kInf : dist_[static_cast<std::size_t>(cell)];
}

}  // namespace swarmform::sim
