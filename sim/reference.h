#pragma once
// The formation reference (docs/controllers.md): a point moving along the planned path (a polyline) at a
// constant speed, with arc-length lookups for the carrot P_c,i(k+m) of eq. 14.
#include <cstddef>
#include <vector>

#include "core/vec2.h"

namespace swarmform::sim {

using core::Vec2;

// A polyline parametrised by arc length s in [0, length()]. Zero-length segments are dropped.
class PathReference {
 public:
  PathReference() = default;
  // At least one point (a single point is a path of length 0). Throws std::invalid_argument if empty
  // or not finite.
  explicit PathReference(const std::vector<Vec2>& points);

  double length() const { return cum_.empty() ? 0.0 : cum_.back(); }
  const std::vector<Vec2>& points() const { return points_; }
  // The point at arc length s (clamped to [0, length]).
  Vec2 pointAt(double s) const;
  // Unit tangent of the segment containing s (the later segment at a vertex); zero for a point path.
  Vec2 tangentAt(double s) const;
  // Arc length of the point of the path nearest to p (ties: the smallest s, so it is deterministic).
  double project(Vec2 p) const;
  // Distance from p to the path.
  double distanceTo(Vec2 p) const;

 private:
  std::size_t segmentAt(double s) const;  // index of segment [i, i+1] containing s
  std::vector<Vec2> points_;
  std::vector<double> cum_;  // cum_[i] = arc length at points_[i]
};

// The reference's motion: s(t) = min(speed * t, length).
struct ReferenceMotion {
  double speed = 1.0;  // m/s
  double arcAt(double t, double length) const {
    const double s = speed * t;
    return s < length ? s : length;
  }
};

// The carrot of eq. 14 for one agent: the path point `lookahead` metres ahead of the arc-length
// position of the agent's reference estimate (clamped at the path's end, so it becomes the goal).
inline Vec2 carrot(const PathReference& path, Vec2 estimate, double lookahead) {
  return path.pointAt(path.project(estimate) + lookahead);
}

}  // namespace swarmform::sim
