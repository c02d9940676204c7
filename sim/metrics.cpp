#include "sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "collision/world.h"

namespace swarmform::sim {

formation::Pose meanPose(std::span<const formation::Pose> poses) {
  if (poses.empty()) return {};
  bool same = true;
  for (const formation::Pose& p : poses) {
    if (!(p.center == poses[0].center) || p.heading != poses[0].heading) {
      same = false;
      break;
    }
  }
  if (same) return poses[0];
  Vec2 c;
  double s = 0.0, co = 0.0;
  for (const formation::Pose& p : poses) {
    c += p.center;
    s += std::sin(p.heading);
    co += std::cos(p.heading);
  }
  const double n = static_cast<double>(poses.size());
  return {c / n, std::atan2(s / n, co / n)};
}

ShapeScorer::ShapeScorer(const formation::ShapeLayers& layers, double r_avoid) : layers_(&layers) {
  half_ = static_cast<int>(std::floor(r_avoid / layers.cellSide()));
  stamp_.assign(static_cast<std::size_t>(layers.width()) * layers.height(), 0);
}

double ShapeScorer::coverage(const formation::Pose& pose, std::span<const Vec2> positions) {
  const std::size_t black = layers_->blackCount();
  if (black == 0) return 0.0;
  if (++gen_ == 0) {  // wrapped: clear once every 2^32 calls
    std::fill(stamp_.begin(), stamp_.end(), 0);
    gen_ = 1;
  }
  const int w = layers_->width(), h = layers_->height();
  const formation::LayerFrame frame(pose);  // cos/sin once, not per agent
  std::size_t marked = 0;
  for (const Vec2& p : positions) {
    const formation::CellIndex c = layers_->cellOf(frame, p);
    if (!c.inside) continue;
    const int r0 = std::max(0, c.row - half_), r1 = std::min(h - 1, c.row + half_);
    const int c0 = std::max(0, c.col - half_), c1 = std::min(w - 1, c.col + half_);
    for (int r = r0; r <= r1; ++r) {
      std::uint32_t* row = stamp_.data() + static_cast<std::size_t>(r) * w;
      for (int col = c0; col <= c1; ++col) {
        if (row[col] == gen_) continue;
        row[col] = gen_;
        if (layers_->isBlack(col, r)) ++marked;
      }
    }
  }
  return static_cast<double>(marked) / static_cast<double>(black);
}

double ShapeScorer::entering(const formation::Pose& pose, std::span<const Vec2> positions) const {
  if (positions.empty()) return 0.0;
  // delta is stored as float; the first gray ring is exactly 1/K up to float rounding.
  const double limit = 1.0 / layers_->levels() + 1e-6;
  const formation::LayerFrame frame(pose);
  std::size_t in = 0;
  for (const Vec2& p : positions) {
    const formation::CellIndex c = layers_->cellOf(frame, p);
    if (c.inside && layers_->delta(c.col, c.row) <= limit) ++in;
  }
  return static_cast<double>(in) / static_cast<double>(positions.size());
}

double uniformity(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense) {
  std::vector<double> scratch;
  return uniformity(positions, sensed, r_sense, scratch);
}

double uniformity(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense,
                  std::vector<double>& d) {
  const std::size_t n = positions.size();
  if (n == 0) return 0.0;
  d.resize(n);
  const double r2 = r_sense * r_sense;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double best = r2;
    bool any = false;
    for (const std::uint32_t j : sensed.of(i)) {
      const double d2 = (positions[j] - positions[i]).squaredNorm();
      if (d2 <= r2 && (!any || d2 < best)) {
        best = d2;
        any = true;
      }
    }
    d[i] = any ? std::sqrt(best) : r_sense;
    sum += d[i];
  }
  const double mean = sum / static_cast<double>(n);
  double u = 0.0;
  for (std::size_t i = 0; i < n; ++i) u += (d[i] - mean) * (d[i] - mean);
  return u;
}

double polarisation(std::span<const Vec2> velocities) {
  Vec2 sum;
  double norms = 0.0;
  for (const Vec2& v : velocities) {
    sum += v;
    norms += v.norm();
  }
  return norms > 0.0 ? sum.norm() / norms : 0.0;
}

SafetyMonitor::SafetyMonitor(const collision::ObstacleWorld* world, double body_radius)
    : world_(world && !world->empty() ? world : nullptr), body_radius_(body_radius) {}

namespace {
// Events = keys in `next` that are not in `prev` (both sorted).
std::size_t newKeys(const std::vector<std::uint64_t>& prev, const std::vector<std::uint64_t>& next) {
  std::size_t count = 0, a = 0;
  for (const std::uint64_t k : next) {
    while (a < prev.size() && prev[a] < k) ++a;
    if (a == prev.size() || prev[a] != k) ++count;
  }
  return count;
}
}  // namespace

void SafetyMonitor::update(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense) {
  const std::size_t n = positions.size();
  const double contact2 = 4.0 * body_radius_ * body_radius_;
  next_pairs_.clear();
  double min_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::uint32_t j : sensed.of(i)) {
      if (j <= i) continue;
      const double d2 = (positions[j] - positions[i]).squaredNorm();
      min_d2 = std::min(min_d2, d2);
      if (d2 < contact2) next_pairs_.push_back((static_cast<std::uint64_t>(i) << 32) | j);
    }
  }
  // Lists are ascending per agent and i ascends, so next_pairs_ is already sorted.
  agent_events_ += newKeys(pairs_, next_pairs_);
  pairs_.swap(next_pairs_);
  min_sep_last_ = std::min(std::sqrt(min_d2), r_sense);
  min_sep_run_ = std::min(min_sep_run_, min_sep_last_);

  next_hits_.clear();
  if (world_) {
    if (lower_bound_.size() != n) {
      lower_bound_.assign(n, -std::numeric_limits<double>::infinity());
      last_.assign(positions.begin(), positions.end());
    }
    std::vector<collision::NearestPoint> within;
    for (std::size_t i = 0; i < n; ++i) {
      // The clearance shrinks by at most the distance moved, so an agent needs an exact query only
      // when it could set a new minimum or touch an obstacle.
      lower_bound_[i] -= distance(positions[i], last_[i]);
      last_[i] = positions[i];
      if (lower_bound_[i] > std::max(min_clear_run_, body_radius_)) continue;
      const collision::NearestPoint np = world_->nearest(positions[i]);
      lower_bound_[i] = np.distance;
      min_clear_run_ = std::min(min_clear_run_, np.distance);
      if (np.distance < body_radius_) {
        world_->nearestWithin(positions[i], body_radius_, within);
        for (const collision::NearestPoint& q : within) {
          if (q.distance < body_radius_) next_hits_.push_back((static_cast<std::uint64_t>(i) << 32) | q.obstacle);
        }
      }
    }
    obstacle_events_ += newKeys(hits_, next_hits_);
  }
  hits_.swap(next_hits_);
  max_simultaneous_ = std::max(max_simultaneous_, pairs_.size() + hits_.size());
}

}  // namespace swarmform::sim
