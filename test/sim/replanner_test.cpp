// Replanning during a run (issue 14): discovery of unknown obstacles, the triggers, the start of a
// replan, and the run around them (plans, summary, determinism).
#include "sim/replanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "collision/world.h"
#include "core/error.h"
#include "planners/grid_astar_planner.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

using collision::Obstacle;

Obstacle box(Vec2 lo, Vec2 hi, bool known = true) {
  Obstacle o;
  o.convex_pieces.push_back({{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}});
  o.known = known;
  return o;
}

// A 20 x 20 m map, start (2, 10), goal (18, 10), the given obstacles; the replanner's parts.
struct Rig {
  Scenario s;
  collision::ObstacleWorld map, truth;
  std::unique_ptr<planners::GridAStarPlanner> planner;
  std::unique_ptr<Replanner> replanner;
  std::vector<Vec2> pos;

  explicit Rig(const std::vector<Obstacle>& obstacles, ReplanSpec spec = {}) {
    s.bounds = {0, 0, 20, 20};
    s.start = {2, 10};
    s.goal = {18, 10};
    s.agents.body_radius = 0.2;
    s.agents.r_sense = 2.0;
    s.replan = spec;
    s.obstacles = obstacles;
    for (const Obstacle& o : obstacles) map.add(o), truth.add(o);
    planners::PlanningSpace space;
    space.world = &map;
    space.bounds = s.bounds;
    planner = std::make_unique<planners::GridAStarPlanner>(space, planners::GridAStarPlannerOptions{});
    planners::PlanRequest req;
    req.start = s.start;
    req.goal = s.goal;
    req.clearance = 1.0;
    replanner = std::make_unique<Replanner>(s, map, truth, *planner, req);
  }
  // One check with every agent at `p`, the reference `ref` at `arc` on `path`.
  std::optional<std::vector<Vec2>> at(double t, Vec2 p, Vec2 ref, double arc, const PathReference& path) {
    pos.assign(3, p);
    SwarmSnapshot snap;
    snap.t = t;
    snap.positions = pos;
    snap.reference = ref;
    snap.reference_arc = arc;
    snap.path = &path;
    return replanner->update(snap);
  }
};

ReplanSpec on() {
  ReplanSpec r;
  r.enabled = true;
  return r;
}

TEST(Replanner, UnknownObstacleIsOffTheMapUntilAnAgentSensesIt) {
  // A wall x in [9, 10], y in [5, 15], unknown: the first plan goes straight through it.
  Rig rig({box({9, 5}, {10, 15}, false)});
  const PlanRecord& first = rig.replanner->planInitial();
  ASSERT_TRUE(first.adopted);
  EXPECT_NEAR(first.result.length, 16.0, 1e-9);  // (2, 10) -> (18, 10)
  EXPECT_TRUE(rig.map.hidden(0));
  const PathReference path(first.result.path);
  // Agents at x = 6.9: 2.1 m from the wall, beyond r_sense = 2; then at x = 7.1 (1.9 m): sensed.
  rig.at(0.5, {6.9, 10}, {6.9, 10}, 4.9, path);
  EXPECT_TRUE(rig.replanner->discoveries().empty());
  rig.at(0.6, {7.1, 10}, {7.1, 10}, 5.1, path);
  ASSERT_EQ(rig.replanner->discoveries().size(), 1u);
  EXPECT_EQ(rig.replanner->discoveries()[0].obstacle, 0u);
  EXPECT_DOUBLE_EQ(rig.replanner->discoveries()[0].t_s, 0.6);
  EXPECT_EQ(rig.replanner->discoveries()[0].agent, 0u);
  EXPECT_FALSE(rig.map.hidden(0));
  // Replanning is off: the wall is on the map, but nobody plans again.
  EXPECT_EQ(rig.replanner->plans().size(), 1u);
}

TEST(Replanner, TheDiscovererIsTheFirstHealthyAgentInRange) {
  // The unknown wall x in [9, 10], y in [5, 15]; r_sense 2. Agents 0 and 1 far from it, agent 2 at
  // (7.5, 10) (1.5 m away), agent 3 at (8, 10) (1 m away) but stopped: a failed agent senses
  // nothing. So agent 2 found it.
  Rig rig({box({9, 5}, {10, 15}, false)});
  const PathReference path(rig.replanner->planInitial().result.path);
  const std::vector<Vec2> pos{{2, 10}, {3, 10}, {7.5, 10}, {8, 10}};
  const std::vector<FaultKind> health{FaultKind::kHealthy, FaultKind::kHealthy, FaultKind::kHealthy,
                                      FaultKind::kStop};
  SwarmSnapshot snap;
  snap.t = 0.4;
  snap.positions = pos;
  snap.health = health;
  snap.reference = {5, 10};
  snap.reference_arc = 3.0;
  snap.path = &path;
  rig.replanner->update(snap);
  ASSERT_EQ(rig.replanner->discoveries().size(), 1u);
  EXPECT_EQ(rig.replanner->discoveries()[0].agent, 2u);
  // Only the stopped agent in range: nobody senses the wall (a second rig, the same wall).
  Rig other({box({9, 5}, {10, 15}, false)});
  const PathReference p2(other.replanner->planInitial().result.path);
  const std::vector<Vec2> far{{2, 10}, {3, 10}, {4, 10}, {8, 10}};
  snap.positions = far;
  snap.path = &p2;
  other.replanner->update(snap);
  EXPECT_TRUE(other.replanner->discoveries().empty());
  EXPECT_TRUE(other.map.hidden(0));
}

TEST(Replanner, ChecksOnlyEveryCheckPeriod) {
  // check_period_s 0.5: discovery (and the triggers) run at the first update and then at least
  // 0.5 s later. Updates every 0.1 s from t = 0.1 with the agents 1.9 m from the unknown wall from
  // t = 0.3 on: checks at 0.1 and 0.6, so it is found at 0.6, not 0.3.
  ReplanSpec spec;
  spec.check_period_s = 0.5;
  Rig rig({box({9, 5}, {10, 15}, false)}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  for (int k = 1; k <= 7; ++k) {
    const double t = 0.1 * k;
    const Vec2 p = k < 3 ? Vec2{4, 10} : Vec2{7.1, 10};
    rig.at(t, p, p, p.x - 2.0, path);
  }
  ASSERT_EQ(rig.replanner->discoveries().size(), 1u);
  EXPECT_NEAR(rig.replanner->discoveries()[0].t_s, 0.6, 1e-9);
}

TEST(Replanner, AFailedStallReplanNeedsStallSecondsOfItsOwnBeforeTheNext) {
  // A door across the whole map from the start: nothing can be planned. The swarm sits at (4, 10)
  // (arc 2 on the straight path) while the reference runs ahead (arc 2 + 2 t: the lag passes 3 m at
  // 0.5 s). stall_s 2, checks every 0.1 s from 0.1. The blocked trigger fires at the first check
  // (0.1, fails); the stall trigger at 2.1, when the sample of 0.1 is 2 s old (fails). Its samples
  // are dropped with it, so the next stall needs 2 s of new ones: at 4.2, not at 3.1 (min_interval_s
  // after 2.1) as it would with the old samples kept.
  Obstacle door = box({9, 0}, {10, 20});
  ReplanSpec spec = on();
  spec.stall_s = 2.0;
  Rig rig({door}, spec);
  const PathReference straight(std::vector<Vec2>{{2, 10}, {18, 10}});
  for (int k = 1; k <= 45; ++k) rig.at(0.1 * k, {4, 10}, {4, 10}, 2.0 + 0.2 * k, straight);
  std::vector<double> stalls;
  for (const PlanRecord& p : rig.replanner->plans())
    if (p.trigger == "stall") stalls.push_back(p.t_s);
  ASSERT_EQ(stalls.size(), 2u);
  EXPECT_NEAR(stalls[0], 2.1, 1e-9);
  EXPECT_NEAR(stalls[1], 4.2, 1e-9);
}

TEST(Replanner, TheWindowStartsAtTheSwarmWhenItLagsBehindTheReference) {
  // An unknown wall x in [9, 10], y in [5, 15] between the swarm at (7.5, 10) (arc 5.5 on the
  // straight path; it senses the wall 1.5 m away) and the reference at (12, 10) (arc 10). The
  // window runs from the one behind, the swarm: [5.5, 10 + 10] crosses the wall, so "blocked" fires
  // (a window from the reference alone, [10, 20], would be free).
  Rig rig({box({9, 5}, {10, 15}, false)}, on());
  const PathReference straight(std::vector<Vec2>{{2, 10}, {18, 10}});
  rig.at(0.5, {7.5, 10}, {12, 10}, 10.0, straight);
  ASSERT_EQ(rig.replanner->plans().size(), 1u);  // no planInitial here: the replan is the first record
  EXPECT_EQ(rig.replanner->plans()[0].trigger, "blocked");
}

TEST(Replanner, HealthyCentroidSkipsFailedAgents) {
  // (0, 0), (2, 0), (4, 6) healthy, (100, 100) stopped: (6, 6) / 3 = (2, 2). No health list: all
  // four, (106, 106) / 4 = (26.5, 26.5). None healthy: (0, 0).
  const std::vector<Vec2> pos{{0, 0}, {2, 0}, {4, 6}, {100, 100}};
  const std::vector<FaultKind> health{FaultKind::kHealthy, FaultKind::kHealthy, FaultKind::kHealthy,
                                      FaultKind::kStop};
  EXPECT_EQ(healthyCentroid(pos, health), (Vec2{2, 2}));
  EXPECT_EQ(healthyCentroid(pos, {}), (Vec2{26.5, 26.5}));
  const std::vector<FaultKind> none(4, FaultKind::kVanish);
  EXPECT_EQ(healthyCentroid(pos, none), (Vec2{}));
}

TEST(Replanner, AReferenceBeyondAWallIsNotTheStart) {
  // The swarm at (8, 10), stuck in front of a wall x in [9, 10], y in [5, 15] that it knows; the
  // negotiated reference ran on to (12, 10), beyond the wall. The replan (periodic, to force one)
  // starts from the swarm's own point on the old path, (8, 10) at arc 6, not from the reference.
  ReplanSpec spec = on();
  spec.period_s = 0.1;
  spec.stall_s = 0;
  Rig rig({box({9, 5}, {10, 15})}, spec);
  const PathReference straight(std::vector<Vec2>{{2, 10}, {18, 10}});  // the path before the wall was known
  const auto next = rig.at(0.5, {8, 10}, {12, 10}, 10.0, straight);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(rig.replanner->plans().back().start, (Vec2{8, 10}));
  EXPECT_EQ(next->front(), (Vec2{8, 10}));
  for (std::size_t k = 0; k + 1 < next->size(); ++k) EXPECT_TRUE(rig.map.segmentFree((*next)[k], (*next)[k + 1], 0.2));
}

TEST(Replanner, DiscoveredWallOnTheLookAheadTriggersAPlanFromTheNegotiatedReference) {
  Rig rig({box({9, 5}, {10, 15}, false)}, on());
  const PathReference path(rig.replanner->planInitial().result.path);
  // Sensed at t = 0.6 with the reference at (7.5, 10): the window [5.1, 5.5 + 10] crosses the wall.
  const auto next = rig.at(0.6, {7.1, 10}, {7.5, 10}, 5.5, path);
  ASSERT_TRUE(next.has_value());
  ASSERT_EQ(rig.replanner->plans().size(), 2u);
  const PlanRecord& re = rig.replanner->plans()[1];
  EXPECT_EQ(re.trigger, "blocked");
  EXPECT_DOUBLE_EQ(re.t_s, 0.6);
  EXPECT_TRUE(re.adopted);
  EXPECT_EQ(next->front(), (Vec2{7.5, 10}));  // from the negotiated reference, 1.5 m from the wall
  EXPECT_EQ(next->back(), (Vec2{18, 10}));
  // Around the wall's end: through y >= 15 + 1 or y <= 5 - 1, so longer than the straight 10 m.
  EXPECT_GT(re.result.length, 2.0 * std::hypot(1.5, 6.0));
  for (std::size_t k = 0; k + 1 < next->size(); ++k) EXPECT_TRUE(rig.map.segmentFree((*next)[k], (*next)[k + 1], 0.99));
  // The same window, still blocked on the old path, does not fire twice.
  EXPECT_FALSE(rig.at(0.7, {7.2, 10}, {7.6, 10}, 5.6, path).has_value());
  EXPECT_EQ(rig.replanner->replans(), 1u);
}

TEST(Replanner, ADoorThatClosesTriggersAtItsTimeAndPredictionSeesItEarlier) {
  Obstacle door = box({9, 0}, {10, 20});
  door.motion.appear = 2.0;
  {
    Rig rig({door}, on());
    const PathReference path(rig.replanner->planInitial().result.path);
    EXPECT_FALSE(rig.at(1.9, {4, 10}, {5, 10}, 3.0, path).has_value());
    // t = 2.0: the door spans the whole map, so the replan finds no path; the swarm keeps its path.
    EXPECT_FALSE(rig.at(2.0, {4, 10}, {5, 10}, 3.0, path).has_value());
    ASSERT_EQ(rig.replanner->plans().size(), 2u);
    EXPECT_EQ(rig.replanner->plans()[1].trigger, "blocked");
    EXPECT_FALSE(rig.replanner->plans()[1].adopted);
    // Still blocked past min_interval_s (1 s): a window that stays blocked does not fire again
    // (the stall trigger needs 4 s of samples, which it does not have yet).
    EXPECT_FALSE(rig.at(3.1, {4, 10}, {5, 10}, 3.0, path).has_value());
    EXPECT_EQ(rig.replanner->plans().size(), 2u);
  }
  {
    ReplanSpec spec = on();
    spec.horizon_s = 0.4;  // looks at t + 0.1, 0.2, 0.3, 0.4
    Rig rig({door}, spec);
    const PathReference path(rig.replanner->planInitial().result.path);
    EXPECT_FALSE(rig.at(1.5, {4, 10}, {5, 10}, 3.0, path).has_value());  // 1.9 < 2
    rig.at(1.7, {4, 10}, {5, 10}, 3.0, path);                             // 1.7 + 0.3 = 2.0
    ASSERT_EQ(rig.replanner->plans().size(), 2u);
    EXPECT_EQ(rig.replanner->plans()[1].trigger, "predicted");
    EXPECT_DOUBLE_EQ(rig.replanner->plans()[1].t_s, 1.7);
  }
}

TEST(Replanner, StallAndPeriodTriggers) {
  ReplanSpec spec = on();
  spec.stall_s = 2.0;
  spec.check_period_s = 0.5;
  Rig rig({}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  // The swarm sits at x = 4 (arc 2) while the reference runs on: 2 s without progress, 3 m behind.
  std::optional<std::vector<Vec2>> got;
  double fired = -1;
  for (double t = 0.5; t <= 4.0 + 1e-9 && fired < 0; t += 0.5) {
    got = rig.at(t, {4, 10}, {4, 10}, 2.0 + 2.0 * t, path);
    if (rig.replanner->plans().size() > 1) fired = t;
  }
  // Samples from t = 0.5: at t = 2.5 the sample of t = 0.5 is 2 s old and progress is 0 < 0.5 m,
  // the lag 2 + 5 - 2 = 5 m > 3 m.
  EXPECT_DOUBLE_EQ(fired, 2.5);
  EXPECT_EQ(rig.replanner->plans()[1].trigger, "stall");
  EXPECT_TRUE(got.has_value());
  // A swarm that does not move but keeps up with the reference (lag 1 m < stall_lag_m = 3 m) has
  // not stalled: it is where the reference is (at the goal, say).
  Rig r3({}, spec);
  const PathReference p3(r3.replanner->planInitial().result.path);
  for (double t = 0.5; t <= 6.0 + 1e-9; t += 0.5) r3.at(t, {12, 10}, {12, 10}, 11.0, p3);
  EXPECT_EQ(r3.replanner->plans().size(), 1u);
  // Moving on, no stall: a period of 1.5 s fires 1.5 s after the last adopted plan.
  ReplanSpec per = on();
  per.stall_s = 0;
  per.period_s = 1.5;
  per.check_period_s = 0.5;
  Rig r2({}, per);
  const PathReference p2(r2.replanner->planInitial().result.path);
  for (double t = 0.5; t <= 3.0 + 1e-9; t += 0.5) r2.at(t, {2 + t, 10}, {2 + t, 10}, t, p2);
  ASSERT_EQ(r2.replanner->plans().size(), 3u);  // at 1.5 and at 3.0
  EXPECT_EQ(r2.replanner->plans()[1].trigger, "period");
  EXPECT_DOUBLE_EQ(r2.replanner->plans()[1].t_s, 1.5);
  EXPECT_DOUBLE_EQ(r2.replanner->plans()[2].t_s, 3.0);
  // Issue 29: once the swarm has formed the period stops (the same checks, formed from 0.5 s on).
  Rig r4({}, per);
  const PathReference p4(r4.replanner->planInitial().result.path);
  for (double t = 0.5; t <= 3.0 + 1e-9; t += 0.5) {
    r4.pos.assign(3, Vec2{2 + t, 10});
    SwarmSnapshot snap;
    snap.t = t;
    snap.positions = r4.pos;
    snap.reference = {2 + t, 10};
    snap.reference_arc = t;
    snap.path = &p4;
    snap.formed = true;
    r4.replanner->update(snap);
  }
  EXPECT_EQ(r4.replanner->plans().size(), 1u);
}

TEST(Replanner, AStartInsideTheClearanceMovesOutAndKeepsTheSwarmsPoint) {
  // A box x in [9, 10] y in [0, 9.5]; the swarm and its reference at (8.5, 8), 0.5 m from it (the
  // clearance is 1 m). Period trigger to force a plan.
  ReplanSpec spec = on();
  spec.period_s = 0.1;
  spec.stall_s = 0;
  Rig rig({box({9, 0}, {10, 9.5})}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  const auto next = rig.at(0.5, {8.5, 8}, {8.5, 8}, 7.0, path);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->front(), (Vec2{8.5, 8}));  // the reference itself comes first ...
  // ... then a point of the 0.25 m rings that keeps 1 m from the box (0.5 m out at least), within
  // twice the clearance, in straight sight of the reference.
  const double moved = distance((*next)[1], {8.5, 8});
  EXPECT_GE(moved, 0.5 - 1e-9);
  EXPECT_LE(moved, 2.0 + 1e-9);
  EXPECT_NEAR(moved / 0.25, std::round(moved / 0.25), 1e-9);
  EXPECT_TRUE(rig.map.discFree((*next)[1], 1.0));
  EXPECT_TRUE(rig.map.segmentFree({8.5, 8}, (*next)[1], 0.2));
  // The record's length (summary.json's dynamic.plans[].length) is the length of the path it holds,
  // the prepended stretch from the reference included: longer than the planner's own path by it.
  const PlanRecord& re = rig.replanner->plans().back();
  ASSERT_EQ(re.result.path, *next);
  EXPECT_NEAR(re.result.length, planners::pathLength(*next), 1e-9);
  const std::vector<Vec2> planned(next->begin() + 1, next->end());
  EXPECT_NEAR(re.result.length - planners::pathLength(planned), moved, 1e-9);
}

TEST(Replanner, AFailedAttemptStartsTheMinIntervalClockToo) {
  // A door across the whole map closes at t = 2 s; the periodic trigger (2 s) fires at every check
  // from then on, and no plan can succeed. The blocked replan at 2.0 fails; min_interval_s (1 s)
  // counts from that attempt, so the next one is at 3.0 (not at 2.1: a failed attempt is an
  // attempt), then 4.0. Checks every 0.1 s up to 4.05 s.
  Obstacle door = box({9, 0}, {10, 20});
  door.motion.appear = 2.0;
  ReplanSpec spec = on();
  spec.stall_s = 0;
  spec.period_s = 2.0;
  Rig rig({door}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  for (int k = 1; k <= 40; ++k) EXPECT_FALSE(rig.at(0.1 * k + 0.05, {4, 10}, {5, 10}, 3.0, path).has_value());
  // Checks at 0.15, 0.25, ...: the door is there from the check at 2.05.
  std::vector<double> attempts;
  for (std::size_t k = 1; k < rig.replanner->plans().size(); ++k) {
    EXPECT_FALSE(rig.replanner->plans()[k].adopted);
    attempts.push_back(rig.replanner->plans()[k].t_s);
  }
  ASSERT_EQ(attempts.size(), 3u);
  EXPECT_NEAR(attempts[0], 2.05, 1e-9);
  EXPECT_NEAR(attempts[1], 3.05, 1e-9);
  EXPECT_NEAR(attempts[2], 4.05, 1e-9);
}

TEST(Replanner, AnAdoptedPlanWhoseNewPathIsBlockedAtTheNextCheckFiresAgain) {
  // A door over y in [0, 15] closes at 2 s: the blocked replan at 2.5 is adopted (over the door's
  // top). A second door over y in [15, 20] closes at 3 s, right across the new path. Checks at 1.0, 2.5 and
  // 3.6 s (check_period_s 1): the check at 3.6 (past min_interval_s), sees the new
  // path blocked, and that fires although the old path was blocked at the check before: the adopted
  // plan is a new path, whose window was never seen clear.
  Obstacle low = box({9, 0}, {10, 15});
  low.motion.appear = 2.0;
  Obstacle high = box({9, 15}, {10, 20});
  high.motion.appear = 3.0;
  ReplanSpec spec = on();
  spec.check_period_s = 1.0;
  spec.stall_s = 0;
  Rig rig({low, high}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  EXPECT_FALSE(rig.at(1.0, {4, 10}, {5, 10}, 3.0, path).has_value());
  const auto around = rig.at(2.5, {4, 10}, {5, 10}, 3.0, path);
  ASSERT_TRUE(around.has_value());
  ASSERT_EQ(rig.replanner->plans().size(), 2u);
  EXPECT_EQ(rig.replanner->plans()[1].trigger, "blocked");
  const PathReference over(*around);
  EXPECT_FALSE(rig.at(3.6, {4, 10}, {5, 10}, 0.0, over).has_value());  // no way left: not adopted
  ASSERT_EQ(rig.replanner->plans().size(), 3u);
  EXPECT_EQ(rig.replanner->plans()[2].trigger, "blocked");
  EXPECT_NEAR(rig.replanner->plans()[2].t_s, 3.6, 1e-9);
}

TEST(Replanner, AStartCandidateIsNeverAcrossAThinWall) {
  // The swarm at (5, 10) stands in a 1.1 m slot between two thin walls (x in [4.0, 4.2] and
  // [5.3, 5.5], y in [5, 15]), within the clearance (1 m) of both. The first ring point that keeps
  // the clearance is (6.5, 10), 1.5 m to the right, but across the right wall: it is no start
  // candidate (no straight line to it). Periodic replan at 1 s from the reference (5, 10): the plan
  // that is adopted never passes through a wall, the prepended start included.
  ReplanSpec spec = on();
  spec.stall_s = 0;
  spec.period_s = 1.0;
  Rig rig({box({4.0, 5}, {4.2, 15}), box({5.3, 5}, {5.5, 15})}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  const auto next = rig.at(1.0, {5, 10}, {5, 10}, path.project({5, 10}), path);
  ASSERT_EQ(rig.replanner->plans().size(), 2u);
  EXPECT_EQ(rig.replanner->plans()[1].trigger, "period");
  if (next) {
    for (std::size_t i = 1; i < next->size(); ++i)
      EXPECT_TRUE(rig.map.segmentFree((*next)[i - 1], (*next)[i], 0.2))
          << "segment " << i << ": (" << (*next)[i - 1].x << ", " << (*next)[i - 1].y << ") -> (" << (*next)[i].x
          << ", " << (*next)[i].y << ")";
  }
}

TEST(Replanner, ABlockedWindowRefusedByTheIntervalFiresOnceTheIntervalAllows) {
  // Issue 29, bug 1. Door A (x 9..10, y 8..12) appears at 1.0 s on the straight path: a blocked replan
  // at 1.0 s goes around it. Door B (x 11.5..12.5, y 3..20) appears at 1.5 s across that new path,
  // 0.5 s into min_interval_s = 1 s: refused then, it must fire at 2.0 s (it used to be marked as
  // "already blocked" and never fire; stall has no 4 s of samples yet).
  Obstacle a = box({9, 8}, {10, 12}), b = box({11.5, 3}, {12.5, 20});
  a.motion.appear = 1.0;
  b.motion.appear = 1.5;
  Rig rig({a, b}, on());
  const PathReference first(rig.replanner->planInitial().result.path);
  const auto around = rig.at(1.0, {4, 10}, {5, 10}, 3.0, first);
  ASSERT_TRUE(around.has_value());
  EXPECT_EQ(rig.replanner->plans()[1].trigger, "blocked");
  const PathReference second(*around);
  EXPECT_FALSE(rig.at(1.5, {5, 10}, {5.5, 10}, 0.5, second).has_value());  // refused: 0.5 s < 1 s
  EXPECT_EQ(rig.replanner->plans().size(), 2u);
  const auto third = rig.at(2.0, {5, 10}, {5.5, 10}, 0.5, second);
  ASSERT_EQ(rig.replanner->plans().size(), 3u);
  EXPECT_EQ(rig.replanner->plans()[2].trigger, "blocked");
  EXPECT_DOUBLE_EQ(rig.replanner->plans()[2].t_s, 2.0);
  ASSERT_TRUE(third.has_value());
  // Through the gap under door B (y < 3 - 1).
  double lowest = 20;
  for (const Vec2& q : *third) lowest = std::min(lowest, q.y);
  EXPECT_LE(lowest, 2.0 + 1e-9);
}

TEST(Replanner, AStartInsideAnObstacleStillGetsAPlanFromOutsideIt) {
  // Issue 29, bug 3: a door (x 9..11, y 8..12) over the swarm, its reference, its path point and its
  // centroid all at (10, 10) inside it. Every start used to need a free straight line from inside the
  // door, so the plan was invalid_start; now the rings (to 4 x the clearance) give a start outside it.
  ReplanSpec spec = on();
  spec.period_s = 0.1;
  spec.stall_s = 0;
  Rig rig({box({9, 8}, {11, 12})}, spec);
  rig.replanner->planInitial();
  const PathReference path(std::vector<Vec2>{{2, 10}, {18, 10}});
  const auto next = rig.at(0.5, {10, 10}, {10, 10}, 8.0, path);
  ASSERT_EQ(rig.replanner->plans().size(), 2u);
  const PlanRecord& re = rig.replanner->plans()[1];
  EXPECT_NE(re.result.status, planners::PlanStatus::kInvalidStart);
  ASSERT_TRUE(next.has_value());
  // The path starts outside the door (clearance 1 m: at least 1 m from it), not at the swarm's point.
  EXPECT_TRUE(rig.map.discFree(next->front(), 1.0));
  EXPECT_LE(distance(next->front(), {10, 10}), 4.0 + 1e-9);
  EXPECT_EQ(re.start, next->front());
  EXPECT_EQ(next->back(), (Vec2{18, 10}));
}

TEST(Replanner, TheStartIsWhereTheSwarmIsNotWhereItsEstimatesDrifted) {
  // Issue 29, bug 4: the swarm at (4, 10), its negotiated reference 8 m ahead at (12, 10) (a delayed
  // channel). The swarm's extent is 0 here, so the reference is accepted only within twice the
  // clearance (2 m); the plan starts at the swarm's own point on the path, (4, 10).
  ReplanSpec spec = on();
  spec.period_s = 0.1;
  spec.stall_s = 0;
  Rig rig({}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  const auto next = rig.at(0.5, {4, 10}, {12, 10}, 10.0, path);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->front(), (Vec2{4, 10}));
  EXPECT_EQ(rig.replanner->plans()[1].start, (Vec2{4, 10}));
  // 1.5 m ahead (within 2 m) the reference is used, as before.
  Rig near({}, spec);
  const PathReference p2(near.replanner->planInitial().result.path);
  const auto n2 = near.at(0.5, {4, 10}, {5.5, 10}, 3.5, p2);
  ASSERT_TRUE(n2.has_value());
  EXPECT_EQ(n2->front(), (Vec2{5.5, 10}));
}

TEST(Replanner, AStallPlanStartsAtTheSwarmNotAtTheReferenceAtTheGoal) {
  // The swarm stuck around (12, 10) (agents at y = 4, 10, 16: its extent is 6 m) while the reference
  // sits at the goal (18, 10), 6 m on, so within the extent: a stall plan from there would be a
  // 0-length path at the goal. It starts at the swarm's point on the path, (12, 10): 6 m long.
  ReplanSpec spec = on();
  spec.stall_s = 2.0;
  spec.check_period_s = 0.5;
  Rig rig({}, spec);
  const PathReference path(rig.replanner->planInitial().result.path);
  std::optional<std::vector<Vec2>> got;
  for (double t = 0.5; t <= 3.0 + 1e-9 && rig.replanner->plans().size() < 2; t += 0.5) {
    rig.pos = {{12, 4}, {12, 10}, {12, 16}};
    SwarmSnapshot snap;
    snap.t = t;
    snap.positions = rig.pos;
    snap.reference = {18, 10};
    snap.reference_arc = 16.0;
    snap.path = &path;
    got = rig.replanner->update(snap);
  }
  ASSERT_EQ(rig.replanner->plans().size(), 2u);
  EXPECT_EQ(rig.replanner->plans()[1].trigger, "stall");
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->front(), (Vec2{12, 10}));
  EXPECT_NEAR(rig.replanner->plans()[1].result.length, 6.0, 1e-9);
}

TEST(ReplanRun, SwitchingPathsRestartsTheReferenceOnTheNewPath) {
  const auto dir = test::tempDir("replan_switch");
  const Scenario s = loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {});
  collision::ObstacleWorld world;
  for (const Obstacle& o : s.obstacles) world.add(o);
  Simulation sim(s, world, {{8, 8}, {20, 20}});
  for (int k = 0; k < 50; ++k) sim.advance();  // t = 0.5 s
  const std::vector<Vec2> next{{10, 8}, {20, 8}};
  sim.switchPath(next);
  // The reference starts at the new path's first point at the time of the switch ...
  EXPECT_DOUBLE_EQ(sim.referenceArc(), 0.0);
  EXPECT_EQ(sim.referencePosition(), (Vec2{10, 8}));
  // ... and moves along it at reference.speed (v_max = 5 m/s by default): 0.05 m after one 0.01 s step.
  sim.advance();
  EXPECT_NEAR(sim.referenceArc(), s.reference.speed * 0.01, 1e-12);
  EXPECT_NEAR(sim.referencePosition().x, 10.0 + s.reference.speed * 0.01, 1e-12);
  EXPECT_EQ(sim.path().points(), next);
}

// The minimal fixture scenario with a wall across the first path. `extra` is appended.
std::string wallScenario(const std::filesystem::path& dir, bool known, bool replan) {
  std::string text = test::minimalScenario(dir);
  const std::string from = "  - {type: point, position: [15, 12]}\n";
  const std::string to = std::string("  - {type: box, name: wall, center: [14, 14], size: [1, 8]") +
                         (known ? "" : ", known: false") + "}\n";
  text.replace(text.find(from), from.size(), to);
  text += "replan: {enabled: " + std::string(replan ? "true" : "false") + "}\n";
  return text;
}

RunResult runText(const std::string& text, const std::filesystem::path& dir, int threads = 1) {
  const Scenario s = loadScenarioFromString(text, "mini.yaml", dir.string(), {"duration=4.0"});
  RunOptions o;
  o.threads = threads;
  return runScenario(s, o);
}

TEST(ReplanRun, UnknownWallIsFoundAndTheSwarmReplansDeterministically) {
  const auto dir = test::tempDir("replan_run");
  const std::string text = wallScenario(dir, false, true);
  const RunResult a = runText(text, dir, 1), b = runText(text, dir, 2);
  EXPECT_TRUE(a.dynamic);
  ASSERT_EQ(a.discoveries.size(), 1u);
  ASSERT_GE(a.plans.size(), 2u);
  EXPECT_EQ(a.plans[0].trigger, "initial");
  EXPECT_EQ(a.plans[1].trigger, "blocked");
  EXPECT_EQ(a.summary.replans, a.plans.size() - 1);
  EXPECT_GT(a.summary.flown_path_m, 0.0);
  EXPECT_EQ(a.plan.path, a.plans[0].result.path);
  // Same seed, any thread count: the same plans and trajectories.
  EXPECT_EQ(a.record_pos, b.record_pos);
  ASSERT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t k = 0; k < a.plans.size(); ++k) EXPECT_EQ(a.plans[k].result.path, b.plans[k].result.path);
  // Known from the start, the wall is planned around at t = 0 and never replanned for.
  const RunResult known = runText(wallScenario(dir, true, true), dir);
  EXPECT_EQ(known.plans.size(), 1u);
  EXPECT_TRUE(known.discoveries.empty());
}

TEST(ReplanRun, ADoorAppearingOverTheSwarmPushesAgentsOutAndCountsThoseContactsApart) {
  // Issue 29, bug 3 in a run: a door 1 x 8 m appears at 0.05 s across the middle of the swarm (a disc
  // of radius 3 at (8, 8)). The agents under it are put outside it at once; those contacts are the
  // door's (appeared_over_agents), not collisions; the blocked replan gets a start (no invalid_start).
  const auto dir = test::tempDir("replan_door_over");
  std::string text = test::minimalScenario(dir);
  text.insert(text.find("start:"), "  - {type: box, name: door, center: [8, 8], size: [1, 8], motion: {appear: 0.05}}\n");
  text += "replan: {enabled: true}\n";
  const Scenario s = loadScenarioFromString(text, "mini.yaml", dir.string(), {"duration=1.0", "record_every=1"});
  const RunResult r = runScenario(s);
  EXPECT_GT(r.summary.appeared_over_agents, 0u);
  // The door's box is x 7.5..8.5, y 4..12: right after it appeared (t = 0.06 s) no body overlaps it.
  collision::ObstacleWorld door;
  door.add(box({7.5, 4}, {8.5, 12}));
  ASSERT_GT(r.record_t.size(), 6u);
  EXPECT_NEAR(r.record_t[6], 0.06, 1e-12);
  for (std::size_t i = 0; i < r.n; ++i) EXPECT_TRUE(door.discFree(r.record_pos[6 * r.n + i], s.agents.body_radius)) << i;
  for (const PlanRecord& p : r.plans) EXPECT_NE(p.result.status, planners::PlanStatus::kInvalidStart) << p.t_s;
}

TEST(ReplanRun, TheNavigationFieldKeySwitchesTheFieldOff) {
  // replan.navigation_field (default true): with replanning on and an obstacle the run guides its
  // agents by the field; `false` leaves them the shared path only, and the run differs.
  const auto dir = test::tempDir("replan_nav_key");
  std::string text = test::minimalScenario(dir);
  text.insert(text.find("start:"), "  - {type: box, name: wall, center: [12, 12], size: [1, 6], known: false}\n");
  const std::vector<std::string> sets = {"duration=2.0", "record_every=10"};
  const Scenario on = loadScenarioFromString(text + "replan: {enabled: true}\n", "mini.yaml", dir.string(), sets);
  const Scenario off = loadScenarioFromString(text + "replan: {enabled: true, navigation_field: false}\n", "mini.yaml",
                                              dir.string(), sets);
  EXPECT_TRUE(on.replan.navigation_field);
  EXPECT_FALSE(off.replan.navigation_field);
  EXPECT_TRUE(runScenario(on).navigation_field);
  EXPECT_FALSE(runScenario(off).navigation_field);
  // Without replanning there is no field, whatever the key says.
  const Scenario still = loadScenarioFromString(text + "replan: {enabled: false, navigation_field: true}\n",
                                                "mini.yaml", dir.string(), sets);
  EXPECT_FALSE(runScenario(still).navigation_field);
}

TEST(ReplanRun, StaticRunsAreNotDynamic) {
  const auto dir = test::tempDir("replan_static");
  const Scenario s = loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {});
  const RunResult r = runScenario(s);
  EXPECT_FALSE(r.dynamic);
  EXPECT_TRUE(r.plans.empty());
  EXPECT_EQ(r.summary.replans, 0u);
}

TEST(ReplanRun, ScenarioKeysAndOneLineErrors) {
  const auto dir = test::tempDir("replan_keys");
  const std::string base = test::minimalScenario(dir);
  const Scenario s = loadScenarioFromString(
      base + "replan: {enabled: true, lookahead_m: 4, stall_s: 0, period_s: 2.5, horizon_s: 1, sense_range: 3}\n",
      "mini.yaml", dir.string(), {});
  EXPECT_TRUE(s.replan.enabled);
  EXPECT_EQ(s.replan.lookahead_m, 4.0);
  EXPECT_EQ(s.replan.stall_s, 0.0);
  EXPECT_EQ(s.replan.period_s, 2.5);
  EXPECT_EQ(s.replan.horizon_s, 1.0);
  EXPECT_EQ(s.replan.sense_range, 3.0);
  auto error = [&](const std::string& section) {
    try {
      loadScenarioFromString(base + section, "mini.yaml", dir.string(), {});
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const auto& [section, needle] : std::vector<std::pair<std::string, std::string>>{
           {"replan: {enabeld: true}\n", "unknown key 'replan.enabeld'"},
           {"replan: {enabled: maybe}\n", "replan.enabled = 'maybe' is not a boolean"},
           {"replan: {navigation_field: 2}\n", "replan.navigation_field = '2' is not a boolean"},
           {"replan: {navigation_field: [true]}\n", "replan.navigation_field = '?' is not a boolean"},
           {"replan: {check_period_s: 0}\n", "replan.check_period_s = 0 is not positive"},
           {"replan: {stall_s: -1}\n", "replan.stall_s = -1 is negative"},
           {"replan: 3\n", "replan is not a mapping"}}) {
    const std::string e = error(section);
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e.find("mini.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find(needle), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace swarmform::sim
