#pragma once
// The metrics of docs/metrics.md, computed every step. Shape metrics use the formation pose = mean of
// the agents' layer-pose estimates, the layer's cell side l, r_avoid and r_sense.
//   coverage   = |black cells marked| / |black cells|, where every agent whose cell is inside the
//                (padded) raster marks the square of +-floor(r_avoid / l) cells around its cell;
//   entering   = fraction of agents whose cell has delta <= 1/K (1 outside the raster);
//   uniformity = sum_i (d_i - mean d)^2, d_i = distance to the nearest neighbour within r_sense, or
//                r_sense when there is none (a sum, not divided by N; lower is better);
//   polarisation = ||sum v_i|| / sum ||v_i|| (0 when every agent is still).
// Safety (SafetyMonitor): minimum agent-agent centre distance, minimum agent-obstacle clearance
// (centre to obstacle surface; bodies overlap an obstacle when it is < body_radius), and collisions.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "formation/neighbours.h"
#include "formation/shape_layers.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::sim {

using core::Vec2;

// Mean of the poses: centre = arithmetic mean, heading = circular mean (atan2 of mean sin, cos).
// When every pose is the same, that pose exactly (no rounding drift).
formation::Pose meanPose(std::span<const formation::Pose> poses);

// Coverage and entering of a swarm. Keeps, per raster cell, how many agents' squares cover it and,
// per agent, the cell it was in at the last call, so a call only updates the agents whose cell
// changed (most agents stay in their cell for several steps): the counts are integers, so the
// values are exactly those of a recount from scratch, for any sequence of poses and positions.
class ShapeScorer {
 public:
  ShapeScorer(const formation::ShapeLayers& layers, double r_avoid);
  double coverage(const formation::Pose& pose, std::span<const Vec2> positions);
  double entering(const formation::Pose& pose, std::span<const Vec2> positions) const;
  // Both at once (one cell lookup per agent); the same values as coverage() and entering().
  void score(const formation::Pose& pose, std::span<const Vec2> positions, double& coverage, double& entering);
  int markHalfWidth() const { return half_; }  // floor(r_avoid / l)

 private:
  std::size_t update(const formation::LayerFrame& frame, std::span<const Vec2> positions);  // -> entering count

  const formation::ShapeLayers* layers_;
  int half_ = 0;
  double enter_limit_ = 0.0;
  std::vector<std::uint32_t> count_;     // per raster cell (black cells only): squares covering it
  std::vector<std::int32_t> row_, col_;  // per agent: its cell at the last call (row -1: outside the raster)
  std::size_t marked_ = 0;               // black cells with count > 0
};

double uniformity(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense);
// The same with a caller-owned buffer for the d_i (no allocation once it has grown).
double uniformity(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense,
                  std::vector<double>& scratch);
// uniformity from each agent's smallest squared neighbour distance (+inf or > r_sense^2: none), e.g.
// SafetyMonitor::nearestSquared(); `d` is scratch (it may hold nearest_d2 itself: computed in place).
double uniformityFromNearest(std::span<const double> nearest_d2, double r_sense, std::vector<double>& d);
double polarisation(std::span<const Vec2> velocities);

// Contacts and clearances over a run. A collision is an overlap EVENT: a pair of agents whose
// centres come closer than 2 body_radius, or an agent whose centre comes closer than body_radius to
// an obstacle; each contact counts once when it begins (a contact that lasts many steps is one
// collision; one that ends and begins again counts twice). maxSimultaneous() is the largest number of
// contacts present at one step.
class SafetyMonitor {
 public:
  // `world` may be null (no obstacles). Requires 2 body_radius <= the neighbour radius of `sensed`.
  SafetyMonitor(const collision::ObstacleWorld* world, double body_radius);

  // One state. `sensed` lists neighbours within r_sense (>= 2 body_radius) of `positions`.
  // minSeparation is taken over sensed pairs, so it is capped at r_sense (documented).
  void update(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense);
  // The same, with agents whose `skip_obstacles` flag is set left out of the obstacle checks (failed
  // agents, docs/uncertainty.md); an empty span skips none.
  void update(std::span<const Vec2> positions, const formation::Neighbours& sensed, double r_sense,
              std::span<const std::uint8_t> skip_obstacles);

  // Per agent, at the last update: the smallest squared distance to a sensed neighbour (over the
  // pairs i < j of `sensed`, counted for both agents), +inf without one. For a symmetric graph (the
  // spatial index's) this is the minimum over each agent's own list, so
  // uniformityFromNearest(nearestSquared(), r) == uniformity(positions, sensed, r) exactly.
  const std::vector<double>& nearestSquared() const { return nearest_; }

  std::size_t collisions() const { return agent_events_ + obstacle_events_; }
  std::size_t agentCollisions() const { return agent_events_; }
  std::size_t obstacleCollisions() const { return obstacle_events_; }
  // The part of obstacleCollisions() with obstacles that change: move, appear or disappear
  // (Obstacle::motion; issues 14, 29).
  std::size_t movingObstacleCollisions() const { return moving_events_; }
  std::size_t currentContacts() const { return pairs_.size() + hits_.size(); }
  std::size_t maxSimultaneous() const { return max_simultaneous_; }
  double minSeparation() const { return min_sep_run_; }           // over the run so far
  double lastMinSeparation() const { return min_sep_last_; }      // at the last update
  double minObstacleClearance() const { return min_clear_run_; }  // +inf without obstacles

 private:
  const collision::ObstacleWorld* world_;
  double body_radius_;
  std::vector<std::uint64_t> pairs_, next_pairs_;  // (i << 32 | j), i < j, sorted
  std::vector<std::uint64_t> hits_, next_hits_;    // (agent << 32 | obstacle), sorted
  std::vector<double> lower_bound_;                // per agent: a lower bound on its obstacle clearance
  std::vector<Vec2> last_;                         // positions at the last update (to shrink the bounds)
  std::vector<double> nearest_;                    // per agent: min squared distance to a sensed neighbour
  std::size_t agent_events_ = 0, obstacle_events_ = 0, moving_events_ = 0, max_simultaneous_ = 0;
  std::vector<std::uint8_t> moves_;  // per obstacle: it has a motion that moves it
  bool dynamic_ = false;             // some obstacle moves or appears (the clearance bound does not hold)
  double min_sep_run_ = std::numeric_limits<double>::infinity();
  double min_sep_last_ = std::numeric_limits<double>::infinity();
  double min_clear_run_ = std::numeric_limits<double>::infinity();
};

}  // namespace swarmform::sim
