#include "sim/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarmform::sim {

PathReference::PathReference(const std::vector<Vec2>& points) {
  if (points.empty()) throw std::invalid_argument("path reference: the path has no point");
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::invalid_argument("path reference: non-finite point");
    if (!points_.empty() && p == points_.back()) continue;
    const double s = points_.empty() ? 0.0 : cum_.back() + distance(points_.back(), p);
    points_.push_back(p);
    cum_.push_back(s);
  }
}

std::size_t PathReference::segmentAt(double s) const {
  // First vertex with cum > s, minus one; clamped to a valid segment.
  const auto it = std::upper_bound(cum_.begin(), cum_.end(), s);
  std::size_t i = it == cum_.begin() ? 0 : static_cast<std::size_t>(it - cum_.begin()) - 1;
  if (i + 1 >= points_.size()) i = points_.size() >= 2 ? points_.size() - 2 : 0;
  return i;
}

Vec2 PathReference::pointAt(double s) const {
  if (points_.size() == 1 || s <= 0.0) return points_.front();
  if (s >= length()) return points_.back();
  const std::size_t i = segmentAt(s);
  const double seg = cum_[i + 1] - cum_[i];
  const double u = (s - cum_[i]) / seg;
  return points_[i] + (points_[i + 1] - points_[i]) * u;
}

Vec2 PathReference::tangentAt(double s) const {
  if (points_.size() < 2) return {};
  const std::size_t i = segmentAt(std::clamp(s, 0.0, length()));
  return (points_[i + 1] - points_[i]).normalized();
}

double PathReference::project(Vec2 p) const {
  if (points_.size() == 1) return 0.0;
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec2 a = points_[i], ab = points_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const double d2 = (a + ab * u - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = cum_[i] + u * (cum_[i + 1] - cum_[i]);
    }
  }
  return best_s;
}

double PathReference::distanceTo(Vec2 p) const { return distance(pointAt(project(p)), p); }

}  // namespace swarmform::sim
