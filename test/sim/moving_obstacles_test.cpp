// Moving obstacles in a run (issue 14): the agents see the world at the current time, the run is
// deterministic for any thread count, and bad input gets a one-line error.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

// The minimal scenario with a unit disc at (8, 14) instead of the point obstacle; `motion` is its
// motion mapping ("" for a static disc). The swarm (disc of radius 3 around (8, 8)) reaches y = 11.
std::string scenario(const std::filesystem::path& dir, const std::string& motion) {
  std::string text = test::minimalScenario(dir);
  const std::string from = "  - {type: point, position: [15, 12]}\n";
  const std::string to =
      "  - {type: circle, center: [8, 14], radius: 1" + (motion.empty() ? "" : ", motion: " + motion) + "}\n";
  text.replace(text.find(from), from.size(), to);
  return text;
}

RunResult run(const std::string& text, const std::filesystem::path& dir, int threads = 1) {
  const Scenario s = loadScenarioFromString(text, "mini.yaml", dir.string(), {"duration=2.0"});
  RunOptions o;
  o.record_trajectories = false;
  o.threads = threads;
  return runScenario(s, o);
}

TEST(MovingObstacles, AgentsSeeTheObstacleWhereItIsNow) {
  const auto dir = test::tempDir("moving_obstacles");
  // Moving down at 1.5 m/s, the disc's lower edge is at y = 13 - 1.5 t: over the swarm's top rows
  // (y <= 11) after 1.3 s. Static, it stays 2 m above them.
  const RunResult moving = run(scenario(dir, "{velocity: [0, -1.5]}"), dir);
  const RunResult still = run(scenario(dir, ""), dir);
  ASSERT_EQ(moving.final_positions.size(), still.final_positions.size());
  EXPECT_NE(moving.final_positions, still.final_positions);
  // No agent is inside the disc at the end: its centre is at (8, 14 - 1.5 * 1.99) = (8, 11.015)
  // (the last step sees the world at t = 1.99 s).
  for (const core::Vec2& p : moving.final_positions) EXPECT_GT(distance(p, {8, 11.015}), 1.0) << p.x << "," << p.y;
}

TEST(MovingObstacles, DeterministicForAnyThreadCount) {
  const auto dir = test::tempDir("moving_obstacles_det");
  const std::string text = scenario(dir, "{velocity: [0, -1.5]}");
  const RunResult a = run(text, dir, 1), b = run(text, dir, 1), c = run(text, dir, 2);
  EXPECT_EQ(a.final_positions, b.final_positions);
  EXPECT_EQ(a.final_positions, c.final_positions);
  EXPECT_EQ(a.summary.collisions, c.summary.collisions);
}

TEST(MovingObstacles, DoorAppearsAtItsTime) {
  const auto dir = test::tempDir("moving_obstacles_door");
  // A disc that appears only after the run is invisible during it: the run equals one with the
  // disc parked in the far corner (28, 2), out of every agent's reach.
  const RunResult absent = run(scenario(dir, "{appear: 100}"), dir);
  std::string far = scenario(dir, "");
  far.replace(far.find("center: [8, 14]"), 15, "center: [28, 2]");
  const RunResult away = run(far, dir);
  EXPECT_EQ(absent.final_positions, away.final_positions);
}

TEST(MovingObstacles, OneLineErrors) {
  const auto dir = test::tempDir("moving_obstacles_err");
  auto error = [&](const std::string& text) {
    try {
      loadScenarioFromString(text, "mini.yaml", dir.string(), {});
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = error(scenario(dir, "{velocity: [0, -1], sped: 2}"));
  EXPECT_EQ(unknown.find('\n'), std::string::npos);
  EXPECT_NE(unknown.find("mini.yaml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key 'sped'"), std::string::npos) << unknown;
  // On the swarm: a moving disc at (9, 9) is 0.41 m from the placement centre (8, 8).
  std::string on = scenario(dir, "{velocity: [0, -1]}");
  on.replace(on.find("center: [8, 14]"), 15, "center: [9, 9.5]");
  const std::string swarm = error(on);
  EXPECT_EQ(swarm.find('\n'), std::string::npos);
  EXPECT_NE(swarm.find("starts on the swarm"), std::string::npos) << swarm;
  // On the goal (20, 20): the start/goal check sees the obstacle where it is at t = 0.
  std::string goal = scenario(dir, "{velocity: [0, -1]}");
  goal.replace(goal.find("center: [8, 14]"), 15, "center: [20, 20]");
  const std::string g = error(goal);
  EXPECT_NE(g.find("goal (20, 20) is inside obstacle"), std::string::npos) << g;
}

}  // namespace
}  // namespace swarmform::sim
