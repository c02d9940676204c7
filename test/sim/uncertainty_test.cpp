// The uncertainty models (sim/uncertainty.h, docs/uncertainty.md): each model alone, the scenario
// keys and their errors, and "every model off == the perfect run".
#include "sim/uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <numbers>

#include "collision/world.h"
#include "core/error.h"
#include "core/rng.h"
#include "formation/controller.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

class UncertaintyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("uncertainty");
    base = test::minimalScenario(dir);
  }
  Scenario load(const std::vector<std::string>& overrides = {}) {
    return loadScenarioFromString(base, "mini.yaml", dir.string(), overrides);
  }
  std::string error(const std::vector<std::string>& overrides) {
    try {
      load(overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static collision::ObstacleWorld worldOf(const Scenario& s) {
    collision::ObstacleWorld w;
    for (const auto& o : s.obstacles) w.add(o);
    return w;
  }
  std::filesystem::path dir;
  std::string base;
};

// ---- actuation ----

TEST(Actuation, NoiseHasTheConfiguredMeanAndDeviation) {
  // command (1, -2), sigma 0.1: executed velocities have mean (1, -2) and sd 0.1 per axis (20000
  // draws: standard error 0.0007 of the mean, 0.0005 of the sd).
  KeyedDraws d(streamSeed(5, Stream::kActuation), 1, 2);
  double sx = 0, sy = 0, sxx = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Vec2 v = actuate({}, {1, -2}, 0.01, 0.0, 0.1, d.gaussian(), d.gaussian(), 100.0).executed;
    sx += v.x, sy += v.y, sxx += v.x * v.x;
  }
  const double mx = sx / n;
  EXPECT_NEAR(mx, 1.0, 0.004);
  EXPECT_NEAR(sy / n, -2.0, 0.004);
  EXPECT_NEAR(std::sqrt(sxx / n - mx * mx), 0.1, 0.003);
}

TEST(Actuation, FirstOrderResponseAndSpeedLimit) {
  // tau = 0.05, dt = 0.01: alpha = 0.2; from 0 toward (5, 0): 1, then 1 + 0.2 * 4 = 1.8.
  Vec2 v = actuate({}, {5, 0}, 0.01, 0.05, 0.0, 0, 0, 10.0).executed;
  EXPECT_DOUBLE_EQ(v.x, 1.0);
  v = actuate(v, {5, 0}, 0.01, 0.05, 0.0, 0, 0, 10.0).executed;
  EXPECT_DOUBLE_EQ(v.x, 1.8);
  // tau = 0: the command itself; the limit 3 saturates |(3, 4)| = 5 to (1.8, 2.4).
  v = actuate({}, {3, 4}, 0.01, 0.0, 0.0, 0, 0, 3.0).executed;
  EXPECT_NEAR(v.x, 1.8, 1e-12);
  EXPECT_NEAR(v.y, 2.4, 1e-12);
}

TEST(Actuation, TheLagDoesNotIntegrateTheNoise) {
  // Issue 29: tau = 0.2 s, dt = 0.01 s (alpha = 0.05), command 0 and the same noise draw (1, 0) at
  // sigma 1 every step. The actuator's state stays 0, so every step executes exactly (1, 0). Fed back
  // into the lag, the noise would add up instead: 1, 1.95, 2.85, ... -> 1 / alpha = 20.
  Vec2 lagged;
  for (int k = 0; k < 100; ++k) {
    const Actuated a = actuate(lagged, {0, 0}, 0.01, 0.2, 1.0, 1.0, 0.0, 100.0);
    lagged = a.lagged;
    EXPECT_DOUBLE_EQ(a.executed.x, 1.0) << "step " << k;
    EXPECT_DOUBLE_EQ(a.executed.y, 0.0);
  }
  EXPECT_EQ(lagged, (Vec2{0, 0}));
  // With a command the state follows it alone: (5, 0) after one step is 0.05 * 5 = 0.25, executed 1.25.
  const Actuated b = actuate({}, {5, 0}, 0.01, 0.2, 1.0, 1.0, 0.0, 100.0);
  EXPECT_DOUBLE_EQ(b.lagged.x, 0.25);
  EXPECT_DOUBLE_EQ(b.executed.x, 1.25);
}

TEST(Actuation, SpeedLimitsAroundVmax) {
  const std::vector<double> lim = speedLimits(2000, 5.0, 0.2, 3);
  double sum = 0, lo = 1e9, hi = 0;
  for (double l : lim) sum += l, lo = std::min(lo, l), hi = std::max(hi, l);
  EXPECT_GE(lo, 4.0);  // 5 (1 - 0.2)
  EXPECT_LE(hi, 6.0);  // 5 (1 + 0.2)
  EXPECT_NEAR(sum / 2000, 5.0, 0.05);  // sd of the mean: 0.577 / sqrt(2000) = 0.013
  EXPECT_EQ(speedLimits(3, 5.0, 0.0, 3), (std::vector<double>{5, 5, 5}));
}

TEST_F(UncertaintyTest, NoCommandExceedsTheSpeedLimitUnderActuationNoise) {
  // The swarm flies at the controller's saturation (c1 = v_max = 5 m/s) with 2 m/s of noise per axis:
  // before the limit, most noisy velocities are faster than 5 m/s. The executed velocity is saturated
  // last, so no agent ever moves faster than its own limit: v_max, or with speed_spread 0.3 its draw
  // in [3.5, 6.5] (speedLimits with the run's seed), with and without the actuator lag.
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"actuation.speed_spread=0.3"}, {"actuation.response_time=0.05"}}) {
    std::vector<std::string> o{"actuation.velocity_noise=2"};
    o.insert(o.end(), extra.begin(), extra.end());
    const Scenario s = load(o);
    SCOPED_TRACE(extra.empty() ? "noise only" : extra[0]);
    const std::vector<double> limit = speedLimits(s.n, s.agents.v_max, s.uncertainty.actuation.speed_spread, s.seed);
    const collision::ObstacleWorld world = worldOf(s);
    Simulation sim(s, world, {{8, 8}, {20, 20}});
    std::size_t near_limit = 0, samples = 0;
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      sim.advance();
      for (std::size_t i = 0; i < sim.size(); ++i) {
        const double v = sim.velocities()[i].norm();
        worst = std::max(worst, v / limit[i]);
        near_limit += v > 0.99 * limit[i];
        ++samples;
      }
    }
    EXPECT_LE(worst, 1.0 + 1e-12);
    EXPECT_GT(near_limit, samples / 4) << "the test needs agents at their limit";
  }
}

TEST(Channel, StaleVelocityEstimateDecays) {
  // stale_steps 50, gain 0.1: silent 49 steps keeps (5, 0); 50 steps gives 5 - 0.5 = 4.5.
  EXPECT_EQ(staleVelocity({5, 0}, 49, 50, false, 0.1), Vec2(5, 0));
  EXPECT_DOUBLE_EQ(staleVelocity({5, 0}, 50, 50, false, 0.1).x, 4.5);
  EXPECT_EQ(staleVelocity({5, 0}, 500, 50, true, 0.1), Vec2(5, 0));  // informed agents know the reference
  EXPECT_EQ(staleVelocity({5, 0}, 500, 0, false, 0.1), Vec2(5, 0));  // 0: off
}

// ---- sensing ----

TEST(Sensing, FieldOfView) {
  EXPECT_TRUE(inFieldOfView({1, 0}, 0.0, 90.0));
  EXPECT_TRUE(inFieldOfView({1, 0.99}, 0.0, 90.0));   // 44.7 degrees
  EXPECT_FALSE(inFieldOfView({1, 1.01}, 0.0, 90.0));  // 45.3 degrees
  EXPECT_FALSE(inFieldOfView({-1, 0}, 0.0, 359.0));
  EXPECT_TRUE(inFieldOfView({-1, 0}, 0.0, 360.0));
  EXPECT_TRUE(inFieldOfView({-1, 0.1}, 3.1, 20.0));  // across the +-pi seam
}

// A controller that records what agent 0 of each call sees (a local snapshot per agent) and
// commands nothing, so the swarm stays where it was placed.
class Recorder final : public formation::Controller {
 public:
  std::string_view name() const override { return "recorder"; }
  void computeCommands(const formation::SwarmView& view, std::size_t begin, std::size_t end,
                       std::span<Vec2> out) const override {
    std::lock_guard<std::mutex> lock(mu);
    for (std::size_t i = begin; i < end; ++i) {
      out[i] = Vec2{};
      seen.push_back(view.position[i]);
      neighbours.push_back(view.sensed->of(i).size());
      if (view.sensed->of(i).size() > 0) {
        first_offset.push_back(view.position[view.sensed->of(i)[0]] - view.position[i]);
        first_velocity.push_back(view.velocity[view.sensed->of(i)[0]]);
      }
    }
  }
  mutable std::mutex mu;
  mutable std::vector<Vec2> seen, first_offset, first_velocity;
  mutable std::vector<std::size_t> neighbours;
};

TEST_F(UncertaintyTest, ControllerSeesNoisyOwnPositionAndNeighbourOffsets) {
  Scenario s = load({"sensing.position_noise=0.05", "sensing.neighbour_noise=0.1", "sensing.detection_probability=0.7"});
  const collision::ObstacleWorld world;
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  // Agents 0 and 1, 1 m apart, fixed (the recorder commands zero velocity).
  const std::vector<Vec2> pos{{5, 5}, {6, 5}};
  auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(20, 20, 2, 2, 18, 18), 30, 2, 1.5);
  auto rec = std::make_shared<Recorder>();
  SwarmOptions o = swarmOptions(s);
  o.informed = {1, 1};
  Simulation sim(agents, pos, world, {{5, 5}, {6, 6}}, layers, rec, o);
  const int steps = 4000;
  for (int k = 0; k < steps; ++k) sim.advance();
  // Calls alternate agent 0, agent 1 (one local snapshot each, serial pool).
  double ex = 0, exx = 0, ox = 0, oxx = 0;
  std::size_t detected = 0;
  for (int k = 0; k < steps; ++k) {
    const double e = rec->seen[2 * k].x - 5.0;
    ex += e, exx += e * e;
    detected += rec->neighbours[2 * k];
  }
  std::size_t m = 0;
  for (const Vec2& off : rec->first_offset) {
    const double e = std::abs(off.x) - 1.0;  // the true offset of the other agent is +-1 m along x
    ox += e, oxx += e * e, ++m;
  }
  const double me = ex / steps;
  EXPECT_NEAR(me, 0.0, 0.005);                            // se 0.05 / sqrt(4000) = 0.0008
  EXPECT_NEAR(std::sqrt(exx / steps - me * me), 0.05, 0.004);
  const double mo = ox / static_cast<double>(m);
  EXPECT_NEAR(mo, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(oxx / static_cast<double>(m) - mo * mo), 0.1, 0.006);  // the neighbour noise only
  EXPECT_NEAR(static_cast<double>(detected) / steps, 0.7, 0.03);  // se sqrt(0.21 / 4000) = 0.007
  // The truth did not move.
  EXPECT_EQ(sim.positions()[0], Vec2(5, 5));
}

// Records, per call, the obstacle shift the controller is handed (where the agent measures the
// obstacles from, relative to where it believes it is) and the believed own position.
class ShiftRecorder final : public formation::Controller {
 public:
  std::string_view name() const override { return "shift_recorder"; }
  void computeCommands(const formation::SwarmView& view, std::size_t begin, std::size_t end,
                       std::span<Vec2> out) const override {
    std::lock_guard<std::mutex> lock(mu);
    for (std::size_t i = begin; i < end; ++i) {
      out[i] = Vec2{};
      shift.push_back(view.obstacle_shift.empty() ? Vec2{} : view.obstacle_shift[i]);
      own.push_back(view.position[i]);
    }
  }
  mutable std::mutex mu;
  mutable std::vector<Vec2> shift, own;
};

TEST_F(UncertaintyTest, ObstaclesAreSensedFromTheTruePositionWithTheirOwnNoise) {
  // One agent at (5, 5), fixed. Obstacle noise 0.08 m alone: the shift (own noise 0, so p - own = 0)
  // is the obstacle error itself, mean 0 and sd 0.08 per axis (4000 draws: se 0.0013 of the mean,
  // 0.0009 of the sd). Position noise 0.05 alone: the believed position is off, and the shift
  // undoes it exactly (believed + shift = the true (5, 5)), so obstacles are not mislocated by it.
  const collision::ObstacleWorld world;
  for (const auto& [keys, obstacle_sd] :
       {std::pair{std::vector<std::string>{"sensing.obstacle_noise=0.08"}, 0.08},
        {std::vector<std::string>{"sensing.position_noise=0.05"}, 0.0}}) {
    SCOPED_TRACE(keys[0]);
    Scenario s = load(keys);
    formation::AgentParams agents = s.agents;
    agents.dt = s.dt;
    auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(20, 20, 2, 2, 18, 18), 30, 2, 1.5);
    auto rec = std::make_shared<ShiftRecorder>();
    SwarmOptions o = swarmOptions(s);
    o.informed = {1};
    Simulation sim(agents, {{5, 5}}, world, {{5, 5}, {6, 6}}, layers, rec, o);
    const int steps = 4000;
    for (int k = 0; k < steps; ++k) sim.advance();
    ASSERT_EQ(rec->shift.size(), static_cast<std::size_t>(steps));
    double mx = 0, my = 0, sxx = 0, worst = 0;
    for (int k = 0; k < steps; ++k) {
      const Vec2 e = rec->own[k] + rec->shift[k] - Vec2{5, 5};  // where the agent puts the obstacles' frame
      mx += e.x, my += e.y, sxx += e.x * e.x;
      worst = std::max(worst, e.norm());
    }
    mx /= steps, my /= steps;
    EXPECT_NEAR(mx, 0.0, 0.006);
    EXPECT_NEAR(my, 0.0, 0.006);
    EXPECT_NEAR(std::sqrt(sxx / steps - mx * mx), obstacle_sd, 0.005);
    if (obstacle_sd == 0.0) {
      EXPECT_LT(worst, 1e-12);
    }
  }
}

// ---- faults ----

TEST(Sensing, TheViewFollowsTheMotionAndSweepsWhileStill) {
  EXPECT_DOUBLE_EQ(viewHeading(2.0, {0, 1}, 0.01, 90.0), std::atan2(1.0, 0.0));  // moving: along v
  EXPECT_DOUBLE_EQ(viewHeading(2.0, {0.1, 0}, 0.01, 90.0), 0.0);                 // exactly kScanBelowSpeed
  // Still (0.05 m/s < 0.1): 90 deg/s for 0.01 s turns it by 0.9 deg = pi / 200 rad.
  EXPECT_NEAR(viewHeading(0.5, {0.05, 0}, 0.01, 90.0), 0.5 + std::numbers::pi / 200.0, 1e-15);
  // Across +pi it wraps to the negative side.
  EXPECT_NEAR(viewHeading(std::numbers::pi - 0.001, {}, 0.01, 90.0), -std::numbers::pi + std::numbers::pi / 200.0 - 0.001, 1e-12);
  EXPECT_DOUBLE_EQ(viewHeading(1.25, {}, 0.01, 0.0), 1.25);  // rate 0: it holds
}

TEST_F(UncertaintyTest, AStillAgentsViewSweepsOntoANeighbourBehindIt) {
  // Issue 29: agent 1 stands 1 m behind agent 0 (at angle pi from the shape heading 0), both still.
  // With fov 90 deg the view used to point along the heading forever and never see it; sweeping at
  // 90 deg/s for 40 s (10 turns) it sees it while the heading is within 45 deg of pi: 1/4 of the time.
  Scenario s = load({"sensing.fov_deg=90"});
  const collision::ObstacleWorld world;
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(20, 20, 2, 2, 18, 18), 30, 2, 1.5);
  auto rec = std::make_shared<Recorder>();
  SwarmOptions o = swarmOptions(s);
  o.informed = {1, 1};
  o.heading = 0.0;
  Simulation sim(agents, {{6, 5}, {5, 5}}, world, {{5, 5}, {6, 6}}, layers, rec, o);
  const int steps = 4000;
  for (int k = 0; k < steps; ++k) sim.advance();
  std::size_t seen = 0;
  for (int k = 0; k < steps; ++k) seen += rec->neighbours[2 * k];
  EXPECT_NEAR(static_cast<double>(seen) / steps, 0.25, 0.01);
}

TEST_F(UncertaintyTest, NeighbourVelocitiesCarryTheVelocityNoise) {
  // Issue 29: the agents stand still (true velocity 0); the measured neighbour velocity has mean 0 and
  // sd 0.2 per axis (8000 samples: se of the sd ~0.0016).
  Scenario s = load({"sensing.velocity_noise=0.2"});
  const collision::ObstacleWorld world;
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(20, 20, 2, 2, 18, 18), 30, 2, 1.5);
  auto rec = std::make_shared<Recorder>();
  SwarmOptions o = swarmOptions(s);
  o.informed = {1, 1};
  Simulation sim(agents, {{5, 5}, {6, 5}}, world, {{5, 5}, {6, 6}}, layers, rec, o);
  for (int k = 0; k < 4000; ++k) sim.advance();
  ASSERT_EQ(rec->first_velocity.size(), 8000u);
  double sx = 0, sxx = 0, sy = 0;
  for (const Vec2& v : rec->first_velocity) sx += v.x, sxx += v.x * v.x, sy += v.y;
  const double n = 8000.0, mx = sx / n;
  EXPECT_NEAR(mx, 0.0, 0.01);
  EXPECT_NEAR(sy / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sxx / n - mx * mx), 0.2, 0.008);
  // Off, the velocities are exact.
  auto rec0 = std::make_shared<Recorder>();
  SwarmOptions o0 = swarmOptions(load({"sensing.neighbour_noise=0.1"}));
  o0.informed = {1, 1};
  Simulation exact(agents, {{5, 5}, {6, 5}}, world, {{5, 5}, {6, 6}}, layers, rec0, o0);
  for (int k = 0; k < 10; ++k) exact.advance();
  for (const Vec2& v : rec0->first_velocity) EXPECT_EQ(v, (Vec2{0, 0}));
}

TEST(Faults, PlannedFaultsFromEventsAndFraction) {
  FaultSpec f;
  f.events = {{4, 2.0, FaultKind::kVanish}, {1, 1.0, FaultKind::kStop}};
  f.fraction = 0.3;  // ceil(10 * 0.3) = 3 more agents at 8 s
  f.fraction_at_s = 8.0;
  const std::vector<FaultEvent> p = plannedFaults(f, 10, 1);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].agent, 1u);
  EXPECT_EQ(p[1].agent, 4u);
  EXPECT_EQ(p[1].kind, FaultKind::kVanish);
  for (std::size_t k = 2; k < 5; ++k) {
    EXPECT_EQ(p[k].at_s, 8.0);
    EXPECT_NE(p[k].agent, 1u);
    EXPECT_NE(p[k].agent, 4u);
  }
  EXPECT_EQ(plannedFaults(f, 10, 1).size(), 5u);
  EXPECT_EQ(plannedFaults(f, 10, 1)[2].agent, p[2].agent);  // seeded
}

TEST(Faults, EveryAgentFailsAtMostOnceAtItsEarliestEvent) {
  // Agent 3 listed twice (stop at 5 s, vanish at 1 s): one entry, the earliest (vanish at 1 s).
  // fraction 1 of 6 agents at 2 s: ceil(6 * 1) = 6 wanted, but agent 3 is taken, so the other five
  // (each once) fail at 2 s: six entries in all, one per agent, sorted by time then agent.
  FaultSpec f;
  f.events = {{3, 5.0, FaultKind::kStop}, {3, 1.0, FaultKind::kVanish}};
  f.fraction = 1.0;
  f.fraction_at_s = 2.0;
  const std::vector<FaultEvent> p = plannedFaults(f, 6, 7);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].agent, 3u);
  EXPECT_EQ(p[0].at_s, 1.0);
  EXPECT_EQ(p[0].kind, FaultKind::kVanish);
  for (std::size_t k = 1; k < 6; ++k) {
    EXPECT_EQ(p[k].at_s, 2.0);
    EXPECT_EQ(p[k].agent, k < 4 ? k - 1 : k);  // 0, 1, 2, 4, 5
  }
  // fraction 0.25 of 10: ceil(2.5) = 3 agents, not 2 (floor) or 2.5 rounded to even.
  FaultSpec q;
  q.fraction = 0.25;
  EXPECT_EQ(plannedFaults(q, 10, 7).size(), 3u);
  // fraction 0.3 of 10 is 3 exactly (not 4: 10 * 0.3 = 3.0000000000000004 in doubles).
  q.fraction = 0.3;
  EXPECT_EQ(plannedFaults(q, 10, 7).size(), 3u);
}

TEST_F(UncertaintyTest, AFailedAgentStopsAndStaysSensed) {
  Scenario s = load({"faults.events=[{agent: 2, at: 0.3, kind: stop}, {agent: 5, at: 0.3, kind: vanish}, "
                     "{agent: 7, at: 0.3, kind: drift}]"});
  const collision::ObstacleWorld world = worldOf(s);
  Simulation sim(s, world, {{8, 8}, {20, 20}});
  for (int k = 0; k < 30; ++k) sim.advance();  // t = 0.3: the faults apply in the next step
  sim.advance();
  const Vec2 p2 = sim.positions()[2], p5 = sim.positions()[5];
  for (int k = 0; k < 40; ++k) sim.advance();
  EXPECT_EQ(sim.positions()[2], p2);  // stopped
  EXPECT_EQ(sim.velocities()[2], Vec2{});
  EXPECT_EQ(sim.positions()[5], p5);
  EXPECT_EQ(sim.health()[2], FaultKind::kStop);
  EXPECT_EQ(sim.health()[5], FaultKind::kVanish);
  EXPECT_EQ(sim.health()[7], FaultKind::kDrift);
  EXPECT_NEAR(sim.velocities()[7].norm(), 0.5, 1e-12);  // drift_speed default
  EXPECT_EQ(sim.healthyCount(), 9u);
  // Nobody senses the vanished agent; the stopped one is still a body to avoid.
  bool sees5 = false, sees2 = false;
  for (std::size_t i = 0; i < sim.size(); ++i)
    for (std::uint32_t j : sim.neighbours().of(i)) sees5 = sees5 || j == 5, sees2 = sees2 || j == 2;
  EXPECT_FALSE(sees5);
  EXPECT_TRUE(sees2);
  ASSERT_EQ(sim.faultsSoFar().size(), 3u);
  EXPECT_NEAR(sim.faultsSoFar()[0].at_s, 0.3, 1e-9);
}

TEST_F(UncertaintyTest, LosingTheLastInformedAgentIsDefined) {
  // ceil(12 * 0.05) = 1 informed agent; it fails at 0.2 s: nobody pulls toward the reference after.
  Scenario s = load({"swarm.informed_fraction=0.05"});
  const SwarmOptions o = swarmOptions(s);
  std::size_t informed = 0;
  for (std::size_t i = 0; i < o.informed.size(); ++i)
    if (o.informed[i]) informed = i;
  s = load({"swarm.informed_fraction=0.05",
            "faults.events=[{agent: " + std::to_string(informed) + ", at: 0.2}]"});
  const collision::ObstacleWorld world = worldOf(s);
  Simulation sim(s, world, {{8, 8}, {20, 20}});
  for (int k = 0; k < 50; ++k) sim.advance();
  ASSERT_TRUE(sim.informedLostAt().has_value());
  EXPECT_NEAR(*sim.informedLostAt(), 0.2, 1e-9);
}

TEST_F(UncertaintyTest, FaultRateFailsAboutTheExpectedNumber) {
  // rate 0.5 / s over 1 s: each agent survives with probability (1 - 0.005)^100 = 0.606, so about
  // 0.394 * 12 = 4.7 of 12 fail; a seeded run must lie well inside [1, 10].
  const Scenario s = load({"faults.rate=0.5"});
  const RunResult r = runScenario(s, RunOptions{});
  EXPECT_GE(r.faults.size(), 1u);
  EXPECT_LE(r.faults.size(), 10u);
  EXPECT_EQ(r.healthy_agents, 12u - r.faults.size());
}

TEST_F(UncertaintyTest, FaultRateFailsABinomialShareOfTheAgents) {
  // 400 agents standing 5 m apart (no neighbours; the recorder commands nothing), rate 0.5 / s for
  // 1 s at dt 0.01: each step a healthy agent fails with p = 0.5 x 0.01 = 0.005, so one survives the
  // 100 steps with (1 - 0.005)^100 = 0.6058 and 400 x 0.3942 = 157.7 fail (binomial sd
  // sqrt(400 x 0.3942 x 0.6058) = 9.8): within +-4 sd, [118, 197]. Each failed agent once, of the
  // configured kind, at a step time.
  Scenario s = load({"faults.rate=0.5", "faults.kind=drift"});
  formation::AgentParams agents = s.agents;
  agents.dt = s.dt;
  std::vector<Vec2> pos;
  for (int k = 0; k < 400; ++k) pos.push_back({5.0 * (k % 20), 5.0 * (k / 20)});
  const collision::ObstacleWorld world;
  auto layers = std::make_shared<const formation::ShapeLayers>(test::blockRaster(20, 20, 2, 2, 18, 18), 30, 2, 1.5);
  SwarmOptions o = swarmOptions(s);
  o.informed.assign(pos.size(), 1);
  Simulation sim(agents, pos, world, {{5, 5}, {6, 6}}, layers, std::make_shared<Recorder>(), o);
  for (int k = 0; k < 100; ++k) sim.advance();
  const std::vector<FaultEvent>& f = sim.faultsSoFar();
  EXPECT_GE(f.size(), 118u);
  EXPECT_LE(f.size(), 197u);
  EXPECT_EQ(sim.healthyCount(), 400u - f.size());
  std::vector<int> times(400, 0);
  for (const FaultEvent& e : f) {
    ++times[e.agent];
    EXPECT_EQ(e.kind, FaultKind::kDrift);
    EXPECT_NEAR(e.at_s / 0.01, std::round(e.at_s / 0.01), 1e-6);
    EXPECT_LE(e.at_s, 1.0 + 1e-9);
  }
  for (int c : times) EXPECT_LE(c, 1);
  // Drifting agents move at drift_speed (0.5 m/s) in directions drawn uniformly: the mean of ~158
  // unit vectors has a norm near 1 / sqrt(158) = 0.08 (one direction for all would give 1).
  Vec2 mean;
  for (const FaultEvent& e : f) {
    EXPECT_NEAR(sim.velocities()[e.agent].norm(), 0.5, 1e-12);
    mean += sim.velocities()[e.agent] / 0.5;
  }
  EXPECT_LT((mean / static_cast<double>(f.size())).norm(), 0.35);
}

// ---- determinism and "off == today's run" ----

TEST_F(UncertaintyTest, EveryModelOffGivesThePerfectRun) {
  const RunResult a = runScenario(load(), RunOptions{});
  const RunResult b = runScenario(load({"sensing.position_noise=0", "communication.loss=0", "actuation.velocity_noise=0",
                                        "faults.fraction=0", "communication.r_comm=2.5"}),
                                  RunOptions{});
  EXPECT_FALSE(b.uncertain);
  EXPECT_EQ(a.record_pos, b.record_pos);
  EXPECT_EQ(a.record_vel, b.record_vel);
}

TEST_F(UncertaintyTest, PerfectChannelPathEqualsThePerfectRun) {
  // A fault far after the end switches the uncertain step on without changing anything: it must
  // reproduce the perfect run bit for bit (channel with no loss / delay == the graph exchange).
  const RunResult a = runScenario(load(), RunOptions{});
  const RunResult b = runScenario(load({"faults.events=[{agent: 0, at: 100}]"}), RunOptions{});
  EXPECT_TRUE(b.uncertain);
  EXPECT_EQ(a.record_pos, b.record_pos);
}

TEST_F(UncertaintyTest, ModelsOnAreDeterministicForAnyThreadCount) {
  const std::vector<std::string> on{"sensing.position_noise=0.05", "sensing.neighbour_noise=0.1",
                                    "sensing.detection_probability=0.9", "sensing.fov_deg=270",
                                    "sensing.obstacle_noise=0.05",
                                    "communication.loss=0.1", "communication.delay_steps=2",
                                    "communication.r_comm=3", "actuation.velocity_noise=0.1",
                                    "actuation.speed_spread=0.1", "actuation.response_time=0.05",
                                    "faults.fraction=0.2", "faults.at=0.5", "faults.kind=drift"};
  const Scenario s = load(on);
  RunOptions one, three;
  three.threads = 3;
  const RunResult a = runScenario(s, one), b = runScenario(s, three), c = runScenario(s, one);
  EXPECT_EQ(a.record_pos, b.record_pos);
  EXPECT_EQ(a.record_pos, c.record_pos);
  const RunResult perfect = runScenario(load(), one);
  EXPECT_NE(a.record_pos, perfect.record_pos);
  EXPECT_EQ(a.healthy_agents, 12u - 3u);  // ceil(12 * 0.2) = 3 drift
  EXPECT_GT(a.max_estimate_spread_m, 0.0);
  EXPECT_FALSE(a.uncertainty.empty());
}

TEST_F(UncertaintyTest, ChannelLossDelaysConsensus) {
  // With every packet lost, uninformed agents never hear anything: their estimates only dead-reckon,
  // so the spread is at least as large as with the perfect channel.
  const RunResult perfect = runScenario(load({"faults.events=[{agent: 0, at: 100}]"}), RunOptions{});
  const RunResult lost = runScenario(load({"communication.loss=1"}), RunOptions{});
  EXPECT_GT(lost.max_estimate_spread_m, perfect.max_estimate_spread_m);
}

// ---- scenario keys: one-line errors naming the key ----

TEST_F(UncertaintyTest, InvalidValuesAreOneLineErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sensing.position_noise=-0.1", "sensing.position_noise"},
      {"sensing.neighbour_noise=-1", "sensing.neighbour_noise"},
      {"sensing.detection_probability=1.5", "sensing.detection_probability"},
      {"sensing.fov_deg=400", "sensing.fov_deg"},
      {"sensing.fov_deg=0", "sensing.fov_deg"},
      {"communication.loss=-0.1", "communication.loss"},
      {"communication.delay_steps=-2", "communication.delay_steps"},
      {"communication.period_steps=0", "communication.period_steps"},
      {"communication.r_comm=0", "communication.r_comm"},
      {"actuation.velocity_noise=-1", "actuation.velocity_noise"},
      {"actuation.speed_spread=1", "actuation.speed_spread"},
      {"faults.fraction=2", "faults.fraction"},
      {"faults.kind=explode", "faults.kind"},
      {"faults.events=[{agent: 12, at: 1}]", "faults.events[0].agent"},
      {"faults.events=[{agent: 1, at: -1}]", "faults.events[0].at"},
      {"faults.events=[{agent: 1, when: 1}]", "faults.events[0].when"},
      {"sensing.nois=1", "sensing.nois"},
  };
  for (const auto& [kv, key] : cases) {
    SCOPED_TRACE(kv);
    const std::string e = error({kv});
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST_F(UncertaintyTest, KeysAreRead) {
  const Scenario s = load({"sensing.fov_deg=180", "communication.delay_steps=2", "communication.period_steps=3",
                           "actuation.response_time=0.1", "faults.events=[{agent: 3, at: 8, kind: drift}]"});
  EXPECT_EQ(s.uncertainty.sensing.fov_deg, 180.0);
  EXPECT_EQ(s.uncertainty.comm.delay_steps, 2);
  EXPECT_EQ(s.uncertainty.comm.period_steps, 3);
  EXPECT_EQ(s.uncertainty.actuation.response_time, 0.1);
  ASSERT_EQ(s.uncertainty.faults.events.size(), 1u);
  EXPECT_EQ(s.uncertainty.faults.events[0].agent, 3u);
  EXPECT_EQ(s.uncertainty.faults.events[0].kind, FaultKind::kDrift);
  EXPECT_TRUE(s.uncertainty.on());
  EXPECT_FALSE(load().uncertainty.on());
}

}  // namespace
}  // namespace swarmform::sim
