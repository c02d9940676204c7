#pragma once
// The 3D obstacle world: the scenario's obstacles as FCL 3D geometry (2D pieces extruded between
// their heights, boxes, spheres, cylinders, capsules, cones, convex polyhedra, triangle meshes,
// OctoMap octrees) behind a small interface, for the planners' state and motion checks in 3D.
// FCL never appears in this header. The 2D world (collision/world.h) is unchanged by it.
#include <cstddef>
#include <memory>

#include "collision/obstacle.h"
#include "core/vec3.h"

namespace swarmform::collision {

class SolidWorld {
 public:
  SolidWorld();
  ~SolidWorld();
  SolidWorld(SolidWorld&&) noexcept;
  SolidWorld& operator=(SolidWorld&&) noexcept;
  SolidWorld(const SolidWorld&) = delete;
  SolidWorld& operator=(const SolidWorld&) = delete;

  // Adds an obstacle: its solids, and its 2D pieces extruded between z_min and z_max (skipped when
  // z_max <= z_min). Throws std::invalid_argument on a non-finite or degenerate piece. Returns its index.
  std::size_t add(const Obstacle& obstacle);
  std::size_t size() const;
  bool empty() const { return size() == 0; }

  // True when the closed sphere of radius r at p touches no obstacle. r = 0 tests the point.
  bool sphereFree(core::Vec3 p, double r) const;
  // True when the sphere of radius r swept along a->b (a capsule; a sphere when a == b) touches no
  // obstacle. One FCL collide of the capsule, no sampling along the segment.
  bool segmentFree(core::Vec3 a, core::Vec3 b, double r) const;
  // Distance from p to the nearest obstacle (0 inside or touching one; infinity for an empty world).
  double distance(core::Vec3 p) const;

  // Union of the obstacles' axis-aligned bounding boxes (all zero when empty).
  core::Bounds3 boundingBox() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmform::collision
