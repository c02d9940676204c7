#pragma once
// The bridge between OMPL's 2D state space and the project's collision models (no OMPL include):
// what "free" means for one plan (an ObstacleWorld or an occupancy grid at the request's clearance),
// the OMPL validity checker and exact motion validator built on it, and the space information over
// the map bounds. Internal to planners/ompl/.
//
// Collision: state validity is the disc of the clearance radius (ObstacleWorld::discFree, or the grid
// test), and the motion validator is exact: the swept disc (ObstacleWorld::segmentFree), never
// sampled along the motion.
#include <vector>

#include "collision/occupancy_grid.h"  // OccupancyGrid, and ObstacleWorld declared
#include "core/vec2.h"
#include "planners/ompl/ompl_forward.h"

namespace swarmform::ompl_planners {

// What "free" means for one plan: the world (continuous) or the grid, at the request's clearance.
struct CollisionModel {
  const collision::ObstacleWorld* world = nullptr;
  const collision::OccupancyGrid* grid = nullptr;
  core::Bounds bounds;
  double clearance = 0.0;

  bool pointFree(core::Vec2 p) const;
  // Both ends inside the (convex) bounds keep the whole segment inside.
  bool segmentFree(core::Vec2 a, core::Vec2 b) const;
};

// The (x, y) of a RealVectorStateSpace state.
core::Vec2 toVec(const ompl::base::State* s);

// A set-up 2D RealVectorStateSpace over `bounds`. With a model: its validity checker (disc free,
// clearance for the max_min_clearance objective) and its exact motion validator, which hold a
// reference to `*model` (keep it alive while the space information is used). Without one
// (model == nullptr): every state valid, OMPL's default motion validator (for trying parameters out).
SpaceInformationPtr makeSpaceInformation(const core::Bounds& bounds, const CollisionModel* model);

// Keeps, from each kept vertex, the farthest later vertex it sees (exact segment check): O(n^2)
// checks at worst, a few dozen vertices in practice.
std::vector<core::Vec2> greedyShortcut(const std::vector<core::Vec2>& path, const CollisionModel& model);

}  // namespace swarmform::ompl_planners
