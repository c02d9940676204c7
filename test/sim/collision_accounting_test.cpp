// SafetyMonitor's collision count against a brute-force recount (every pair, every obstacle, every
// step) on trajectories built to defeat its shortcuts: an agent that skips exact obstacle queries
// while its clearance bound is large must still be queried when it could touch an obstacle, even
// after another agent has set a deep run minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "test/common/obstacles.h"
#include "collision/world.h"
#include "sim/metrics.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

using collision::Circle;
using collision::ConvexPolygon;
using collision::Obstacle;
using collision::ObstacleWorld;

collision::Obstacle circle(double x, double y, double r) { return test::circleObstacle(x, y, r); }

collision::Obstacle box(double x0, double y0, double x1, double y1) { return test::boxObstacle(x0, y0, x1, y1); }

// The definition, step by step: contacts are pairs closer than 2 r and (agent, obstacle) pairs with a
// signed distance below r; an event is a contact absent at the previous step.
struct Recount {
  std::size_t agent_events = 0, obstacle_events = 0, max_simultaneous = 0;
  double min_sep = std::numeric_limits<double>::infinity();
  double min_clear = std::numeric_limits<double>::infinity();
};

Recount recount(const std::vector<std::vector<Vec2>>& steps, const ObstacleWorld& world, double body, double r_sense) {
  Recount r;
  std::set<std::pair<std::size_t, std::size_t>> pairs, hits;
  for (const std::vector<Vec2>& p : steps) {
    std::set<std::pair<std::size_t, std::size_t>> now_pairs, now_hits;
    double step_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const double d = distance(p[i], p[j]);
        if (d <= r_sense) step_min = std::min(step_min, d);
        if (d < 2 * body) now_pairs.insert({i, j});
      }
      for (std::size_t o = 0; o < world.size(); ++o) {
        const double c = world.nearestTo(o, p[i]).distance;
        r.min_clear = std::min(r.min_clear, c);
        if (c < body) now_hits.insert({i, o});
      }
    }
    for (const auto& k : now_pairs) r.agent_events += pairs.count(k) == 0;
    for (const auto& k : now_hits) r.obstacle_events += hits.count(k) == 0;
    r.max_simultaneous = std::max(r.max_simultaneous, now_pairs.size() + now_hits.size());
    r.min_sep = std::min(r.min_sep, std::min(step_min, r_sense));
    pairs = std::move(now_pairs);
    hits = std::move(now_hits);
  }
  return r;
}

void expectSameAsRecount(const std::vector<std::vector<Vec2>>& steps, const ObstacleWorld& world, double body,
                         double r_sense) {
  SafetyMonitor mon(&world, body);
  for (const std::vector<Vec2>& p : steps) mon.update(p, test::bruteForceNeighbours(p, r_sense), r_sense);
  const Recount r = recount(steps, world, body, r_sense);
  EXPECT_EQ(mon.agentCollisions(), r.agent_events);
  EXPECT_EQ(mon.obstacleCollisions(), r.obstacle_events);
  EXPECT_EQ(mon.collisions(), r.agent_events + r.obstacle_events);
  EXPECT_EQ(mon.maxSimultaneous(), r.max_simultaneous);
  EXPECT_NEAR(mon.minSeparation(), r.min_sep, 1e-12);
  EXPECT_NEAR(mon.minObstacleClearance(), r.min_clear, 1e-9);
}

// Agent 0 dives deep into a circle first (run minimum -0.5); agent 1 then walks into a box from far
// away in long strides, so its clearance bound stays above the run minimum the whole way in.
TEST(CollisionAccounting, ContactByAnAgentThatDoesNotHoldTheMinimum) {
  ObstacleWorld world;
  world.add(circle(0, 0, 1));
  world.add(box(20, -1, 22, 1));
  const double body = 0.5;
  std::vector<std::vector<Vec2>> steps = {
      {{-3, 0}, {20, 8}},      // clearances 2 and 7
      {{-0.5, 0}, {20, 6}},    // agent 0: -0.5 (contact); agent 1: 5
      {{-0.5, 0}, {20, 3}},    // agent 1: 2
      {{-0.5, 0}, {20, 1.3}},  // agent 1: 0.3 < 0.5: a contact with the box
      {{-0.5, 0}, {20, 1.6}},  // 0.6: the contact ends
      {{-0.5, 0}, {20, 1.2}},  // 0.2: a second contact
  };
  SafetyMonitor mon(&world, body);
  for (const auto& p : steps) mon.update(p, test::bruteForceNeighbours(p, 2.5), 2.5);
  EXPECT_EQ(mon.obstacleCollisions(), 3u);  // agent 0 once, agent 1 twice
  EXPECT_EQ(mon.agentCollisions(), 0u);
  EXPECT_NEAR(mon.minObstacleClearance(), -0.5, 1e-12);
  expectSameAsRecount(steps, world, body, 2.5);
}

// The contact thresholds are strict: exactly 2 r between centres, or exactly r from an obstacle
// surface, is touching, not overlapping.
TEST(CollisionAccounting, ExactlyTouchingIsNoContact) {
  ObstacleWorld world;
  world.add(circle(10, 0, 1));
  const double body = 0.5;
  SafetyMonitor mon(&world, body);
  std::vector<Vec2> p{{0, 0}, {1, 0}, {11.5, 0}};  // 1.0 = 2 r apart; 0.5 = r from the circle
  mon.update(p, test::bruteForceNeighbours(p, 2.5), 2.5);
  EXPECT_EQ(mon.collisions(), 0u);
  EXPECT_EQ(mon.currentContacts(), 0u);
  p = {{0, 0}, {0.999, 0}, {11.499, 0}};
  mon.update(p, test::bruteForceNeighbours(p, 2.5), 2.5);
  EXPECT_EQ(mon.agentCollisions(), 1u);
  EXPECT_EQ(mon.obstacleCollisions(), 1u);
  EXPECT_EQ(mon.currentContacts(), 2u);
}

// One agent against two obstacles at once: each obstacle is its own contact.
TEST(CollisionAccounting, TwoObstaclesAtOnceAreTwoContacts) {
  ObstacleWorld world;
  world.add(box(0, 0, 1, 1));
  world.add(box(1.2, 0, 2.2, 1));
  SafetyMonitor mon(&world, 0.3);
  std::vector<Vec2> p{{1.1, 0.5}};  // 0.1 from both boxes
  mon.update(p, test::bruteForceNeighbours(p, 2.5), 2.5);
  EXPECT_EQ(mon.obstacleCollisions(), 2u);
  EXPECT_EQ(mon.maxSimultaneous(), 2u);
  expectSameAsRecount({{{5, 5}}, p, {{1.1, 2}}, p}, world, 0.3, 2.5);
}

// Random walks through clutter: many agents, long and short strides, entering and leaving
// obstacles and each other, against the recount.
TEST(CollisionAccounting, RandomWalksMatchTheBruteForceRecount) {
  ObstacleWorld world;
  world.add(circle(5, 5, 1.5));
  world.add(box(10, 2, 12, 9));
  world.add(circle(15, 14, 0.8));
  world.add(box(2, 12, 8, 13));
  world.add(circle(17, 4, 0.0));  // a point obstacle
  const double body = 0.35, r_sense = 2.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t n = 25;
    std::vector<Vec2> p(n);
    for (Vec2& q : p) q = {20 * u(rng), 20 * u(rng)};
    std::vector<std::vector<Vec2>> steps;
    for (int k = 0; k < 120; ++k) {
      steps.push_back(p);
      for (std::size_t i = 0; i < n; ++i) {
        // Mostly small moves, now and then a long jump (the bound shrinks by the distance moved).
        const double stride = u(rng) < 0.1 ? 4.0 : 0.4;
        p[i] += Vec2{stride * (u(rng) - 0.5), stride * (u(rng) - 0.5)};
        p[i].x = std::clamp(p[i].x, 0.0, 20.0);
        p[i].y = std::clamp(p[i].y, 0.0, 20.0);
      }
    }
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectSameAsRecount(steps, world, body, r_sense);
  }
}

}  // namespace
}  // namespace swarmform::sim

namespace swarmform::sim {
namespace {

// Bug fixed with issue 14: the clearance bound (shrunk only by the agent's own motion) let an agent
// that stands still skip its exact query while an obstacle drove into it.
TEST(CollisionAccounting, AnObstacleThatMovesIntoAStillAgentIsCounted) {
  collision::ObstacleWorld world;
  collision::Obstacle cart = test::circleObstacle(0, 0, 0.5);
  cart.motion.kind = collision::Motion::Kind::kVelocity;
  cart.motion.velocity = {1, 0};
  world.add(cart);
  world.add(test::circleObstacle(10, 10, 0.0));  // a point, 0.5 m from agent 1: run minimum 0.5
  SafetyMonitor m(&world, 0.2);
  const std::vector<Vec2> p{{3, 0}, {10, 10.5}};
  const formation::Neighbours none = test::bruteForceNeighbours(p, 1.0);
  m.update(p, none, 1.0);  // agent 0: 3 - 0.5 = 2.5 m from the cart, bound 2.5 > max(0.5, 0.2)
  EXPECT_EQ(m.obstacleCollisions(), 0u);
  world.setTime(2.6);  // the cart's centre at (2.6, 0): 0.4 - 0.5 = -0.1 < 0.2, a contact
  m.update(p, none, 1.0);
  EXPECT_EQ(m.obstacleCollisions(), 1u);
  EXPECT_EQ(m.movingObstacleCollisions(), 1u);
  EXPECT_NEAR(m.minObstacleClearance(), -0.1, 1e-12);
}

// Issue 29: a door (appear / disappear only, it never moves) changes, so a contact with it is a
// dynamic obstacle's, not a static one's.
TEST(CollisionAccounting, ADoorIsADynamicObstacleInTheSplit) {
  collision::ObstacleWorld world;
  collision::Obstacle door = test::circleObstacle(0, 0, 0.5);
  door.motion.appear = 1.0;
  world.add(door);
  world.add(test::circleObstacle(10, 10, 0.5));  // static
  SafetyMonitor m(&world, 0.2);
  const std::vector<Vec2> p{{0.6, 0}, {10, 10.6}};  // 0.1 m from each surface: both in contact (< 0.2)
  const formation::Neighbours none = test::bruteForceNeighbours(p, 1.0);
  world.setTime(0.5);  // the door is not there yet: only the static contact
  m.update(p, none, 1.0);
  EXPECT_EQ(m.obstacleCollisions(), 1u);
  EXPECT_EQ(m.movingObstacleCollisions(), 0u);
  world.setTime(1.0);  // the door appears on agent 0
  m.update(p, none, 1.0);
  EXPECT_EQ(m.obstacleCollisions(), 2u);
  EXPECT_EQ(m.movingObstacleCollisions(), 1u);
}

}  // namespace
}  // namespace swarmform::sim
