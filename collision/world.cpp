#include "collision/world.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>

#include "collision/box_cover.h"
#include "collision/geometry2d.h"

namespace swarmform::collision {

using core::Bounds;
using core::Vec2;

namespace {

// One convex piece of an obstacle: what the broad phase stores as one FCL object.
struct Piece {
  std::size_t obstacle = 0;
  bool is_circle = false;
  Circle circle;
  std::vector<Vec2> poly;  // CCW convex
  Bounds box;
  bool active = true;  // false while its obstacle is absent (issue 14): every query skips it
};

// Where a moving obstacle's piece is: the written geometry turned about the anchor and shifted.
Vec2 moved(Vec2 v, Vec2 anchor, const Pose& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Vec2 d = v - anchor;
  return Vec2{anchor.x + c * d.x - s * d.y, anchor.y + s * d.x + c * d.y} + pose.offset;
}

geom::SignedResult pieceSigned(const Piece& pc, Vec2 p) {
  return pc.is_circle ? geom::pointSigned(p, pc.circle) : geom::pointSigned(p, pc.poly);
}

double pieceSegmentSigned(const Piece& pc, Vec2 a, Vec2 b) {
  return pc.is_circle ? geom::segmentSigned(a, b, pc.circle) : geom::segmentSigned(a, b, pc.poly);
}

// The query "shape" of a broad-phase traversal: only its AABB is read by FCL's dynamic AABB tree, so
// we set the box directly. One per thread (the constructor touches its geometry).
class QueryObject : public fcl::CollisionObjectd {
 public:
  QueryObject() : fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(0.0)) {}
  void setBox(double x0, double y0, double x1, double y1) {
    aabb.min_ = fcl::Vector3d(x0, y0, 0.0);
    aabb.max_ = fcl::Vector3d(x1, y1, 0.0);
  }
};

// A piece's FCL object. Its world AABB is set from the piece's exact 2D bounds, as a thin slab around
// z = 0: FCL's own AABB of a rotated shape is the box around its bounding sphere, which for a tall
// prism is tens of metres wide, and a tall AABB would make the tree's top-down build split along z.
class PieceObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void setPlanarAabb(const Bounds& b) {
    aabb.min_ = fcl::Vector3d(b.min_x, b.min_y, -1e-3);
    aabb.max_ = fcl::Vector3d(b.max_x, b.max_y, 1e-3);
  }
};

QueryObject& queryObject() {
  thread_local QueryObject q;
  return q;
}

std::size_t pieceIndex(const fcl::CollisionObjectd* o) {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(o->getUserData()));
}

void checkPoint(Vec2 p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw std::invalid_argument(std::string(what) + ": query point is not finite");
}

void checkRadius(double r, const char* what) {
  if (std::isnan(r)) throw std::invalid_argument(std::string(what) + ": radius is NaN");
}

// A tall prism so that FCL's penetration depth is the in-plane one (a flat shape would let the
// vertical direction win).
double prismHeight(const Bounds& b) { return std::max(100.0, 20.0 * std::hypot(b.width(), b.height())); }

std::shared_ptr<fcl::Convexd> makePrism(const std::vector<Vec2>& poly, double h) {
  const int n = static_cast<int>(poly.size());
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  verts->reserve(2 * n);
  for (const Vec2& v : poly) verts->emplace_back(v.x, v.y, -0.5 * h);
  for (const Vec2& v : poly) verts->emplace_back(v.x, v.y, 0.5 * h);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // top, CCW seen from above
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom, reversed
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // sides, outward normals
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(verts, n + 2, faces);
}

// A CCW quadrilateral with right angles: its centre and side lengths (first side, second side).
bool isRectangle(const std::vector<Vec2>& q, Vec2& centre, Vec2& size) {
  if (q.size() != 4) return false;
  for (int i = 0; i < 4; ++i) {
    const Vec2 e1 = q[(i + 1) % 4] - q[i], e2 = q[(i + 2) % 4] - q[(i + 1) % 4];
    if (std::abs(e1.dot(e2)) > 1e-12 * e1.norm() * e2.norm()) return false;
  }
  centre = (q[0] + q[1] + q[2] + q[3]) * 0.25;
  size = {distance(q[0], q[1]), distance(q[1], q[2])};
  return true;
}

}  // namespace

struct ObstacleWorld::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<Piece> pieces;
  std::vector<std::unique_ptr<PieceObject>> objects;
  // Mutable: a const query may rebuild the tree (under the mutex) after a batch of add() calls.
  mutable fcl::DynamicAABBTreeCollisionManagerd manager;
  mutable std::mutex rebuild_mutex;
  mutable std::atomic<bool> dirty{false};
  mutable std::size_t built_count = 0;  // pieces in the tree at its last top-down build
  Bounds bbox;
  bool any = false;
  // Exact "no candidate" pre-check in front of the tree, rebuilt by the first query after add().
  mutable BoxCover cover;
  mutable std::atomic<bool> cover_stale{true};
  // Moving obstacles: the written pieces and FCL transforms, the pieces of each obstacle, poses.
  std::vector<Piece> base_pieces;
  std::vector<fcl::Transform3d> base_tf;
  std::vector<std::vector<std::size_t>> obstacle_pieces;
  std::vector<Pose> poses;
  std::vector<std::size_t> moving;  // obstacles whose motion is active
  std::vector<std::uint8_t> hidden;  // per obstacle: skipped by queries (setHidden)
  double time = 0.0;

  void applyPose(std::size_t obstacle, const Pose& pose, std::vector<fcl::CollisionObjectd*>& touched) {
    poses[obstacle] = pose;
    const Motion& m = obstacles[obstacle].motion;
    const Vec2 a = m.anchor;
    const fcl::Transform3d M = fcl::Translation3d(fcl::Vector3d(a.x + pose.offset.x, a.y + pose.offset.y, 0.0)) *
                               Eigen::AngleAxisd(pose.theta, fcl::Vector3d::UnitZ()) *
                               fcl::Translation3d(fcl::Vector3d(-a.x, -a.y, 0.0));
    for (std::size_t i : obstacle_pieces[obstacle]) {
      Piece& pc = pieces[i];
      const Piece& base = base_pieces[i];
      pc.active = pose.present && !hidden[obstacle];
      if (pc.is_circle) {
        pc.circle.center = moved(base.circle.center, a, pose);
        pc.box = {pc.circle.center.x - pc.circle.radius, pc.circle.center.y - pc.circle.radius,
                  pc.circle.center.x + pc.circle.radius, pc.circle.center.y + pc.circle.radius};
      } else {
        for (std::size_t k = 0; k < pc.poly.size(); ++k) pc.poly[k] = moved(base.poly[k], a, pose);
        pc.box = {pc.poly[0].x, pc.poly[0].y, pc.poly[0].x, pc.poly[0].y};
        for (const Vec2& v : pc.poly) {
          pc.box.min_x = std::min(pc.box.min_x, v.x);
          pc.box.min_y = std::min(pc.box.min_y, v.y);
          pc.box.max_x = std::max(pc.box.max_x, v.x);
          pc.box.max_y = std::max(pc.box.max_y, v.y);
        }
      }
      PieceObject& obj = *objects[i];
      obj.setTransform(M * base_tf[i]);
      // An absent piece's box is parked far away, so the broad phase never offers it.
      obj.setPlanarAabb(pc.active ? pc.box : Bounds{1e15, 1e15, 1e15, 1e15});
      touched.push_back(&obj);
    }
  }

  void addPiece(Piece pc) {
    const std::size_t index = pieces.size();
    const double h = prismHeight(pc.box);
    std::unique_ptr<PieceObject> obj;
    if (pc.is_circle) {
      // FCL needs a positive radius; a point's object is a hair wide, only its AABB is used by queries.
      auto cyl = std::make_shared<fcl::Cylinderd>(std::max(pc.circle.radius, 1e-9), h);
      obj = std::make_unique<PieceObject>(
          cyl, fcl::Transform3d(fcl::Translation3d(fcl::Vector3d(pc.circle.center.x, pc.circle.center.y, 0.0))));
    } else if (Vec2 centre, size; isRectangle(pc.poly, centre, size)) {
      // Rectangles (boxes, raster cells) as fcl::Box: cheaper to build than a Convex, same geometry.
      const Vec2 e = pc.poly[1] - pc.poly[0];
      const fcl::Matrix3d rot = Eigen::AngleAxisd(std::atan2(e.y, e.x), fcl::Vector3d::UnitZ()).toRotationMatrix();
      obj = std::make_unique<PieceObject>(std::make_shared<fcl::Boxd>(size.x, size.y, h), rot,
                                          fcl::Vector3d(centre.x, centre.y, 0.0));
    } else {
      obj = std::make_unique<PieceObject>(makePrism(pc.poly, h));
    }
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::uintptr_t>(index)));
    obj->setPlanarAabb(pc.box);
    base_tf.push_back(obj->getTransform());
    objects.push_back(std::move(obj));
    // Incremental insertion (in scan order for raster maps) builds a lopsided, deep tree. So a batch of
    // pieces larger than 1/8 of the tree is not inserted: the next query rebuilds the tree top-down.
    // Small additions to a built tree go in incrementally.
    if (!dirty.load(std::memory_order_relaxed)) {
      if (8 * (objects.size() - built_count) > built_count)
        dirty.store(true, std::memory_order_release);
      else
        manager.registerObject(objects.back().get());
    }
    if (!any) {
      bbox = pc.box;
      any = true;
    } else {
      bbox.min_x = std::min(bbox.min_x, pc.box.min_x);
      bbox.min_y = std::min(bbox.min_y, pc.box.min_y);
      bbox.max_x = std::max(bbox.max_x, pc.box.max_x);
      bbox.max_y = std::max(bbox.max_y, pc.box.max_y);
    }
    if (obstacle_pieces.size() <= pc.obstacle) obstacle_pieces.resize(pc.obstacle + 1);
    obstacle_pieces[pc.obstacle].push_back(index);
    base_pieces.push_back(pc);
    pieces.push_back(std::move(pc));
    cover_stale.store(true, std::memory_order_release);
  }

  // Queries run concurrently; add() never overlaps them, so only queries race here, and the mutex
  // lets exactly one of them rebuild.
  void ensureBalanced() const {
    if (!dirty.load(std::memory_order_acquire)) return;
    std::lock_guard<std::mutex> lock(rebuild_mutex);
    if (!dirty.load(std::memory_order_relaxed)) return;
    manager.clear();
    std::vector<fcl::CollisionObjectd*> all;
    all.reserve(objects.size());
    for (const auto& o : objects) all.push_back(o.get());
    manager.registerObjects(all);  // top-down build into the empty manager
    manager.setup();
    built_count = objects.size();
    dirty.store(false, std::memory_order_release);
  }

  void ensureCover() const {
    if (!cover_stale.load(std::memory_order_acquire)) return;
    std::lock_guard<std::mutex> lock(rebuild_mutex);
    if (!cover_stale.load(std::memory_order_relaxed)) return;
    std::vector<Bounds> boxes;
    boxes.reserve(pieces.size());
    for (const Piece& pc : pieces)
      if (pc.active) boxes.push_back(pc.box);
    cover = BoxCover(boxes);
    cover_stale.store(false, std::memory_order_release);
  }

  // Calls f(piece) for every piece whose AABB overlaps [x0,x1]x[y0,y1]; f returns true to stop.
  template <typename F>
  void forEachCandidate(double x0, double y0, double x1, double y1, F&& f) const {
    if (pieces.empty()) return;
    ensureCover();
    if (!cover.mayOverlap(x0, y0, x1, y1)) return;  // no piece box overlaps the query box
    ensureBalanced();
    QueryObject& q = queryObject();
    q.setBox(x0, y0, x1, y1);
    struct Data {
      const Impl* self;
      F* f;
    } data{this, &f};
    manager.collide(&q, &data, [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd*, void* cdata) -> bool {
      auto* d = static_cast<Data*>(cdata);
      const Piece& pc = d->self->pieces[pieceIndex(o1)];
      return pc.active && (*d->f)(pc);
    });
  }
};

ObstacleWorld::ObstacleWorld() : impl_(std::make_unique<Impl>()) {}
ObstacleWorld::~ObstacleWorld() = default;
ObstacleWorld::ObstacleWorld(ObstacleWorld&&) noexcept = default;
ObstacleWorld& ObstacleWorld::operator=(ObstacleWorld&&) noexcept = default;

std::size_t ObstacleWorld::add(Obstacle obstacle) {
  const std::string label = obstacle.name.empty() ? std::string("obstacle") : "obstacle '" + obstacle.name + "'";
  if (obstacle.circles.empty() && obstacle.convex_pieces.empty())
    throw std::invalid_argument(label + " has no circle and no convex piece");
  for (const Circle& c : obstacle.circles) {
    if (!std::isfinite(c.center.x) || !std::isfinite(c.center.y))
      throw std::invalid_argument(label + ": circle centre is not a finite number");
    if (!std::isfinite(c.radius) || c.radius < 0.0)
      throw std::invalid_argument(label + ": circle radius " + std::to_string(c.radius) +
                                  " is not a finite number >= 0");
  }
  for (ConvexPolygon& poly : obstacle.convex_pieces) {
    try {
      geom::normalizeConvex(poly.vertices);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(label + ": " + e.what());
    }
  }
  auto& im = *impl_;
  const std::size_t index = im.obstacles.size();
  for (const Circle& c : obstacle.circles) {
    Piece pc;
    pc.obstacle = index;
    pc.is_circle = true;
    pc.circle = c;
    pc.box = {c.center.x - c.radius, c.center.y - c.radius, c.center.x + c.radius, c.center.y + c.radius};
    im.addPiece(std::move(pc));
  }
  for (const ConvexPolygon& poly : obstacle.convex_pieces) {
    Piece pc;
    pc.obstacle = index;
    pc.poly = poly.vertices;
    pc.box = {pc.poly[0].x, pc.poly[0].y, pc.poly[0].x, pc.poly[0].y};
    for (const Vec2& v : pc.poly) {
      pc.box.min_x = std::min(pc.box.min_x, v.x);
      pc.box.min_y = std::min(pc.box.min_y, v.y);
      pc.box.max_x = std::max(pc.box.max_x, v.x);
      pc.box.max_y = std::max(pc.box.max_y, v.y);
    }
    im.addPiece(std::move(pc));
  }
  // The anchor a motion turns and shifts the obstacle about: the centre of its written bounding box.
  Bounds ob = im.base_pieces[im.obstacle_pieces[index].front()].box;
  for (std::size_t i : im.obstacle_pieces[index]) {
    const Bounds& b = im.base_pieces[i].box;
    ob = {std::min(ob.min_x, b.min_x), std::min(ob.min_y, b.min_y), std::max(ob.max_x, b.max_x),
          std::max(ob.max_y, b.max_y)};
  }
  obstacle.motion.anchor = {0.5 * (ob.min_x + ob.max_x), 0.5 * (ob.min_y + ob.max_y)};
  obstacle.motion.half_extent = {0.5 * (ob.max_x - ob.min_x), 0.5 * (ob.max_y - ob.min_y)};
  const bool active = obstacle.motion.active();
  im.obstacles.push_back(std::move(obstacle));
  im.poses.push_back(Pose{});
  im.hidden.push_back(0);
  if (active) {
    im.moving.push_back(index);
    std::vector<fcl::CollisionObjectd*> touched;
    im.applyPose(index, poseAt(im.obstacles[index].motion, im.time), touched);
    if (!im.dirty.load(std::memory_order_relaxed)) im.manager.update(touched);
  }
  return index;
}

void ObstacleWorld::setTime(double t) {
  auto& im = *impl_;
  im.time = t;
  if (im.moving.empty()) return;
  std::vector<fcl::CollisionObjectd*> touched;
  for (std::size_t i : im.moving) im.applyPose(i, poseAt(im.obstacles[i].motion, t), touched);
  if (!im.dirty.load(std::memory_order_relaxed)) im.manager.update(touched);
  im.cover_stale.store(true, std::memory_order_release);
}

void ObstacleWorld::setPose(std::size_t obstacle, const Pose& pose) {
  if (obstacle >= size()) throw std::out_of_range("setPose: obstacle index out of range");
  auto& im = *impl_;
  std::vector<fcl::CollisionObjectd*> touched;
  im.applyPose(obstacle, pose, touched);
  if (!im.dirty.load(std::memory_order_relaxed)) im.manager.update(touched);
  im.cover_stale.store(true, std::memory_order_release);
}

void ObstacleWorld::setHidden(std::size_t obstacle, bool hide) {
  if (obstacle >= size()) throw std::out_of_range("setHidden: obstacle index out of range");
  auto& im = *impl_;
  if ((im.hidden[obstacle] != 0) == hide) return;
  im.hidden[obstacle] = hide ? 1 : 0;
  std::vector<fcl::CollisionObjectd*> touched;
  im.applyPose(obstacle, im.poses[obstacle], touched);
  if (!im.dirty.load(std::memory_order_relaxed)) im.manager.update(touched);
  im.cover_stale.store(true, std::memory_order_release);
}

bool ObstacleWorld::hidden(std::size_t obstacle) const {
  if (obstacle >= size()) throw std::out_of_range("hidden: obstacle index out of range");
  return impl_->hidden[obstacle] != 0;
}

double ObstacleWorld::time() const { return impl_->time; }
bool ObstacleWorld::hasMotions() const { return !impl_->moving.empty(); }

const Pose& ObstacleWorld::pose(std::size_t obstacle) const {
  if (obstacle >= size()) throw std::out_of_range("pose: obstacle index out of range");
  return impl_->poses[obstacle];
}

Obstacle ObstacleWorld::currentShape(std::size_t obstacle) const {
  if (obstacle >= size()) throw std::out_of_range("currentShape: obstacle index out of range");
  const auto& im = *impl_;
  Obstacle o = im.obstacles[obstacle];
  const Pose& pose = im.poses[obstacle];
  const Vec2 a = o.motion.anchor;
  for (Circle& c : o.circles) c.center = moved(c.center, a, pose);
  for (ConvexPolygon& p : o.convex_pieces)
    for (Vec2& v : p.vertices) v = moved(v, a, pose);
  for (auto& ring : o.outline)
    for (Vec2& v : ring) v = moved(v, a, pose);
  return o;
}

const std::vector<Obstacle>& ObstacleWorld::obstacles() const { return impl_->obstacles; }
std::size_t ObstacleWorld::size() const { return impl_->obstacles.size(); }

namespace {
// Deterministic order: smaller signed distance first, then smaller obstacle index.
bool better(double d, std::size_t obstacle, const NearestPoint& best) {
  return d < best.distance || (d == best.distance && obstacle < best.obstacle);
}
}  // namespace

NearestPoint ObstacleWorld::nearest(Vec2 p) const {
  checkPoint(p, "nearest");
  NearestPoint best;
  const auto& im = *impl_;
  if (im.pieces.empty()) return best;
  im.ensureBalanced();
  QueryObject& q = queryObject();
  q.setBox(p.x, p.y, p.x, p.y);
  struct Data {
    const Impl* self;
    Vec2 p;
    NearestPoint* best;
  } data{&im, p, &best};
  im.manager.distance(&q, &data,
                      [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd*, void* cdata, double& dist) -> bool {
                        auto* d = static_cast<Data*>(cdata);
                        const Piece& pc = d->self->pieces[pieceIndex(o1)];
                        if (!pc.active) return false;
                        const geom::SignedResult r = pieceSigned(pc, d->p);
                        if (better(r.distance, pc.obstacle, *d->best))
                          *d->best = {r.point, r.distance, pc.obstacle, d->self->poses[pc.obstacle].velocity};
                        // FCL prunes boxes whose distance is not below `dist`. Keep visiting boxes at
                        // exactly the best distance (ties go to the smaller obstacle index, as in brute
                        // force) and, inside an obstacle, the boxes that contain p (a deeper piece).
                        const double b = d->best->distance;
                        dist = b > 0.0 ? b * (1.0 + 1e-9) : std::numeric_limits<double>::min();
                        return false;
                      });
  return best;
}

namespace {
// Sorts candidates by (obstacle, distance) and keeps the first per obstacle.
void keepNearestPerObstacle(std::vector<NearestPoint>& out) {
  std::sort(out.begin(), out.end(), [](const NearestPoint& a, const NearestPoint& b) {
    return a.obstacle != b.obstacle ? a.obstacle < b.obstacle : a.distance < b.distance;
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const NearestPoint& a, const NearestPoint& b) { return a.obstacle == b.obstacle; }),
            out.end());
}
}  // namespace

void ObstacleWorld::nearestWithin(Vec2 p, double radius, std::vector<NearestPoint>& out) const {
  checkPoint(p, "nearestWithin");
  checkRadius(radius, "nearestWithin");
  out.clear();
  const double h = std::max(radius, 0.0);
  impl_->forEachCandidate(p.x - h, p.y - h, p.x + h, p.y + h, [&](const Piece& pc) {
    const geom::SignedResult r = pieceSigned(pc, p);
    if (r.distance < radius) out.push_back({r.point, r.distance, pc.obstacle, impl_->poses[pc.obstacle].velocity});
    return false;
  });
  keepNearestPerObstacle(out);
}

bool ObstacleWorld::discFree(Vec2 p, double r) const {
  checkPoint(p, "discFree");
  checkRadius(r, "discFree");
  bool hit = false;
  const double h = std::max(r, 0.0);
  impl_->forEachCandidate(p.x - h, p.y - h, p.x + h, p.y + h, [&](const Piece& pc) {
    hit = pieceSigned(pc, p).distance < r;
    return hit;
  });
  return !hit;
}

bool ObstacleWorld::segmentFree(Vec2 a, Vec2 b, double r) const {
  checkPoint(a, "segmentFree");
  checkPoint(b, "segmentFree");
  checkRadius(r, "segmentFree");
  bool hit = false;
  const double h = std::max(r, 0.0);
  impl_->forEachCandidate(std::min(a.x, b.x) - h, std::min(a.y, b.y) - h, std::max(a.x, b.x) + h,
                          std::max(a.y, b.y) + h, [&](const Piece& pc) {
                            hit = pieceSegmentSigned(pc, a, b) < r;
                            return hit;
                          });
  return !hit;
}

std::size_t ObstacleWorld::countOverlaps(Vec2 p, double r) const {
  thread_local std::vector<NearestPoint> scratch;
  nearestWithin(p, r, scratch);
  return scratch.size();
}

Bounds ObstacleWorld::boundingBox() const { return impl_->any ? impl_->bbox : Bounds{}; }

NearestPoint ObstacleWorld::nearestTo(std::size_t obstacle, Vec2 p) const {
  if (obstacle >= size()) throw std::out_of_range("nearestTo: obstacle index out of range");
  NearestPoint best;
  for (const Piece& pc : impl_->pieces) {
    if (pc.obstacle != obstacle || !pc.active) continue;
    const geom::SignedResult r = pieceSigned(pc, p);
    if (better(r.distance, pc.obstacle, best)) best = {r.point, r.distance, pc.obstacle, impl_->poses[pc.obstacle].velocity};
  }
  return best;
}

NearestPoint ObstacleWorld::nearestBruteForce(Vec2 p) const {
  NearestPoint best;
  for (const Piece& pc : impl_->pieces) {
    if (!pc.active) continue;
    const geom::SignedResult r = pieceSigned(pc, p);
    if (better(r.distance, pc.obstacle, best)) best = {r.point, r.distance, pc.obstacle, impl_->poses[pc.obstacle].velocity};
  }
  return best;
}

void ObstacleWorld::nearestWithinBruteForce(Vec2 p, double radius, std::vector<NearestPoint>& out) const {
  out.clear();
  for (const Piece& pc : impl_->pieces) {
    if (!pc.active) continue;
    const geom::SignedResult r = pieceSigned(pc, p);
    if (r.distance < radius) out.push_back({r.point, r.distance, pc.obstacle, impl_->poses[pc.obstacle].velocity});
  }
  keepNearestPerObstacle(out);
}

NearestPoint ObstacleWorld::nearestFcl(Vec2 p) const {
  NearestPoint best;
  fcl::CollisionObjectd query(std::make_shared<fcl::Sphered>(0.0),
                              fcl::Transform3d(fcl::Translation3d(fcl::Vector3d(p.x, p.y, 0.0))));
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    const Piece& pc = impl_->pieces[i];
    if (!pc.active) continue;
    fcl::DistanceRequestd request(true, true);  // nearest points, signed distance
    request.distance_tolerance = 1e-10;         // GJK on a cylinder converges slowly at the 1e-6 default
    fcl::DistanceResultd result;
    fcl::distance(impl_->objects[i].get(), &query, request, result);
    double d = result.min_distance;
    Vec2 point{result.nearest_points[0].x(), result.nearest_points[0].y()};
    if (pc.is_circle && pc.circle.radius == 0.0) {  // the FCL object of a point is a hair wide
      d = distance(p, pc.circle.center);
      point = pc.circle.center;
    }
    if (better(d, pc.obstacle, best)) best = {point, d, pc.obstacle, impl_->poses[pc.obstacle].velocity};
  }
  return best;
}

bool ObstacleWorld::segmentFreeFcl(Vec2 a, Vec2 b, double r) const {
  const Vec2 d = b - a;
  const double len = d.norm();
  const Vec2 mid = (a + b) * 0.5;
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  if (len > 0.0)
    shape = std::make_shared<fcl::Capsuled>(std::max(r, 1e-12), len);
  else
    shape = std::make_shared<fcl::Sphered>(std::max(r, 1e-12));
  // A capsule's axis is its local z: turn z onto the in-plane direction a->b.
  fcl::Matrix3d rot = fcl::Matrix3d::Identity();
  if (len > 0.0) {
    const fcl::Vector3d axis(d.x / len, d.y / len, 0.0);
    rot = Eigen::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), axis).toRotationMatrix();
  }
  fcl::CollisionObjectd query(shape, rot, fcl::Vector3d(mid.x, mid.y, 0.0));
  for (std::size_t i = 0; i < impl_->objects.size(); ++i) {
    if (!impl_->pieces[i].active) continue;
    const auto& obj = impl_->objects[i];
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(obj.get(), &query, request, result);
    if (result.isCollision()) return false;
  }
  return true;
}

}  // namespace swarmform::collision
