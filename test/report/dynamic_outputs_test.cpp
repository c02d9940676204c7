// What a dynamic run's figures and replay page show (report/dynamic_obstacles.h, docs/dynamic.md
// "What the figures and the replay show"): the moving obstacles' sampled poses, the obstacles gone at
// the end, the discovery of an unknown one, the adopted plans and the plan shown at a time. Static
// runs are untouched (their figure data and page carry none of it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report/dynamic_obstacles.h"
#include "report/figures.h"
#include "report/outputs.h"
#include "report/plot.h"
#include "report/replay.h"
#include "sim/scenario.h"
#include "sim/sim_fixtures.h"
#include "sim/simulation.h"
#include "report/replay_decode.h"

namespace swarmform::report {
namespace {

using core::Vec2;
using test::int16At;
using test::unbase64;

// A 1 s run on a 30 m map (record every 10 steps of 0.01 s: frames at 0, 0.1, ..., 1.0) with, besides
// the mini scenario's static point obstacle (index 0):
//   1 cart:   a disc of radius 0.5 at (5, 25) on the loop (5, 25) -> (11, 25) -> back at 2 m/s;
//   2 door:   a 1 x 2 box at (14, 3) that appears at 0.55 s;
//   3 gate:   a 2 x 2 box at (3, 15) that disappears at 0.45 s;
//   4 hidden: an unknown 1 x 1 box at (27, 5), far from the swarm.
std::string dynamicScenario(const std::filesystem::path& dir) {
  std::string text = test::minimalScenario(dir);
  const std::string marker = "  - {type: point, position: [15, 12]}\n";
  const std::size_t at = text.find(marker);
  text.insert(at + marker.size(),
              "  - {type: circle, name: cart, center: [5, 25], radius: 0.5, motion: {waypoints: [[11, 25]], speed: 2}}\n"
              "  - {type: box, name: door, center: [14, 3], size: [1, 2], motion: {appear: 0.55}}\n"
              "  - {type: box, name: gate, center: [3, 15], size: [2, 2], motion: {disappear: 0.45}}\n"
              "  - {type: box, name: hidden, center: [27, 5], size: [1, 1], known: false}\n");
  return text;
}

class DynamicOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("dynamic_outputs");
    scenario = sim::loadScenarioFromString(dynamicScenario(dir), "dyn.yaml", dir.string(), {});
    result = sim::runScenario(scenario);
    ASSERT_TRUE(result.dynamic);
    ASSERT_EQ(result.record_t.size(), 11u);
    ASSERT_EQ(result.plans.size(), 1u);
    // Two more plans as a replanning run records them: an adopted one at 0.3 s and one at 0.6 s that
    // was not adopted.
    sim::PlanRecord replan;
    replan.t_s = 0.3;
    replan.trigger = "blocked";
    replan.adopted = true;
    replan.result.status = planners::PlanStatus::kExact;
    replan.result.path = {{9, 9}, {9, 20}, {20, 20}};
    result.plans.push_back(replan);
    sim::PlanRecord failed;
    failed.t_s = 0.6;
    failed.trigger = "stall";
    failed.adopted = false;
    failed.result.status = planners::PlanStatus::kTimeout;
    failed.result.path = {{8, 8}, {1, 1}};  // a path the swarm did not switch to
    result.plans.push_back(failed);
    // Agent 0 discovered the hidden box at 0.35 s (between the frames at 0.3 and 0.4 s).
    result.discoveries.push_back({0.35, 4, 0});
  }
  std::filesystem::path dir;
  sim::Scenario scenario;
  sim::RunResult result;
};

TEST(DynamicObstacles, WaypointLoopAnchorSampledAtGivenTimes) {
  // The traffic scenario's cart_a: a disc of radius 0.8 at (12, 22) looping to (22, 12) and back at
  // 1.5 m/s. The leg is 10 sqrt 2 = 14.1421 m, the loop 28.2843 m; along the first leg the direction
  // is (1, -1) / sqrt 2.
  sim::Scenario s;
  collision::Obstacle cart;
  cart.type = "circle";
  cart.name = "cart_a";
  cart.circles = {{{12, 22}, 0.8}};
  cart.motion.kind = collision::Motion::Kind::kWaypoints;
  cart.motion.waypoints = {{22, 12}};
  cart.motion.speed = 1.5;
  collision::Obstacle wall;  // static: not listed
  wall.type = "circle";
  wall.circles = {{{40, 40}, 1.0}};
  s.obstacles = {wall, cart};
  sim::RunResult r;
  r.dynamic = true;
  const std::vector<ObstacleTimeline> tl = obstacleTimelines(s, r, {0.0, 2.0, 10.0, 20.0});
  ASSERT_EQ(tl.size(), 1u);
  EXPECT_EQ(tl[0].obstacle, 1u);
  EXPECT_TRUE(tl[0].moves);
  EXPECT_FALSE(tl[0].timed);
  EXPECT_TRUE(tl[0].known);
  EXPECT_EQ(tl[0].anchor, Vec2(12, 22));  // the centre of its bounding box [11.2, 12.8] x [21.2, 22.8]
  ASSERT_EQ(tl[0].poses.size(), 4u);
  const double h = 1.0 / std::sqrt(2.0);
  const Vec2 expected[] = {
      {12, 22},                                        // t = 0
      {12 + 3 * h, 22 - 3 * h},                        // t = 2: 3 m along the first leg = (14.1213, 19.8787)
      {22 - 0.857864 * h, 12 + 0.857864 * h},          // t = 10: 15 m, 0.8579 m back from (22, 12) = (21.3934, 12.6066)
      {12 + 1.715729 * h, 22 - 1.715729 * h},          // t = 20: 30 m = one loop + 1.7157 m = (13.2132, 20.7868)
  };
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 a = posedAnchor(tl[0].anchor, tl[0].poses[k]);
    EXPECT_NEAR(a.x, expected[k].x, 1e-5) << "sample " << k;
    EXPECT_NEAR(a.y, expected[k].y, 1e-5) << "sample " << k;
    EXPECT_TRUE(tl[0].poses[k].present);
  }
  // The posed disc is the written one shifted by the offset: at t = 2 its centre is the anchor.
  const collision::Obstacle at2 = posedObstacle(cart, tl[0].anchor, tl[0].poses[1]);
  EXPECT_NEAR(at2.circles[0].center.x, 14.12132, 1e-5);
  EXPECT_NEAR(at2.circles[0].center.y, 19.87868, 1e-5);
  EXPECT_EQ(at2.circles[0].radius, 0.8);
  // A run that is not dynamic lists nothing.
  r.dynamic = false;
  EXPECT_TRUE(obstacleTimelines(s, r, {0.0}).empty());
}

TEST(DynamicObstacles, PosedObstacleTurnsAboutTheAnchor) {
  // The unit square [0, 2] x [0, 2] (anchor (1, 1)) turned by 90 degrees and shifted by (10, 0):
  // its vertex (2, 0) is 1 right and 1 down of the anchor; turned, 1 right and 1 up: (2, 2) + (10, 0).
  collision::Obstacle sq;
  sq.convex_pieces = {{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}};
  sq.outline = {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  collision::Pose p;
  p.offset = {10, 0};
  p.theta = M_PI / 2;
  const collision::Obstacle o = posedObstacle(sq, {1, 1}, p);
  EXPECT_NEAR(o.convex_pieces[0].vertices[1].x, 12.0, 1e-12);
  EXPECT_NEAR(o.convex_pieces[0].vertices[1].y, 2.0, 1e-12);
  EXPECT_NEAR(o.outline[0][0].x, 12.0, 1e-12);  // (0, 0): 1 left, 1 down -> 1 right, 1 down = (2, 0)
  EXPECT_NEAR(o.outline[0][0].y, 0.0, 1e-12);
}

TEST(DynamicObstacles, PlanShownAtAFrameTime) {
  // Adopted plans at 0, 2.51 and 7 s: the one the swarm follows at t is the last started by t.
  const std::vector<double> times = {0.0, 2.51, 7.0};
  EXPECT_EQ(planAt(times, 0.0), 0u);
  EXPECT_EQ(planAt(times, 2.5), 0u);
  EXPECT_EQ(planAt(times, 2.51), 1u);
  EXPECT_EQ(planAt(times, 6.99), 1u);
  EXPECT_EQ(planAt(times, 10.0), 2u);
  EXPECT_FALSE(planAt(times, -0.1).has_value());
  EXPECT_FALSE(planAt({}, 1.0).has_value());
  collision::Pose there, gone;
  gone.present = false;
  EXPECT_EQ(lastPresent({there, there, gone}), 1u);
  EXPECT_FALSE(lastPresent({gone}).has_value());
}

TEST_F(DynamicOutputsTest, AgentPositionBetweenFramesIsInterpolated) {
  const std::size_t n = result.n;
  const Vec2 p3 = result.record_pos[3 * n + 0], p4 = result.record_pos[4 * n + 0];
  const Vec2 q = agentPositionAt(result, 0, 0.35);  // halfway between the frames at 0.3 and 0.4 s
  EXPECT_NEAR(q.x, 0.5 * (p3.x + p4.x), 1e-9);
  EXPECT_NEAR(q.y, 0.5 * (p3.y + p4.y), 1e-9);
  EXPECT_EQ(agentPositionAt(result, 0, -1.0), result.record_pos[0]);
  EXPECT_EQ(agentPositionAt(result, 0, 99.0), result.record_pos[10 * n]);
}

TEST_F(DynamicOutputsTest, FigureDataHoldsEveryAdoptedPlanAndTheObstaclesAtTheEnd) {
  const FigureData fig = runFigureData(scenario, result);
  // The last adopted plan is the path; the initial one is an earlier plan; the failed one is not drawn.
  EXPECT_EQ(fig.path, result.plans[1].result.path);
  ASSERT_EQ(fig.earlier_paths.size(), 1u);
  EXPECT_EQ(fig.earlier_paths[0], result.plans[0].result.path);
  EXPECT_EQ(fig.path_label, "plan at 0.30 s, blocked");
  // Only the static point stays in `obstacles`; the other four are dynamic, in scenario order.
  ASSERT_EQ(fig.obstacles.size(), 1u);
  ASSERT_EQ(fig.dynamic_obstacles.size(), 4u);
  const auto& cart = fig.dynamic_obstacles[0];
  EXPECT_TRUE(cart.moves);
  EXPECT_TRUE(cart.present_at_end);
  // Its anchor at the 11 recorded times: (5 + 2 t, 25), so (5, 25) ... (7, 25); at the end the disc is at (7, 25).
  ASSERT_EQ(cart.track.size(), 11u);
  EXPECT_NEAR(cart.track[0].x, 5.0, 1e-9);
  EXPECT_NEAR(cart.track[5].x, 6.0, 1e-6);
  EXPECT_NEAR(cart.track[10].x, 7.0, 1e-6);
  EXPECT_NEAR(cart.track[10].y, 25.0, 1e-9);
  EXPECT_NEAR(cart.shape.circles[0].center.x, 7.0, 1e-6);
  const auto& door = fig.dynamic_obstacles[1];  // appeared at 0.55 s: there at the end, drawn plainly
  EXPECT_FALSE(door.moves);
  EXPECT_TRUE(door.present_at_end);
  EXPECT_TRUE(door.track.empty());
  const auto& gate = fig.dynamic_obstacles[2];  // gone at 0.45 s: its last pose is that of t = 0.4
  EXPECT_FALSE(gate.present_at_end);
  EXPECT_NEAR(gate.shape.convex_pieces[0].vertices[0].x, 2.0, 1e-9);  // not moved: [2, 4] x [14, 16]
  const auto& hidden = fig.dynamic_obstacles[3];
  EXPECT_FALSE(hidden.known);
  ASSERT_TRUE(hidden.discovered_s.has_value());
  EXPECT_EQ(*hidden.discovered_s, 0.35);
  const Vec2 by = agentPositionAt(result, 0, 0.35);
  EXPECT_EQ(hidden.discovered_at, by);
}

TEST_F(DynamicOutputsTest, FiguresDrawTheDynamicObstaclesAndPlans) {
  const FigureData fig = runFigureData(scenario, result);
  const std::string png = (dir / "fig_path.png").string();
  drawPathFigure(fig, png);
  const RgbImage img = readPng(png);
  auto at = [&](Vec2 p) {
    const Vec2 q = mapFigurePixel(fig, p);
    return img.at(static_cast<int>(q.x), static_cast<int>(q.y));
  };
  // The cart at its final pose (7, 25) is orange (0.93, 0.55, 0.10); where it started, (5, 25), only
  // its thin track passes: 0.3 m above it the map is white.
  const Color cart = at({7.0, 25.0});
  EXPECT_NEAR(cart.r, 0.93, 0.05);
  EXPECT_NEAR(cart.g, 0.55, 0.05);
  EXPECT_NEAR(cart.b, 0.10, 0.05);
  const Color start = at({5.4, 25.3});  // (off the grid lines at multiples of 5 m)
  EXPECT_GT(start.r + start.g + start.b, 2.9);
  // The door (appeared) is filled like an obstacle; the gate (gone) only outlined: its centre is white.
  const Color door = at({14.0, 3.0});
  EXPECT_LT(door.r + door.g + door.b, 0.5);
  const Color gate = at({3.3, 14.7});
  EXPECT_GT(gate.r + gate.g + gate.b, 2.9);
  // The unknown box is lightly filled (gray at 30 % over white: 1 - 0.3 * 0.45 = 0.865).
  const Color hidden = at({27.2, 5.2});
  EXPECT_NEAR(hidden.r, 0.865, 0.03);
  // The earlier plan's middle vertex region: the initial plan is faded blue, not white and not the
  // last plan's full blue. The last plan's segment (9, 9) -> (9, 20) at (9, 15) is full blue.
  const Color last = at({9.0, 15.0});
  EXPECT_LT(last.r, 0.3);
  EXPECT_GT(last.b, 0.7);
  // The trajectories figure draws without error and differs from one without dynamic obstacles.
  drawTrajectoriesFigure(fig, (dir / "fig_trajectories.png").string());
  FigureData plain = fig;
  plain.dynamic_obstacles.clear();
  plain.earlier_paths.clear();
  drawTrajectoriesFigure(plain, (dir / "fig_trajectories_plain.png").string());
  const RgbImage a = readPng((dir / "fig_trajectories.png").string());
  const RgbImage b = readPng((dir / "fig_trajectories_plain.png").string());
  std::size_t differ = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const Color p = a.at(x, y), q = b.at(x, y);
      differ += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) > 0.1;
    }
  EXPECT_GT(differ, 500u);
}

TEST_F(DynamicOutputsTest, ReplayCarriesPosesPresenceDiscoveryAndAdoptedPlans) {
  const nlohmann::json j = nlohmann::json::parse(replayData(scenario, result));
  // Static geometry: only the point obstacle.
  EXPECT_EQ(j["circles"].size(), 1u);
  EXPECT_EQ(j["polygons"].size(), 0u);
  // Adopted plans only, with their times.
  ASSERT_EQ(j["plans"].size(), 2u);
  EXPECT_EQ(j["plans"][0]["t"], 0.0);
  EXPECT_EQ(j["plans"][0]["trigger"], "initial");
  EXPECT_EQ(j["plans"][1]["t"], 0.3);
  EXPECT_EQ(j["plans"][1]["path"], nlohmann::json::parse("[[9.0,9.0],[9.0,20.0],[20.0,20.0]]"));
  ASSERT_EQ(j["obstacles"].size(), 4u);
  const double step = j["quant"]["step"], cx = j["quant"]["cx"], cy = j["quant"]["cy"];
  const auto& cart = j["obstacles"][0];
  EXPECT_EQ(cart["name"], "cart");
  EXPECT_EQ(cart["anchor"], nlohmann::json::parse("[5.0,25.0]"));
  EXPECT_FALSE(cart.contains("present"));  // always there
  const std::vector<std::uint8_t> pose = unbase64(cart["pose"].get<std::string>());
  ASSERT_EQ(pose.size(), 11u * 6u);  // x, y, theta (int16 each) per frame
  for (std::size_t k = 0; k < 11; ++k) {
    // The anchor at 0.1 k s: (5 + 0.2 k, 25), to within half a quantisation step (30 m / 65,000 / 2).
    EXPECT_NEAR(cx + int16At(pose, 6 * k) * step, 5.0 + 0.2 * k, step / 2 + 1e-9) << "frame " << k;
    EXPECT_NEAR(cy + int16At(pose, 6 * k + 2) * step, 25.0, step / 2 + 1e-9) << "frame " << k;
    EXPECT_EQ(int16At(pose, 6 * k + 4), 0);
  }
  const auto& door = j["obstacles"][1];
  EXPECT_FALSE(door.contains("pose"));  // does not move
  // Present from 0.55 s: absent at frames 0-5, there at 6-10 -> bits 6..10 of two bytes: 0xc0, 0x07.
  EXPECT_EQ(unbase64(door["present"].get<std::string>()), (std::vector<std::uint8_t>{0xc0, 0x07}));
  // The gate: there at frames 0-4 only -> 0x1f, 0x00.
  EXPECT_EQ(unbase64(j["obstacles"][2]["present"].get<std::string>()), (std::vector<std::uint8_t>{0x1f, 0x00}));
  const auto& hidden = j["obstacles"][3];
  EXPECT_EQ(hidden["known"], false);
  EXPECT_EQ(hidden["discovered"], 0.35);
  EXPECT_FALSE(hidden.contains("pose"));
  EXPECT_FALSE(hidden.contains("present"));
  EXPECT_NEAR(j["theta_step"].get<double>(), M_PI / 32767.0, 1e-15);
}

TEST(DynamicOutputs, StaticRunsCarryNoneOfIt) {
  const std::filesystem::path dir = test::tempDir("static_outputs");
  const sim::Scenario s = sim::loadScenarioFromString(test::minimalScenario(dir), "mini.yaml", dir.string(), {});
  const sim::RunResult r = sim::runScenario(s);
  ASSERT_FALSE(r.dynamic);
  const nlohmann::json j = nlohmann::json::parse(replayData(s, r));
  EXPECT_FALSE(j.contains("plans"));
  EXPECT_FALSE(j.contains("obstacles"));
  EXPECT_FALSE(j.contains("theta_step"));
  const FigureData fig = runFigureData(s, r);
  EXPECT_TRUE(fig.earlier_paths.empty());
  EXPECT_TRUE(fig.dynamic_obstacles.empty());
  EXPECT_TRUE(fig.path_label.empty());
  EXPECT_EQ(fig.obstacles.size(), s.obstacles.size());
  EXPECT_EQ(fig.path, r.plan.path);
}

}  // namespace
}  // namespace swarmform::report
