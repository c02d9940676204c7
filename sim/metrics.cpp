#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // delta is stored as float; the first gray ring is exactly 1/K up to float rounding.
  enter_limit_ = 1.0 / layers.levels() + 1e-6;
  count_.assign(static_cast<std::size_t>(layers.width()) * layers.height(), 0);
}

namespace {

// Adds kSign (+1 / -1) to the count of every black cell of the square of half-width `half` around
// (row, col), clipped to the w x h raster, that is not also in the square around (keep_row, keep_col)
// (keep_row < 0: no such square); `marked` follows the black cells whose count leaves / reaches 0.
template <int kSign>
void stampSquare(std::uint32_t* count, const std::uint8_t* black, int w, int h, int half, int row, int col,
                 int keep_row, int keep_col, std::size_t& marked) {
  const int r0 = std::max(0, row - half), r1 = std::min(h - 1, row + half);
  const int c0 = std::max(0, col - half), c1 = std::min(w - 1, col + half);
  int kr0 = keep_row - half, kr1 = keep_row + half;
  if (keep_row < 0) kr0 = kr1 = -1;  // rows are >= 0: no row is kept
  const int kc0 = keep_col - half, kc1 = keep_col + half;
  std::size_t m = marked;
  auto run = [&](std::size_t base, int a, int b) {
    for (int c = a; c <= b; ++c) {
      const std::size_t k = base + static_cast<std::size_t>(c);
      const std::uint32_t is_black = black[k] != 0;  // white cells are never counted
      if constexpr (kSign > 0) {
        const std::uint32_t before = count[k];
        count[k] = before + is_black;
        m += (before == 0) & is_black;
      } else {
        const std::uint32_t after = count[k] - is_black;
        count[k] = after;
        m -= (after == 0) & is_black;
      }
    }
  };
  auto rows = [&](int a, int b, int ca, int cb) {
    if (ca > cb) return;
    for (int r = a; r <= b; ++r) run(static_cast<std::size_t>(r) * static_cast<std::size_t>(w), ca, cb);
  };
  // Rows outside the kept square: the whole row span; rows inside: the columns left and right of it.
  const int kin0 = std::max(r0, kr0), kin1 = std::min(r1, kr1);
  if (kin0 > kin1) {
    rows(r0, r1, c0, c1);
  } else {
    rows(r0, kin0 - 1, c0, c1);
    rows(kin0, kin1, c0, std::min(c1, kc0 - 1));
    rows(kin0, kin1, std::max(c0, kc1 + 1), c1);
    rows(kin1 + 1, r1, c0, c1);
  }
  marked = m;
}

}  // namespace

std::size_t ShapeScorer::update(const formation::LayerFrame& frame, std::span<const Vec2> positions) {
  const std::size_t n = positions.size();
  if (row_.size() != n) {  // a different swarm: start from nothing marked
    std::fill(count_.begin(), count_.end(), 0);
    marked_ = 0;
    row_.assign(n, -1);
    col_.assign(n, -1);
  }
  const int w = layers_->width(), h = layers_->height();
  const std::uint8_t* const black = layers_->padded().black.data();
  const float* const delta = layers_->deltas().data();
  std::uint32_t* const count = count_.data();
  std::size_t in = 0, marked = marked_;
  for (std::size_t i = 0; i < n; ++i) {
    const formation::CellIndex c = layers_->cellOf(frame, positions[i]);
    const int row = c.inside ? c.row : -1, col = c.inside ? c.col : -1;
    if (c.inside && delta[static_cast<std::size_t>(row) * static_cast<std::size_t>(w) + col] <= enter_limit_) ++in;
    const int old_row = row_[i], old_col = col_[i];
    if (row == old_row && col == old_col) continue;
    // Only the cells of the old square not in the new one, and the reverse, change.
    if (old_row >= 0) stampSquare<-1>(count, black, w, h, half_, old_row, old_col, row, col, marked);
    if (row >= 0) stampSquare<+1>(count, black, w, h, half_, row, col, old_row, old_col, marked);
    row_[i] = row;
    col_[i] = col;
  }
  marked_ = marked;
  return in;
}

double ShapeScorer::coverage(const formation::Pose& pose, std::span<const Vec2> positions) {
  const std::size_t black = layers_->blackCount();
  if (black == 0) return 0.0;
  update(formation::LayerFrame(pose), positions);
  return static_cast<double>(marked_) / static_cast<double>(black);
}

void ShapeScorer::score(const formation::Pose& pose, std::span<const Vec2> positions, double& coverage,
                        double& entering) {
  const std::size_t in = update(formation::LayerFrame(pose), positions);
  const std::size_t black = layers_->blackCount();
  coverage = black == 0 ? 0.0 : static_cast<double>(marked_) / static_cast<double>(black);
  entering = positions.empty() ? 0.0 : static_cast<double>(in) / static_cast<double>(positions.size());
}

double ShapeScorer::entering(const formation::Pose& pose, std::span<const Vec2> positions) const {
  if (positions.empty()) return 0.0;
  const formation::LayerFrame frame(pose);
  std::size_t in = 0;
  for (const Vec2& p : positions) {
    const formation::CellIndex c = layers_->cellOf(frame, p);
    if (c.inside && layers_->delta(c.col, c.row) <= enter_limit_) ++in;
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
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i) {  // squared nearest distance, +inf without a neighbour
    double best = std::numeric_limits<double>::infinity();
    for (const std::uint32_t j : sensed.of(i)) best = std::min(best, (positions[j] - positions[i]).squaredNorm());
    d[i] = best;
  }
  // In place: entry i is read before it is overwritten.
  return uniformityFromNearest(d, r_sense, d);
}

double uniformityFromNearest(std::span<const double> nearest_d2, double r_sense, std::vector<double>& d) {
  const std::size_t n = nearest_d2.size();
  if (n == 0) return 0.0;
  d.resize(n);
  const double r2 = r_sense * r_sense;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = nearest_d2[i] <= r2 ? std::sqrt(nearest_d2[i]) : r_sense;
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
    : world_(world && !world->empty() ? world : nullptr), body_radius_(body_radius) {
  if (!world_) return;
  moves_.assign(world_->size(), 0);
  // An obstacle that changes (moves, appears or disappears: a door) is a dynamic one in the split.
  for (std::size_t i = 0; i < world_->size(); ++i) moves_[i] = world_->obstacles()[i].motion.active() ? 1 : 0;
  dynamic_ = world_->hasMotions();
}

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
// The same, counting only the new (agent << 32 | obstacle) keys whose obstacle moves.
std::size_t newMovingKeys(const std::vector<std::uint64_t>& prev, const std::vector<std::uint64_t>& next,
                          const std::vector<std::uint8_t>& moves) {
  std::size_t count = 0, a = 0;
  for (const std::uint64_t k : next) {
    while (a < prev.size() && prev[a] < k) ++a;
    if ((a == prev.size() || prev[a] != k) && moves[k & 0xffffffffULL]) ++count;
  }
  return count;
}
}  // namespace

void SafetyMonitor::update(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense) {
  update(positions, sensed, r_sense, {});
}

void SafetyMonitor::update(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense,
                           std::span<const std::uint8_t> skip_obstacles) {
  const std::size_t n = positions.size();
  const double contact2 = 4.0 * body_radius_ * body_radius_;
  next_pairs_.clear();
  nearest_.assign(n, std::numeric_limits<double>::infinity());
  double* const nearest = nearest_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const std::uint32_t> list = sensed.of(i);
    // Lists are ascending: the pairs i < j are the tail after the last j <= i.
    const std::uint32_t* j = list.data() + list.size();
    while (j != list.data() && j[-1] > i) --j;
    const Vec2 p = positions[i];
    double best = nearest[i];
    for (; j != list.data() + list.size(); ++j) {
      const double d2 = (positions[*j] - p).squaredNorm();
      best = std::min(best, d2);
      nearest[*j] = std::min(nearest[*j], d2);
      if (d2 < contact2) next_pairs_.push_back((static_cast<std::uint64_t>(i) << 32) | *j);
    }
    nearest[i] = best;
  }
  double min_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) min_d2 = std::min(min_d2, nearest[i]);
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
      // when it could set a new minimum or touch an obstacle. Obstacles that move or appear break that
      // bound, so with any of them every agent is queried every step.
      lower_bound_[i] -= distance(positions[i], last_[i]);
      last_[i] = positions[i];
      if (!skip_obstacles.empty() && skip_obstacles[i]) continue;
      if (!dynamic_ && lower_bound_[i] > std::max(min_clear_run_, body_radius_)) continue;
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
    if (dynamic_) moving_events_ += newMovingKeys(hits_, next_hits_, moves_);
  }
  hits_.swap(next_hits_);
  max_simultaneous_ = std::max(max_simultaneous_, pairs_.size() + hits_.size());
}

}  // namespace swarmform::sim
