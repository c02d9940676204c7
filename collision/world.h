#pragma once
// The obstacle world: one source of truth for planners (validity and motion checks), the occupancy
// grid (rasterisation), the agents' avoidance (eq. 17) and the collision count. Backed by FCL
// (tall prisms in a dynamic AABB tree broad phase); FCL never appears in this header.
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "collision/obstacle.h"
#include "core/vec2.h"

namespace swarmform::collision {

// Result of a distance query from a point.
struct NearestPoint {
  core::Vec2 point;                                                 // nearest point on the obstacle boundary
  double distance = std::numeric_limits<double>::infinity();  // signed: negative inside the obstacle
  std::size_t obstacle = static_cast<std::size_t>(-1);        // index into ObstacleWorld::obstacles()
  core::Vec2 velocity;  // the obstacle's velocity now (zero unless it moves; issue 14)
};

class ObstacleWorld {
 public:
  ObstacleWorld();
  ~ObstacleWorld();
  ObstacleWorld(ObstacleWorld&&) noexcept;
  ObstacleWorld& operator=(ObstacleWorld&&) noexcept;
  ObstacleWorld(const ObstacleWorld&) = delete;
  ObstacleWorld& operator=(const ObstacleWorld&) = delete;

  // Adds an obstacle (validated: finite coordinates, radius >= 0, convex CCW pieces); returns its index.
  std::size_t add(Obstacle obstacle);
  const std::vector<Obstacle>& obstacles() const;
  std::size_t size() const;
  bool empty() const { return size() == 0; }

  // Signed distance from p to the nearest obstacle and the nearest point on it. Infinite distance when
  // the world is empty. Thread-safe (const queries may run concurrently).
  NearestPoint nearest(core::Vec2 p) const;

  // One entry per obstacle whose signed distance from p is < radius (the nearest point of that
  // obstacle), appended to `out` (cleared first), ordered by obstacle index. This is eq. 17's P_avo
  // for obstacles. Cost O(log M + k) through the broad phase.
  void nearestWithin(core::Vec2 p, double radius, std::vector<NearestPoint>& out) const;

  // True when the closed disc of radius r at p touches no obstacle (signed distance >= r).
  bool discFree(core::Vec2 p, double r) const;

  // True when the disc of radius r swept along the segment a->b (a capsule) touches no obstacle.
  // Exact (no sampling).
  bool segmentFree(core::Vec2 a, core::Vec2 b, double r) const;

  // Number of obstacles the disc of radius r at p overlaps (penetration, not touching).
  std::size_t countOverlaps(core::Vec2 p, double r) const;

  // Moving obstacles (issue 14). Every query sees the world at time(): obstacles with a motion
  // (Obstacle::motion) are where poseAt() puts them, absent ones are skipped. setTime() moves them
  // and updates the broad phase in place (no rebuild). Not concurrent with queries.
  void setTime(double t);
  double time() const;
  bool hasMotions() const;
  // The current pose of obstacle i (identity and present for a static one).
  const Pose& pose(std::size_t obstacle) const;
  // Whether obstacle i is there now (false before its appear / after its disappear time).
  bool present(std::size_t obstacle) const { return pose(obstacle).present; }
  // The geometry of obstacle i where it is now (its circles and convex pieces moved; the outline too).
  Obstacle currentShape(std::size_t obstacle) const;
  // Puts obstacle i at `pose` now (a caller driving the world step by step, e.g. the Python API):
  // the same move setTime() makes for a motion, so it lasts until the obstacle's own motion (if it
  // has one) moves it at the next setTime(). Not concurrent with queries.
  void setPose(std::size_t obstacle, const Pose& pose);
  // Unknown obstacles (issue 14): a hidden obstacle is skipped by every query, like an absent one, so
  // a copy of the world with the undiscovered obstacles hidden is the swarm's map. The broad phase is
  // updated in place. Not concurrent with queries.
  void setHidden(std::size_t obstacle, bool hidden);
  bool hidden(std::size_t obstacle) const;

  // Union of all obstacles' bounding boxes as added (empty Bounds when the world is empty).
  core::Bounds boundingBox() const;

  // Signed distance from p to obstacle i alone (its nearest piece; inside a multi-piece obstacle the
  // depth is that of the deepest piece containing p, a lower bound of the union's depth; the sign is
  // exact).
  NearestPoint nearestTo(std::size_t obstacle, core::Vec2 p) const;

  // Reference implementations for tests and benchmarks: no broad phase, every piece is tested.
  NearestPoint nearestBruteForce(core::Vec2 p) const;  // the exact 2D narrow phase
  void nearestWithinBruteForce(core::Vec2 p, double radius, std::vector<NearestPoint>& out) const;
  // FCL's own narrow phase (fcl::distance with signed distance, GJK/libccd) of a zero-radius sphere at
  // (p, 0) against every prism; its nearest point is FCL's (GJK tolerance ~1e-6 m).
  NearestPoint nearestFcl(core::Vec2 p) const;
  // FCL collide of an in-plane capsule (fcl::Capsuled rotated along a->b) with every prism.
  bool segmentFreeFcl(core::Vec2 a, core::Vec2 b, double r) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmform::collision
