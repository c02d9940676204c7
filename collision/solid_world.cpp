#include "collision/solid_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "collision/convex_hull3.h"

namespace swarmform::collision {

// FCL's octree of an OctoMap tree (collision/geometry_octomap.cpp, the one file that holds OctoMap).
std::shared_ptr<fcl::CollisionGeometryd> fclOctree(const OctreeData& data);

using core::Vec3;

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
fcl::Vector3d toFcl(Vec3 v) { return {v.x, v.y, v.z}; }

fcl::Transform3d transformOf(const Pose3& pose) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = toFcl(pose.position);
  tf.linear() = (Eigen::AngleAxisd(pose.rpy[2], Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(pose.rpy[1], Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(pose.rpy[0], Eigen::Vector3d::UnitX()))
                    .toRotationMatrix();
  return tf;
}

void requirePositive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument(std::string(what) + " is not a positive finite length");
}

// A convex polyhedron from its vertices: FCL's Convex wants the faces too (its support function walks
// the edges of a large hull), so they come from the hull.
std::shared_ptr<fcl::CollisionGeometryd> convexOf(const std::vector<Vec3>& points) {
  const std::vector<std::array<std::uint32_t, 3>> faces = convexHullTriangles(points);
  if (faces.empty()) throw std::invalid_argument("the convex polyhedron is flat (its vertices span no volume)");
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (Vec3 p : points) vertices->push_back(toFcl(p));
  auto face_list = std::make_shared<std::vector<int>>();
  for (const auto& f : faces) face_list->insert(face_list->end(), {3, int(f[0]), int(f[1]), int(f[2])});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(faces.size()), face_list);
}

std::shared_ptr<fcl::CollisionGeometryd> meshOf(const Solid& s) {
  if (s.triangles.empty()) throw std::invalid_argument("the mesh has no triangles");
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points;
  for (Vec3 p : s.vertices) points.push_back(toFcl(p));
  std::vector<fcl::Triangle> tris;
  for (const auto& t : s.triangles) {
    for (std::uint32_t i : t)
      if (i >= s.vertices.size()) throw std::invalid_argument("a mesh triangle names a vertex it does not have");
    tris.emplace_back(t[0], t[1], t[2]);
  }
  model->beginModel();
  model->addSubModel(points, tris);
  model->endModel();
  return model;
}

std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const Solid& s) {
  switch (s.kind) {
    case Solid::Kind::kBox:
      requirePositive(s.size.x, "box size x");
      requirePositive(s.size.y, "box size y");
      requirePositive(s.size.z, "box size z");
      return std::make_shared<fcl::Boxd>(s.size.x, s.size.y, s.size.z);
    case Solid::Kind::kSphere:
      requirePositive(s.radius, "sphere radius");
      return std::make_shared<fcl::Sphered>(s.radius);
    case Solid::Kind::kCylinder:
      requirePositive(s.radius, "cylinder radius");
      requirePositive(s.length, "cylinder length");
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case Solid::Kind::kCapsule:
      requirePositive(s.radius, "capsule radius");
      if (!(std::isfinite(s.length) && s.length >= 0.0)) throw std::invalid_argument("capsule length is negative");
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case Solid::Kind::kCone:
      requirePositive(s.radius, "cone radius");
      requirePositive(s.length, "cone length");
      return std::make_shared<fcl::Coned>(s.radius, s.length);
    case Solid::Kind::kConvex:
      for (Vec3 v : s.vertices)
        if (!finite(v)) throw std::invalid_argument("a convex vertex is not finite");
      return convexOf(s.vertices);
    case Solid::Kind::kMesh:
      for (Vec3 v : s.vertices)
        if (!finite(v)) throw std::invalid_argument("a mesh vertex is not finite");
      return meshOf(s);
    case Solid::Kind::kOctree:
      if (!s.octree) throw std::invalid_argument("the octree is empty");
      return fclOctree(*s.octree);
  }
  throw std::logic_error("unknown solid kind");
}

// A 2D piece extruded between two heights: a circle is a cylinder (a point a thin one), a convex
// polygon a prism.
std::shared_ptr<fcl::CollisionGeometryd> prismOf(const std::vector<core::Vec2>& poly, double z0, double z1) {
  std::vector<Vec3> points;
  for (core::Vec2 v : poly) points.push_back({v.x, v.y, z0});
  for (core::Vec2 v : poly) points.push_back({v.x, v.y, z1});
  return convexOf(points);
}

}  // namespace

struct SolidWorld::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::size_t obstacles = 0;
  core::Bounds3 box;
  bool has_box = false;

  void addObject(std::shared_ptr<fcl::CollisionGeometryd> geometry, const fcl::Transform3d& tf) {
    auto object = std::make_unique<fcl::CollisionObjectd>(std::move(geometry), tf);
    object->computeAABB();
    const fcl::AABBd& a = object->getAABB();
    const core::Bounds3 b{a.min_[0], a.min_[1], a.min_[2], a.max_[0], a.max_[1], a.max_[2]};
    if (!has_box) {
      box = b;
      has_box = true;
    } else {
      box = {std::min(box.min_x, b.min_x), std::min(box.min_y, b.min_y), std::min(box.min_z, b.min_z),
             std::max(box.max_x, b.max_x), std::max(box.max_y, b.max_y), std::max(box.max_z, b.max_z)};
    }
    objects.push_back(std::move(object));
  }

  // Whether the query object touches any obstacle (AABB test first, then FCL's narrow phase).
  bool collides(const fcl::CollisionObjectd& query) const {
    const fcl::AABBd& qa = query.getAABB();
    fcl::CollisionRequestd request;
    for (const auto& o : objects) {
      if (!o->getAABB().overlap(qa)) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&query, o.get(), request, result) > 0) return true;
    }
    return false;
  }
};

SolidWorld::SolidWorld() : impl_(std::make_unique<Impl>()) {}
SolidWorld::~SolidWorld() = default;
SolidWorld::SolidWorld(SolidWorld&&) noexcept = default;
SolidWorld& SolidWorld::operator=(SolidWorld&&) noexcept = default;

std::size_t SolidWorld::add(const Obstacle& o) {
  for (const Solid& s : o.solids) {
    if (!finite(s.pose.position) || !std::isfinite(s.pose.rpy[0]) || !std::isfinite(s.pose.rpy[1]) ||
        !std::isfinite(s.pose.rpy[2]))
      throw std::invalid_argument(std::string(kindName(s.kind)) + " pose is not finite");
    impl_->addObject(geometryOf(s), transformOf(s.pose));
  }
  if (o.z_max > o.z_min) {
    if (!std::isfinite(o.z_min) || !std::isfinite(o.z_max)) throw std::invalid_argument("heights are not finite");
    for (const Circle& c : o.circles) {
      // A point obstacle is a vertical segment: a cylinder of a micrometre.
      const double r = std::max(c.radius, 1e-6);
      fcl::Transform3d tf = fcl::Transform3d::Identity();
      tf.translation() = fcl::Vector3d(c.center.x, c.center.y, 0.5 * (o.z_min + o.z_max));
      impl_->addObject(std::make_shared<fcl::Cylinderd>(r, o.z_max - o.z_min), tf);
    }
    for (const ConvexPolygon& p : o.convex_pieces)
      impl_->addObject(prismOf(p.vertices, o.z_min, o.z_max), fcl::Transform3d::Identity());
  }
  return impl_->obstacles++;
}

std::size_t SolidWorld::size() const { return impl_->obstacles; }

bool SolidWorld::sphereFree(Vec3 p, double r) const {
  if (impl_->objects.empty()) return true;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = toFcl(p);
  fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(std::max(r, 0.0)), tf);
  query.computeAABB();
  return !impl_->collides(query);
}

bool SolidWorld::segmentFree(Vec3 a, Vec3 b, double r) const {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len == 0.0) return sphereFree(a, r);
  if (impl_->objects.empty()) return true;
  // FCL's capsule lies along its local z axis, centred: rotate z onto a->b.
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = toFcl((a + b) * 0.5);
  tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), toFcl(d / len)).toRotationMatrix();
  fcl::CollisionObjectd query(std::make_shared<fcl::Capsuled>(std::max(r, 0.0), len), tf);
  query.computeAABB();
  return !impl_->collides(query);
}

double SolidWorld::distance(Vec3 p) const {
  double best = std::numeric_limits<double>::infinity();
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = toFcl(p);
  fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(0.0), tf);
  query.computeAABB();
  fcl::DistanceRequestd request;
  for (const auto& o : impl_->objects) {
    fcl::DistanceResultd result;
    fcl::distance(&query, o.get(), request, result);
    best = std::min(best, std::max(result.min_distance, 0.0));
  }
  return best;
}

core::Bounds3 SolidWorld::boundingBox() const { return impl_->has_box ? impl_->box : core::Bounds3{}; }

const char* kindName(Solid::Kind kind) {
  switch (kind) {
    case Solid::Kind::kBox: return "box";
    case Solid::Kind::kSphere: return "sphere";
    case Solid::Kind::kCylinder: return "cylinder";
    case Solid::Kind::kCapsule: return "capsule";
    case Solid::Kind::kCone: return "cone";
    case Solid::Kind::kConvex: return "convex";
    case Solid::Kind::kMesh: return "mesh";
    case Solid::Kind::kOctree: return "octree";
  }
  return "solid";
}

}  // namespace swarmform::collision
