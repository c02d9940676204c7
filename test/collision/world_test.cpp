// ObstacleWorld: hand-checked signed distances, broad phase vs brute force, exact swept discs.
#include "collision/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

Obstacle circle(Vec2 c, double r) {
  Obstacle o;
  o.type = "circle";
  o.circles.push_back({c, r});
  return o;
}

Obstacle polygon(std::vector<Vec2> v) {
  Obstacle o;
  o.type = "polygon";
  o.convex_pieces.push_back({std::move(v)});
  return o;
}

Obstacle box(double x0, double y0, double x1, double y1) { return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}); }

TEST(World, EmptyWorld) {
  ObstacleWorld w;
  EXPECT_TRUE(w.empty());
  EXPECT_TRUE(std::isinf(w.nearest({1, 2}).distance));
  EXPECT_TRUE(w.discFree({0, 0}, 5));
  EXPECT_TRUE(w.segmentFree({0, 0}, {10, 0}, 1));
  EXPECT_EQ(w.countOverlaps({0, 0}, 1), 0u);
  std::vector<NearestPoint> out{{}};
  w.nearestWithin({0, 0}, 10, out);
  EXPECT_TRUE(out.empty());
  const Bounds b = w.boundingBox();
  EXPECT_EQ(b.width(), 0.0);
}

TEST(World, CircleSignedDistance) {
  ObstacleWorld w;
  w.add(circle({5, 0}, 1));
  NearestPoint n = w.nearest({8, 4});  // |(3,4)| = 5, minus radius 1
  EXPECT_NEAR(n.distance, 4.0, 1e-12);
  EXPECT_NEAR(n.point.x, 5.6, 1e-12);
  EXPECT_NEAR(n.point.y, 0.8, 1e-12);
  EXPECT_EQ(n.obstacle, 0u);
  n = w.nearest({5.5, 0});  // inside, 0.5 deep
  EXPECT_NEAR(n.distance, -0.5, 1e-12);
  EXPECT_NEAR(n.point.x, 6.0, 1e-12);
  n = w.nearest({5, 0});  // at the centre: depth = radius
  EXPECT_NEAR(n.distance, -1.0, 1e-12);
}

TEST(World, PointObstacleIsExact) {
  ObstacleWorld w;
  w.add(circle({1, 1}, 0));
  const NearestPoint n = w.nearest({4, 5});
  EXPECT_DOUBLE_EQ(n.distance, 5.0);
  EXPECT_EQ(n.point, (Vec2{1, 1}));
  EXPECT_TRUE(w.discFree({4, 5}, 5.0));  // touching: signed distance == r counts as free
  EXPECT_FALSE(w.discFree({4, 5}, 5.0000001));
  EXPECT_EQ(w.countOverlaps({1, 1.5}, 0.6), 1u);
  EXPECT_EQ(w.countOverlaps({1, 1.5}, 0.5), 0u);
}

TEST(World, BoxSignedDistanceInsideAndOutside) {
  ObstacleWorld w;
  w.add(box(0, 0, 4, 2));
  NearestPoint n = w.nearest({6, 1});
  EXPECT_NEAR(n.distance, 2.0, 1e-12);
  EXPECT_NEAR(n.point.x, 4.0, 1e-12);
  n = w.nearest({7, 6});  // corner (4,2): (3,4) -> 5
  EXPECT_NEAR(n.distance, 5.0, 1e-12);
  EXPECT_EQ(n.point, (Vec2{4, 2}));
  n = w.nearest({1, 0.5});  // inside, nearest edge y = 0 at 0.5
  EXPECT_NEAR(n.distance, -0.5, 1e-12);
  EXPECT_NEAR(n.point.y, 0.0, 1e-12);
  EXPECT_NEAR(n.point.x, 1.0, 1e-12);
}

TEST(World, RotatedBoxAndTriangle) {
  ObstacleWorld w;
  // A square of side sqrt(2) rotated 45 degrees: a diamond with vertices at distance 1 from the origin.
  w.add(polygon({{1, 0}, {0, 1}, {-1, 0}, {0, -1}}));
  NearestPoint n = w.nearest({1, 1});  // edge x + y = 1: distance (2 - 1) / sqrt(2)
  EXPECT_NEAR(n.distance, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(n.point.x, 0.5, 1e-12);
  n = w.nearest({0, 0});
  EXPECT_NEAR(n.distance, -1.0 / std::sqrt(2.0), 1e-12);
}

TEST(World, ClockwiseInputIsReordered) {
  ObstacleWorld w;
  w.add(polygon({{0, 0}, {0, 2}, {2, 2}, {2, 0}}));  // clockwise
  const auto& v = w.obstacles()[0].convex_pieces[0].vertices;
  double a2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a2 += v[i].cross(v[(i + 1) % v.size()]);
  EXPECT_GT(a2, 0.0);
  EXPECT_NEAR(w.nearest({1, 1}).distance, -1.0, 1e-12);
}

TEST(World, AddValidates) {
  ObstacleWorld w;
  EXPECT_THROW(w.add(circle({0, 0}, -1)), std::invalid_argument);
  EXPECT_THROW(w.add(circle({NAN, 0}, 1)), std::invalid_argument);
  EXPECT_THROW(w.add(polygon({{0, 0}, {1, 1}})), std::invalid_argument);
  EXPECT_THROW(w.add(polygon({{0, 0}, {1, 1}, {2, 2}})), std::invalid_argument);          // zero area
  EXPECT_THROW(w.add(polygon({{0, 0}, {4, 0}, {1, 1}, {0, 4}})), std::invalid_argument);  // reflex vertex
  EXPECT_THROW(w.add(polygon({{0, 0}, {2, 0}, {0, 2}, {2, 2}})), std::invalid_argument);  // bow tie
  EXPECT_THROW(w.add(Obstacle{}), std::invalid_argument);
  // A pentagram: every turn is to the left, but it winds twice.
  std::vector<Vec2> star;
  for (int i = 0; i < 5; ++i) star.push_back({std::cos(i * 4 * M_PI / 5), std::sin(i * 4 * M_PI / 5)});
  EXPECT_THROW(w.add(polygon(star)), std::invalid_argument);
  EXPECT_EQ(w.size(), 0u);
}

TEST(World, NearestPicksClosestAndDeepest) {
  ObstacleWorld w;
  w.add(circle({0, 0}, 1));
  w.add(circle({10, 0}, 1));
  w.add(box(-2, -2, 2, 2));  // contains circle 0
  NearestPoint n = w.nearest({8, 0});
  EXPECT_EQ(n.obstacle, 1u);
  EXPECT_NEAR(n.distance, 1.0, 1e-12);
  n = w.nearest({0.2, 0});  // inside both: the box is deeper (1.8 vs 0.8)
  EXPECT_EQ(n.obstacle, 2u);
  EXPECT_NEAR(n.distance, -1.8, 1e-12);
}

TEST(World, NearestWithinSortedOnePerObstacle) {
  ObstacleWorld w;
  w.add(circle({3, 0}, 1));   // distance 2
  w.add(circle({-5, 0}, 1));  // distance 4
  Obstacle two;               // two pieces: distance 1 (box) and 3 (circle) -> one entry at 1
  two.convex_pieces.push_back({{{0, 1}, {1, 1}, {1, 2}, {0, 2}}});
  two.circles.push_back({{0, -4}, 1});
  w.add(two);
  std::vector<NearestPoint> out;
  w.nearestWithin({0, 0}, 3.5, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].obstacle, 0u);
  EXPECT_NEAR(out[0].distance, 2.0, 1e-12);
  EXPECT_EQ(out[1].obstacle, 2u);
  EXPECT_NEAR(out[1].distance, 1.0, 1e-12);
  EXPECT_EQ(w.countOverlaps({0, 0}, 3.5), 2u);
  w.nearestWithin({0, 0}, 2.0, out);  // strictly less than the radius
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].obstacle, 2u);
}

TEST(World, SegmentFreeCapsuleAgainstBoxCorner) {
  ObstacleWorld w;
  w.add(box(0, 0, 2, 2));
  // Horizontal capsule at height y: the box top is y = 2, radius 0.5 -> touches at y = 2.5.
  EXPECT_TRUE(w.segmentFree({-3, 2.5}, {5, 2.5}, 0.5));
  EXPECT_FALSE(w.segmentFree({-3, 2.4999999}, {5, 2.4999999}, 0.5));
  // Segment from (2.5, 4) to (4, 2.5): line x + y = 6.5, distance from (2,2) = 2.5 / sqrt(2) = 1.7678.
  const double dc = 2.5 / std::sqrt(2.0);
  EXPECT_TRUE(w.segmentFree({2.5, 4}, {4, 2.5}, dc - 1e-9));
  EXPECT_FALSE(w.segmentFree({2.5, 4}, {4, 2.5}, dc + 1e-9));
  // The segment stops short of the corner's perpendicular: the endpoint (3, 5) is nearest.
  EXPECT_TRUE(w.segmentFree({3, 5}, {3, 9}, std::sqrt(10.0) - 1e-9));
  EXPECT_FALSE(w.segmentFree({3, 5}, {3, 9}, std::sqrt(10.0) + 1e-9));
  // Passing straight through with endpoints outside.
  EXPECT_FALSE(w.segmentFree({-1, 1}, {3, 1}, 0.0));
  EXPECT_FALSE(w.segmentFree({-1, 1}, {3, 1}, 0.1));
  // Along the top edge with r = 0: touching only.
  EXPECT_TRUE(w.segmentFree({-1, 2}, {3, 2}, 0.0));
  // Zero length = disc.
  EXPECT_EQ(w.segmentFree({3, 1}, {3, 1}, 1.0), w.discFree({3, 1}, 1.0));
  EXPECT_EQ(w.segmentFree({3, 1}, {3, 1}, 0.9), w.discFree({3, 1}, 0.9));
  EXPECT_FALSE(w.segmentFree({1, 1}, {1, 1}, 0.0));  // inside
}

TEST(World, SegmentFreeCircle) {
  ObstacleWorld w;
  w.add(circle({0, 0}, 1));
  EXPECT_TRUE(w.segmentFree({-5, 2}, {5, 2}, 1.0));
  EXPECT_FALSE(w.segmentFree({-5, 2}, {5, 2}, 1.0 + 1e-9));
  EXPECT_TRUE(w.segmentFree({-5, 2}, {-3, 2}, 2.5));  // sqrt(9+4) - 1 = 2.6 from the end point
}

TEST(World, BoundingBox) {
  ObstacleWorld w;
  w.add(circle({0, 0}, 1));
  w.add(box(3, -4, 5, 2));
  const Bounds b = w.boundingBox();
  EXPECT_EQ(b.min_x, -1);
  EXPECT_EQ(b.min_y, -4);
  EXPECT_EQ(b.max_x, 5);
  EXPECT_EQ(b.max_y, 2);
}

TEST(World, QueriesRejectNaN) {
  ObstacleWorld w;
  w.add(circle({0, 0}, 1));
  EXPECT_THROW(w.nearest({NAN, 0}), std::invalid_argument);
  EXPECT_THROW(w.discFree({0, 0}, NAN), std::invalid_argument);
}

// Random worlds of circles, points and convex polygons.
ObstacleWorld randomWorld(std::mt19937_64& rng, int n, double size) {
  ObstacleWorld w;
  std::uniform_real_distribution<double> pos(0, size), rad(0.1, 2.0), ang(0, 2 * M_PI);
  for (int i = 0; i < n; ++i) {
    const Vec2 c{pos(rng), pos(rng)};
    switch (i % 3) {
      case 0:
        w.add(circle(c, i % 6 == 0 ? 0.0 : rad(rng)));
        break;
      case 1: {
        const int k = 3 + static_cast<int>(rng() % 6);
        const double r = rad(rng), a0 = ang(rng);
        std::vector<Vec2> v;
        for (int j = 0; j < k; ++j) v.push_back(c + rotate({r, 0}, a0 + 2 * M_PI * j / k));
        w.add(polygon(v));
        break;
      }
      default: {
        Obstacle o;
        o.convex_pieces.push_back({{c, c + Vec2{rad(rng), 0}, c + Vec2{0, rad(rng)}}});
        o.circles.push_back({c + Vec2{rad(rng), rad(rng)}, rad(rng)});
        w.add(o);
      }
    }
  }
  return w;
}

TEST(World, BroadPhaseMatchesBruteForce) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const ObstacleWorld w = randomWorld(rng, 5 + trial * 10, 50.0);
    std::uniform_real_distribution<double> q(-5, 55), rr(0, 6);
    std::vector<NearestPoint> a, b;
    for (int i = 0; i < 200; ++i) {
      const Vec2 p{q(rng), q(rng)};
      const NearestPoint n1 = w.nearest(p), n2 = w.nearestBruteForce(p);
      ASSERT_EQ(n1.distance, n2.distance) << "trial " << trial << " query " << i;
      ASSERT_EQ(n1.obstacle, n2.obstacle);
      ASSERT_EQ(n1.point, n2.point);
      const double r = rr(rng);
      w.nearestWithin(p, r, a);
      w.nearestWithinBruteForce(p, r, b);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].obstacle, b[k].obstacle);
        ASSERT_EQ(a[k].distance, b[k].distance);
        ASSERT_EQ(a[k].point, b[k].point);
        if (k > 0) {
          ASSERT_LT(a[k - 1].obstacle, a[k].obstacle);
        }
      }
      ASSERT_EQ(w.countOverlaps(p, r), b.size());
      ASSERT_EQ(w.discFree(p, r), n2.distance >= r);
    }
  }
}

TEST(World, ExactNarrowPhaseAgreesWithFcl) {
  std::mt19937_64 rng(7);
  const ObstacleWorld w = randomWorld(rng, 30, 20.0);
  std::uniform_real_distribution<double> q(-2, 22), rr(0.05, 2.0);
  int inside = 0, blocked = 0, free = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec2 p{q(rng), q(rng)};
    const NearestPoint ours = w.nearest(p), fcl = w.nearestFcl(p);
    // GJK/EPA converge to ~1e-6; the sign must agree away from the boundary.
    ASSERT_NEAR(ours.distance, fcl.distance, 1e-5) << p.x << "," << p.y;
    if (std::abs(ours.distance) > 1e-4) {
      ASSERT_EQ(ours.obstacle, fcl.obstacle);
    }
    if (ours.distance < 0) ++inside;
    const Vec2 a{q(rng), q(rng)};
    const Vec2 b = a + Vec2{rr(rng) * 3, rr(rng) * 3};
    const double r = rr(rng);
    // Skip near-tangent cases where the GJK tolerance decides.
    if (w.segmentFree(a, b, r + 1e-5) == w.segmentFree(a, b, r - 1e-5)) {
      ASSERT_EQ(w.segmentFree(a, b, r), w.segmentFreeFcl(a, b, r)) << a.x << "," << a.y << " " << b.x << "," << b.y;
      (w.segmentFree(a, b, r) ? free : blocked) += 1;
    }
  }
  EXPECT_GT(inside, 5);  // the test must exercise penetration too
  EXPECT_GT(blocked, 20);
  EXPECT_GT(free, 20);
}

TEST(World, ConcurrentQueriesAgree) {
  std::mt19937_64 rng(3), rng2(3);
  const ObstacleWorld w = randomWorld(rng, 200, 100.0);
  // The same world, queried first by several threads at once (the lazy tree build races there).
  const ObstacleWorld fresh = randomWorld(rng2, 200, 100.0);
  std::vector<Vec2> pts;
  std::uniform_real_distribution<double> q(0, 100);
  for (int i = 0; i < 2000; ++i) pts.push_back({q(rng), q(rng)});
  std::vector<double> serial;
  for (const Vec2& p : pts) serial.push_back(w.nearest(p).distance);
  std::vector<std::vector<double>> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::vector<NearestPoint> tmp;
      for (const Vec2& p : pts) {
        results[t].push_back(fresh.nearest(p).distance);
        w.nearestWithin(p, 3.0, tmp);
      }
    });
  for (auto& th : threads) th.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

}  // namespace
}  // namespace swarmform::collision

namespace swarmform::collision {
namespace {

// Exact ties (common on raster maps) resolve to the smaller obstacle index, broad phase or not.
TEST(World, TiesGoToTheSmallerIndex) {
  ObstacleWorld w;
  for (int i = 0; i < 40; ++i) {
    Obstacle o;
    const double x = (i % 8) * 3.0, y = (i / 8) * 3.0;
    o.convex_pieces.push_back({{{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}});
    w.add(std::move(o));
  }
  for (double x = -1; x < 25; x += 0.25)
    for (double y = -1; y < 16; y += 0.25) {
      const NearestPoint a = w.nearest({x, y}), b = w.nearestBruteForce({x, y});
      ASSERT_EQ(a.obstacle, b.obstacle) << x << "," << y;
      ASSERT_EQ(a.distance, b.distance);
    }
}

}  // namespace
}  // namespace swarmform::collision

namespace swarmform::collision {
namespace {

// Adding after queries: small batches go into the built tree incrementally, large ones trigger a
// rebuild; both must stay exact.
TEST(World, AddAfterQueriesStaysExact) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 60), r(0.1, 1.5);
  ObstacleWorld w;
  std::vector<NearestPoint> a, b;
  for (int round = 0; round < 30; ++round) {
    const int batch = round % 5 == 4 ? 200 : 1 + round % 3;
    for (int i = 0; i < batch; ++i) {
      Obstacle o;
      o.circles.push_back({{u(rng), u(rng)}, r(rng)});
      w.add(std::move(o));
    }
    for (int q = 0; q < 50; ++q) {
      const Vec2 p{u(rng), u(rng)};
      ASSERT_EQ(w.nearest(p).obstacle, w.nearestBruteForce(p).obstacle);
      w.nearestWithin(p, 3.0, a);
      w.nearestWithinBruteForce(p, 3.0, b);
      ASSERT_EQ(a.size(), b.size()) << "round " << round;
    }
  }
}

}  // namespace
}  // namespace swarmform::collision
