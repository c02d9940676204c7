// Moving obstacles (issue 14): poses by hand, the YAML keys and their one-line errors, the
// trajectory CSV, and the world's queries following setTime() (broad phase updated in place).
#include "collision/motion.h"
#include "collision/occupancy_grid.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "collision/world.h"
#include "collision/yaml_entry_reader.h"
#include "core/error.h"

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

const std::string kDir = std::string(SWARMFORM_TEST_DATA) + "/dynamic";

std::vector<Obstacle> build(const std::string& yaml) {
  std::vector<Obstacle> out;
  buildObstacles(YAML::Load(yaml), GeometrySource{"scen.yaml", kDir, "obstacles[0]"}, out);
  return out;
}

std::string errorOf(const std::string& yaml) {
  try {
    build(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Motion, VelocityBouncesAtTheMapEdge) {
  // A disc of radius 1 at x = 8 moving +2 m/s in a [0, 10] map: its centre bounces in [1, 9].
  // t = 0.5: x = 9 (at the wall); t = 1.5: 8 + 3 = 11 -> reflected to 9 - 2 = 7, moving -2 m/s;
  // t = 4.5: 8 + 9 = 17 -> u = 17 - 1 = 16 in a period of 16 -> u = 0 -> x = 1, moving +2 m/s.
  Motion m;
  m.kind = Motion::Kind::kVelocity;
  m.velocity = {2, 0};
  m.anchor = {8, 5};
  m.half_extent = {1, 1};
  m.bounce = {0, 0, 10, 10};
  EXPECT_NEAR(poseAt(m, 0.5).offset.x, 1.0, 1e-12);
  Pose p = poseAt(m, 1.5);
  EXPECT_NEAR(p.offset.x, -1.0, 1e-12);
  EXPECT_NEAR(p.velocity.x, -2.0, 1e-12);
  p = poseAt(m, 4.5);
  EXPECT_NEAR(p.offset.x, -7.0, 1e-12);
  EXPECT_NEAR(p.velocity.x, 2.0, 1e-12);
  EXPECT_NEAR(p.offset.y, 0.0, 1e-12);
  EXPECT_TRUE(p.present);
}

TEST(Motion, WaypointLoopAndAppearDisappear) {
  // Anchor (0,0) -> (4,0) -> (4,3) -> back: legs 4, 3, 5 (total 12) at 2 m/s.
  Motion m;
  m.kind = Motion::Kind::kWaypoints;
  m.waypoints = {{4, 0}, {4, 3}};
  m.speed = 2.0;
  m.appear = 1.0;
  m.disappear = 10.0;
  EXPECT_FALSE(poseAt(m, 0.5).present);
  Pose p = poseAt(m, 1.0);  // 2 m along the first leg
  EXPECT_TRUE(p.present);
  EXPECT_NEAR(p.offset.x, 2.0, 1e-12);
  p = poseAt(m, 2.5);  // 5 m: 1 m up the second leg
  EXPECT_NEAR(p.offset.x, 4.0, 1e-12);
  EXPECT_NEAR(p.offset.y, 1.0, 1e-12);
  EXPECT_NEAR(p.velocity.y, 2.0, 1e-12);
  p = poseAt(m, 8.5);  // 17 m = one loop + 5 m
  EXPECT_NEAR(p.offset.y, 1.0, 1e-12);
  EXPECT_FALSE(poseAt(m, 10.0).present);
}

TEST(Motion, TrajectoryInterpolatesAndHolds) {
  std::istringstream in("t,x,y,theta\n0,5,5,0\n2,9,5,1\n");
  Motion m;
  m.kind = Motion::Kind::kTrajectory;
  m.samples = parseTrajectoryCsv(in, "traj.csv");
  m.anchor = {5, 5};
  Pose p = poseAt(m, 0.5);  // a quarter of the way: x = 6, theta = 0.25
  EXPECT_NEAR(p.offset.x, 1.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.25, 1e-12);
  EXPECT_NEAR(p.velocity.x, 2.0, 1e-12);
  p = poseAt(m, 7.0);  // after the last row: holds it, at rest
  EXPECT_NEAR(p.offset.x, 4.0, 1e-12);
  EXPECT_NEAR(p.velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(poseAt(m, -1.0).offset.x, 0.0, 1e-12);
}

TEST(Motion, TrajectoryCsvErrorsNameTheLine) {
  auto err = [](const std::string& text) {
    std::istringstream in(text);
    try {
      parseTrajectoryCsv(in, "traj.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(err("0,0,0,0\n1,0,0,0\n1,1,1,0\n"),
            "traj.csv:3: trajectory time 1 is not after the previous row's 1.000000 (expected t strictly increasing)");
  EXPECT_NE(err("0,0,0\n").find("traj.csv:1: trajectory row has 3 fields"), std::string::npos);
  EXPECT_NE(err("0,0,0,x\n").find("traj.csv:1: trajectory field theta 'x' is not a number"), std::string::npos);
  EXPECT_NE(err("0,0,0,inf\n").find("is not a number"), std::string::npos);
  EXPECT_NE(err("# nothing\n").find("trajectory has no rows"), std::string::npos);
  EXPECT_NE(err("t,x,y,theta\n0,1,2,3,\n").find("has 5 fields"), std::string::npos);
}

TEST(Motion, YamlKeysAndErrors) {
  std::vector<Obstacle> o = build("{type: circle, center: [5, 5], radius: 1, motion: {velocity: [1, 0]}, known: false}");
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].motion.kind, Motion::Kind::kVelocity);
  EXPECT_EQ(o[0].motion.velocity.x, 1.0);
  EXPECT_FALSE(o[0].known);
  o = build("{type: box, center: [0.5, 0.5], size: [1, 1], motion: {trajectory: traj_ok.csv}}");
  ASSERT_EQ(o[0].motion.samples.size(), 3u);
  EXPECT_EQ(o[0].motion.samples[2].y, 9.0);
  o = build("{type: box, center: [0.5, 0.5], size: [1, 1], motion: {appear: 3}}");
  EXPECT_EQ(o[0].motion.kind, Motion::Kind::kNone);
  EXPECT_TRUE(o[0].motion.active());
  // Static obstacles carry no motion.
  EXPECT_FALSE(build("{type: circle, center: [5, 5], radius: 1}")[0].motion.active());

  const std::string unknown = errorOf("{type: circle, center: [5, 5], radius: 1, motion: {velocty: [1, 0]}}");
  EXPECT_EQ(unknown,
            "scen.yaml:1: obstacles[0].motion (circle): unknown key 'velocty' (expected one of: velocity, waypoints, "
            "speed, trajectory, appear, disappear)");
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {trajectory: traj_backwards.csv}}")
                .find("traj_backwards.csv:4: trajectory time 1.5 is not after the previous row's 2.000000"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {waypoints: [[1, 1]], speed: 0}}")
                .find("motion 'speed' 0 is not positive"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {waypoints: [[1, 1]]}}").find("needs 'speed'"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {velocity: [1, 0], waypoints: [[1, 1]], speed: 1}}")
                .find("more than one of"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {appear: 5, disappear: 2}}")
                .find("'disappear' 2 is not after 'appear' 5"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: 3}").find("motion is not a mapping"),
            std::string::npos);
  EXPECT_NE(errorOf("{type: circle, center: [5, 5], radius: 1, motion: {trajectory: missing.csv}}")
                .find("cannot open the trajectory file"),
            std::string::npos);
  for (const std::string& yaml :
       {std::string("{type: circle, center: [5, 5], radius: 1, motion: {velocty: [1, 0]}}"),
        std::string("{type: circle, center: [5, 5], radius: 1, motion: {appear: 5, disappear: 2}}")}) {
    EXPECT_EQ(errorOf(yaml).find('\n'), std::string::npos);
  }
}

TEST(MovingWorld, QueriesFollowSetTime) {
  // A unit disc starting at (5, 5) moving +1 m/s in x inside [0, 20]^2, a static box far away.
  ObstacleWorld w;
  std::vector<Obstacle> o = build("{type: circle, center: [5, 5], radius: 1, motion: {velocity: [1, 0]}}");
  o[0].motion.bounce = {0, 0, 20, 20};
  w.add(o[0]);
  w.add(build("{type: box, center: [15.5, 15.5], size: [1, 1]}")[0]);
  EXPECT_TRUE(w.hasMotions());
  EXPECT_FALSE(w.discFree({5, 5}, 0.1));
  w.setTime(3.0);  // centre (8, 5)
  EXPECT_TRUE(w.discFree({5, 5}, 0.1));
  EXPECT_FALSE(w.discFree({8, 5}, 0.1));
  EXPECT_NEAR(w.nearest({8, 7}).distance, 1.0, 1e-12);  // 2 from the centre - radius 1
  EXPECT_NEAR(w.nearest({8, 7}).velocity.x, 1.0, 1e-12);
  EXPECT_EQ(w.nearest({8, 7}).obstacle, 0u);
  EXPECT_FALSE(w.segmentFree({8, 0}, {8, 10}, 0.0));
  EXPECT_TRUE(w.segmentFree({5, 0}, {5, 10}, 0.0));
  std::vector<NearestPoint> near;
  w.nearestWithin({10, 5}, 1.5, near);
  ASSERT_EQ(near.size(), 1u);  // 2 - 1 = 1 m away
  EXPECT_NEAR(near[0].distance, 1.0, 1e-12);
  // The broad phase agrees with brute force after the move.
  for (double x = 0.5; x < 20; x += 1.7)
    for (double y = 0.5; y < 20; y += 1.3) {
      EXPECT_EQ(w.nearest({x, y}).distance, w.nearestBruteForce({x, y}).distance) << x << "," << y;
    }
  EXPECT_EQ(w.countOverlaps({8, 5}, 0.5), 1u);
  EXPECT_NEAR(w.currentShape(0).circles[0].center.x, 8.0, 1e-12);
}

TEST(MovingWorld, AbsentObstaclesAreSkippedAndRotationTurnsAboutTheAnchor) {
  ObstacleWorld w;
  // A door (box [4, 6] x [0, 1], anchor (5, 0.5)) that appears at t = 2.
  w.add(build("{type: box, center: [5, 0.5], size: [2, 1], motion: {appear: 2}}")[0]);
  EXPECT_FALSE(w.present(0));
  EXPECT_TRUE(w.discFree({5, 0.5}, 0.2));
  EXPECT_TRUE(std::isinf(w.nearest({5, 0.5}).distance));
  w.setTime(2.0);
  EXPECT_TRUE(w.present(0));
  EXPECT_FALSE(w.discFree({5, 0.5}, 0.2));
  // A trajectory that turns the box by pi/2 about its anchor at t = 4: it then spans x in
  // [4.5, 5.5] and y in [-0.5, 1.5] (anchor (5, 0.5) -> the row's x, y = 5, 0.5).
  Obstacle b = build("{type: box, center: [5, 0.5], size: [2, 1]}")[0];
  b.motion.kind = Motion::Kind::kTrajectory;
  b.motion.samples = {{0, 5, 0.5, 0}, {4, 5, 0.5, std::acos(-1.0) / 2}};
  ObstacleWorld r;
  r.add(b);
  r.setTime(4.0);
  EXPECT_TRUE(r.discFree({4.2, 0.5}, 0.1));
  EXPECT_FALSE(r.discFree({5, 1.4}, 0.05));
  EXPECT_NEAR(r.nearest({5, 3}).distance, 1.5, 1e-9);
}


// Unknown obstacles (issue 14): a hidden obstacle is skipped by every query, as an absent one.
TEST(MovingWorld, HiddenObstaclesAreSkippedByEveryQuery) {
  ObstacleWorld w;
  w.add(build("{type: box, center: [5, 5], size: [2, 2]}")[0]);
  w.add(build("{type: circle, center: [12, 5], radius: 1}")[0]);
  EXPECT_FALSE(w.hidden(0));
  w.setHidden(0, true);
  EXPECT_TRUE(w.hidden(0));
  EXPECT_TRUE(w.discFree({5, 5}, 0.5));
  EXPECT_TRUE(w.segmentFree({0, 5}, {9, 5}, 0.2));
  EXPECT_EQ(w.countOverlaps({5, 5}, 0.5), 0u);
  // The nearest is the circle: |(5,5) - (12,5)| - 1 = 6.
  EXPECT_NEAR(w.nearest({5, 5}).distance, 6.0, 1e-12);
  EXPECT_EQ(w.nearest({5, 5}).obstacle, 1u);
  w.setHidden(0, false);
  EXPECT_FALSE(w.discFree({5, 5}, 0.5));
  EXPECT_NEAR(w.nearest({5, 5}).distance, -1.0, 1e-12);  // 1 m inside the box
  EXPECT_THROW(w.setHidden(2, true), std::out_of_range);
}

// Issue 26 (the Python API moves obstacles between steps): setPose moves a static obstacle as a
// motion would, and every query sees it there.
TEST(MovingWorld, SetPoseMovesAStaticObstacle) {
  ObstacleWorld w;
  w.add(build("{type: circle, center: [5, 5], radius: 1}")[0]);
  w.add(build("{type: circle, center: [20, 5], radius: 1}")[0]);
  EXPECT_FALSE(w.discFree({5, 5}, 0.1));
  Pose p = w.pose(0);
  p.offset = {0.0, 10.0};  // circle 0 now at (5, 15)
  w.setPose(0, p);
  EXPECT_TRUE(w.discFree({5, 5}, 0.1));
  EXPECT_FALSE(w.discFree({5, 15}, 0.1));
  EXPECT_NEAR(w.nearest({5, 12}).distance, 2.0, 1e-12);  // |(5,12) - (5,15)| - 1
  EXPECT_EQ(w.nearest({5, 12}).obstacle, 0u);
  EXPECT_FALSE(w.segmentFree({0, 15}, {10, 15}, 0.1));
  EXPECT_EQ(w.countOverlaps({5, 15}, 0.5), 1u);
  EXPECT_THROW(w.setPose(2, p), std::out_of_range);
}

// Bug fixed with issue 14: rasterisation read the written geometry, so a planner saw a door before
// it closed, a moving obstacle where it started and an unknown obstacle at once.
TEST(MovingWorld, RasterisationSeesTheWorldAsQueriesDo) {
  ObstacleWorld w;
  std::vector<Obstacle> cart = build("{type: box, center: [2.5, 2.5], size: [1, 1], motion: {velocity: [2, 0]}}");
  cart[0].motion.bounce = {0, 0, 10, 10};
  w.add(cart[0]);
  w.add(build("{type: box, center: [2.5, 7.5], size: [1, 1], motion: {appear: 1}}")[0]);
  w.add(build("{type: box, center: [7.5, 7.5], size: [1, 1]}")[0]);
  w.setHidden(2, true);
  const core::Bounds b{0, 0, 10, 10};
  auto blocked = [&](double x, double y) {
    const OccupancyGrid g = rasterize(w, b, 1.0, 0.0);
    return g.blocked[static_cast<std::size_t>(std::floor(y)) * g.width + static_cast<std::size_t>(std::floor(x))] != 0;
  };
  // t = 0: the cart covers cell (2, 2); the door is absent; the unknown box is hidden.
  EXPECT_TRUE(blocked(2.5, 2.5));
  EXPECT_FALSE(blocked(2.5, 7.5));
  EXPECT_FALSE(blocked(7.5, 7.5));
  // t = 2: the cart's centre is at 2.5 + 2 * 2 = 6.5 (cell 6), the door is there.
  w.setTime(2.0);
  EXPECT_FALSE(blocked(2.5, 2.5));
  EXPECT_TRUE(blocked(6.5, 2.5));
  EXPECT_TRUE(blocked(2.5, 7.5));
  w.setHidden(2, false);
  EXPECT_TRUE(blocked(7.5, 7.5));
}
}  // namespace
}  // namespace swarmform::collision
