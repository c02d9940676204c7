#pragma once
// A 3D obstacle piece as plain data (no FCL here): what a 3D geometry builder produces and the 3D
// world (collision/solid_world.h) turns into FCL's geometry. Local frames: a piece is defined around
// its own origin, the z axis is the axis of cylinders, capsules and cones, and `pose` places it.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace swarmform::collision {

// Position plus roll, pitch, yaw (rad; the rotation is Rz(yaw) Ry(pitch) Rx(roll), extrinsic x-y-z).
struct Pose3 {
  core::Vec3 position;
  std::array<double, 3> rpy{0.0, 0.0, 0.0};
};

// An OctoMap occupancy tree read by a builder; opaque outside collision/ (its .cpp files hold the
// octomap type).
struct OctreeData;

struct Solid {
  enum class Kind : std::uint8_t { kBox, kSphere, kCylinder, kCapsule, kCone, kConvex, kMesh, kOctree };
  Kind kind = Kind::kBox;
  Pose3 pose;
  core::Vec3 size;      // box: side lengths along the local axes (m)
  double radius = 0.0;  // sphere, cylinder, capsule, cone (base) radius (m)
  double length = 0.0;  // cylinder, capsule (between the cap centres), cone: along the local z axis (m)
  // convex: the polyhedron's vertices (its hull is the solid); mesh: the vertices of `triangles`.
  std::vector<core::Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // mesh: closed (watertight), outward or not
  std::shared_ptr<const OctreeData> octree;             // kOctree: the occupied leaves are the solid
};

// "box", "sphere", ... for messages and figures.
const char* kindName(Solid::Kind kind);

}  // namespace swarmform::collision
