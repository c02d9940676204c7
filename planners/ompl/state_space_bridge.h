#pragma once
// The bridge between OMPL's 2D and 3D state spaces and the project's collision models (no OMPL
// include): what "free" means for one plan (an ObstacleWorld or an occupancy grid at the request's
// clearance in 2D, the SolidWorld in 3D),
// the OMPL validity checker and exact motion validator built on it, and the space information over
// the map bounds. Internal to planners/ompl/.
//
// Collision: state validity is the disc of the clearance radius (ObstacleWorld::discFree, or the grid
// test), and the motion validator is exact: the swept disc (ObstacleWorld::segmentFree), never
// sampled along the motion. In 3D the same with a sphere: SolidWorld::sphereFree and the swept sphere
// (a capsule) of SolidWorld::segmentFree. The checkers are one template over the point type.
#include <vector>

#include "collision/occupancy_grid.h"  // OccupancyGrid, and ObstacleWorld declared
#include "core/vec2.h"
#include "core/vec3.h"
#include "planners/ompl/ompl_forward.h"

namespace swarmform::collision {
class SolidWorld;
}

namespace swarmform::ompl_planners {

// What "free" means for one plan: the world (continuous) or the grid, at the request's clearance;
// in 3D the solid world.
struct CollisionModel {
  const collision::ObstacleWorld* world = nullptr;
  const collision::OccupancyGrid* grid = nullptr;
  core::Bounds bounds;
  double clearance = 0.0;
  const collision::SolidWorld* solids = nullptr;  // 3D
  core::Bounds3 bounds3;                          // 3D

  bool pointFree(core::Vec2 p) const;
  // Both ends inside the (convex) bounds keep the whole segment inside.
  bool segmentFree(core::Vec2 a, core::Vec2 b) const;
  bool pointFree(core::Vec3 p) const;
  bool segmentFree(core::Vec3 a, core::Vec3 b) const;
  bool inBounds(core::Vec2 p) const { return bounds.contains(p); }
  bool inBounds(core::Vec3 p) const { return bounds3.contains(p); }
  // Distance to the nearest obstacle beyond the clearance (the max_min_clearance objective); 0 on a grid.
  double clearanceAt(core::Vec2 p) const;
  double clearanceAt(core::Vec3 p) const;
};

// The (x, y) or (x, y, z) of a RealVectorStateSpace state.
core::Vec2 toVec(const ompl::base::State* s);
core::Vec3 toVec3(const ompl::base::State* s);

// A set-up 2D RealVectorStateSpace over `bounds`. With a model: its validity checker (disc free,
// clearance for the max_min_clearance objective) and its exact motion validator, which hold a
// reference to `*model` (keep it alive while the space information is used). Without one
// (model == nullptr): every state valid, OMPL's default motion validator (for trying parameters out).
SpaceInformationPtr makeSpaceInformation(const core::Bounds& bounds, const CollisionModel* model);
// The same in 3D over `bounds` (the model's solid world).
SpaceInformationPtr makeSpaceInformation(const core::Bounds3& bounds, const CollisionModel* model);

// Keeps, from each kept vertex, the farthest later vertex it sees (exact segment check): O(n^2)
// checks at worst, a few dozen vertices in practice.
std::vector<core::Vec2> greedyShortcut(const std::vector<core::Vec2>& path, const CollisionModel& model);
std::vector<core::Vec3> greedyShortcut(const std::vector<core::Vec3>& path, const CollisionModel& model);

}  // namespace swarmform::ompl_planners
