// cuboid, sphere, cylinder, capsule, cone, polyhedron: the 3D primitive geometries (docs/3d.md).
// Each builds one Solid; the 3D world (collision/solid_world.cpp) turns it into FCL's shape.
#include <cmath>
#include <string>

#include "collision/builder_util.h"
#include "collision/convex_hull3.h"
#include "collision/geometry_registry.h"

namespace swarmform::collision {

using core::ParamKind;
using core::Vec3;

namespace {

double positive(const EntryReader& entry, const std::string& key) {
  const double v = entry.number(key);
  if (!(v > 0.0)) entry.fail(key, key + " " + entry.scalar(key).value_or("") + " is not positive", "a number > 0");
  return v;
}

Pose3 poseOf(const EntryReader& entry) { return build::readPose(entry, "center"); }  // centre: a required key

core::ParamSpec centerKey() { return build::key("center", ParamKind::kList, "", "m", "[x, y, z]: centre of the solid"); }
core::ParamSpec rpyKey() {
  return build::key("rpy", ParamKind::kList, "[0, 0, 0]", "rad",
                    "[roll, pitch, yaw]: rotation about x, then y, then z (fixed axes) about the centre");
}

void add(GeometryRegistry& registry, std::string type, std::string description, std::vector<core::ParamSpec> params,
         GeometryBuilder build) {
  GeometryInfo info{std::move(type), std::move(description), std::move(params), std::move(build)};
  info.dimensions = GeometryDimensions::kSolid;
  registry.add(std::move(info));
}

}  // namespace

void registerSolidGeometry(GeometryRegistry& registry) {
  add(registry, "cuboid", "a box in 3D, rotated by rpy about its centre",
      {centerKey(), build::key("size", ParamKind::kList, "", "m", "[x, y, z], all > 0: side lengths before the rotation"),
       rpyKey()},
      [](const EntryReader& entry, std::vector<Obstacle>& out) {
        Solid s;
        s.kind = Solid::Kind::kBox;
        s.pose = poseOf(entry);
        s.size = entry.point3("size");
        if (!(s.size.x > 0.0 && s.size.y > 0.0 && s.size.z > 0.0))
          entry.fail("size", "size has a side <= 0", "[x, y, z] with x, y, z > 0");
        build::pushSolid(std::move(s), out);
      });
  add(registry, "sphere", "a ball", {centerKey(), build::realKey("radius", "", 0.0, build::kInf, "m", "radius", true)},
      [](const EntryReader& entry, std::vector<Obstacle>& out) {
        Solid s;
        s.kind = Solid::Kind::kSphere;
        s.pose.position = entry.point3("center");
        s.radius = positive(entry, "radius");
        build::pushSolid(std::move(s), out);
      });
  // Cylinder, capsule and cone share their keys: an axis along the local z, rotated by rpy.
  struct Round {
    const char* type;
    const char* description;
    const char* length;
    Solid::Kind kind;
  };
  for (const Round& round :
       {Round{"cylinder", "a solid cylinder, its axis along z before the rotation", "height along the axis",
              Solid::Kind::kCylinder},
        Round{"capsule", "a cylinder with hemispherical caps (every point within radius of a segment)",
              "length of the segment between the cap centres", Solid::Kind::kCapsule},
        Round{"cone", "a solid cone, its axis along z (apex up) before the rotation, centred half way up",
              "height from base to apex", Solid::Kind::kCone}}) {
    const Solid::Kind kind = round.kind;
    add(registry, round.type, round.description,
        {centerKey(), build::realKey("radius", "", 0.0, build::kInf, "m", "radius (of the base, for a cone)", true),
         build::realKey("length", "", 0.0, build::kInf, "m", round.length, kind != Solid::Kind::kCapsule), rpyKey()},
        [kind](const EntryReader& entry, std::vector<Obstacle>& out) {
          Solid s;
          s.kind = kind;
          s.pose = poseOf(entry);
          s.radius = positive(entry, "radius");
          s.length = entry.number("length");
          if (kind == Solid::Kind::kCapsule ? s.length < 0.0 : !(s.length > 0.0))
            entry.fail("length", "length " + entry.scalar("length").value_or("") + " is out of range",
                       kind == Solid::Kind::kCapsule ? "a number >= 0" : "a number > 0");
          build::pushSolid(std::move(s), out);
        });
  }
  add(registry, "polyhedron", "a convex polyhedron: the convex hull of its vertices",
      {build::key("vertices", ParamKind::kList, "", "m",
                  "[[x, y, z], ...]: at least 4 points spanning a volume, at most 128; the solid is their hull")},
      [](const EntryReader& entry, std::vector<Obstacle>& out) {
        Solid s;
        s.kind = Solid::Kind::kConvex;
        const long n = entry.listSize("vertices");
        if (n < 4) entry.fail("vertices", "vertices is not a list of at least 4 points", "[[x, y, z], ...]");
        if (n > static_cast<long>(kMaxHullPoints))
          entry.fail("vertices", "vertices has " + std::to_string(n) + " points",
                     "at most " + std::to_string(kMaxHullPoints));
        s.vertices = entry.points3("vertices");
        if (convexHullTriangles(s.vertices).empty())
          entry.fail("vertices", "the vertices are flat (they span no volume)", "4 or more points not on one plane");
        build::pushSolid(std::move(s), out);
      });
}

}  // namespace swarmform::collision
