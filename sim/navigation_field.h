#pragma once
// A navigation function on the swarm's map (issue 29): the length of the shortest path to the goal
// over a grid of free cells, one Dijkstra from the goal per map change. The replanner's one path
// serves the swarm as a whole; an agent that a replan left behind an obstacle (inside the shape's
// gray band, where it pulls straight toward darker cells) asks this field which way leads around
// what the map knows. A query is a few cell reads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace swarmform::collision {
class ObstacleWorld;
}

namespace swarmform::sim {

using core::Vec2;

class NavigationField {
 public:
  // A grid of square cells of side `resolution` (m) over `bounds`.
  NavigationField(core::Bounds bounds, double resolution);

  // The field to `goal` on `map` as it is now: a cell is free when its centre keeps `clearance` from
  // every obstacle that does not move (moving ones are the agents' avoidance's business, not a map's);
  // 8-connected steps cost their length. Cells that cannot reach the goal stay unreachable.
  void build(const collision::ObstacleWorld& map, Vec2 goal, double clearance);

  // The unit direction from p down the field: toward the point the steepest descent reaches after
  // `lookahead` cells from p's cell (or from the nearest free cell within 2 cells when p's own cell is
  // blocked). Zero when p is off the grid, nothing reachable is near, or p is at the goal's cell.
  Vec2 direction(Vec2 p, int lookahead = 4) const;
  // Path length (m) from p's cell to the goal; +inf when unreachable or off the grid.
  double distanceToGoal(Vec2 p) const;
  // True when the segment a-b stays on reachable cells (sampled every half cell, both ends included):
  // the straight way is open on the map. False when it crosses a blocked or unreachable cell or
  // leaves the grid.
  bool lineClear(Vec2 a, Vec2 b) const;

  bool built() const { return built_; }
  Vec2 goal() const { return goal_; }  // of the last build
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  int cellOf(Vec2 p) const;  // -1 off the grid
  Vec2 centre(int cell) const;
  int descend(int cell) const;  // the neighbour with the smallest distance below the cell's own (-1: none)

  core::Bounds bounds_;
  double res_;
  int w_ = 0, h_ = 0;
  bool built_ = false;
  Vec2 goal_;
  std::vector<double> dist_;  // per cell, +inf: blocked or unreachable
};

}  // namespace swarmform::sim
