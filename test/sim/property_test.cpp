// Properties that must hold in every run (issue 7, item 3), over a few hundred random scenarios:
// random bounds, obstacle sets (point, circle, box, polygon), shapes (image and polygon), swarm sizes
// 1..60, controllers, dt, seeds. Checked every step of every run, independently of the simulator's
// own bookkeeping (brute-force pair and obstacle checks):
//   - no NaN/inf in any position, velocity or estimate;
//   - every speed <= v_max (+1e-9), and every step moves an agent at most v_max * dt;
//   - no two bodies overlap and no body overlaps an obstacle (see kOverlapTolerance below);
//   - coverage, entering and polarisation in [0, 1], uniformity >= 0 and finite;
//   - the planner's path starts at start, ends at goal, and every segment is collision-free at the
//     clearance it was asked for (exact swept-disc test);
//   - the same seed gives bit-identical recorded trajectories and metrics.
// Under the sanitizer build (SWARMFORM_SANITIZER_BUILD=1) fewer cases run (same generator).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "collision/world.h"
#include "formation/shape_raster.h"
#include "planners/registry.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

using core::Vec2;

bool sanitizerBuild() {
  const char* v = std::getenv("SWARMFORM_SANITIZER_BUILD");
  return v && std::string(v) == "1";
}

// Bodies may touch; an overlap deeper than this counts. The avoidance keeps agents apart with a margin
// much larger than this; the tolerance only absorbs rounding of the integration step.
constexpr double kOverlapTolerance = 1e-9;

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
double norm(Vec2 v) { return std::hypot(v.x, v.y); }

struct Case {
  std::string yaml;
  std::string label;
};

// Scenario generator. Obstacles stay out of discs around the start and the goal that are large enough
// for the placement and the formation; random placements that still do not fit are skipped (counted).
class Generator {
 public:
  explicit Generator(const std::filesystem::path& dir) : dir_(dir) {
    formation::writePgm(test::blockRaster(12, 12, 2, 2, 10, 10), (dir_ / "square.pgm").string());
    // A "plus" shape: two crossing bars.
    formation::ShapeRaster plus = test::blockRaster(15, 15, 6, 1, 9, 14);
    for (int y = 6; y < 9; ++y)
      for (int x = 1; x < 14; ++x) plus.black[static_cast<std::size_t>(y) * 15 + x] = 1;
    formation::writePgm(plus, (dir_ / "plus.pgm").string());
    formation::writePgm(test::blockRaster(1, 1, 0, 0, 1, 1), (dir_ / "dot.pgm").string());
  }

  Case make(std::uint64_t index) {
    std::mt19937_64 rng(0x5eed0000ULL + index);
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    const double w = uni(30.0, 60.0), h = uni(30.0, 60.0);
    const int n = index % 7 == 0 ? pick(1, 3) : pick(1, 60);
    const double body = uni(0.1, 0.3);
    const double r_avoid = uni(4.0 * body, 2.0);
    const double r_sense = r_avoid + uni(0.0, 2.0);
    const double v_max = uni(1.0, 5.0);
    const double dt = std::vector<double>{0.01, 0.02, 0.05}[pick(0, 2)];
    const double duration = uni(0.3, 3.0);
    const double keep = std::max(6.0, 1.5 * r_avoid * std::sqrt(static_cast<double>(n)));  // around start/goal
    Vec2 start{uni(0.2 * w, 0.35 * w), uni(0.2 * h, 0.35 * h)};
    Vec2 goal{uni(0.6 * w, 0.8 * w), uni(0.6 * h, 0.8 * h)};
    if (index % 11 == 0) goal = {start.x + uni(-1.0, 1.0), start.y + uni(-1.0, 1.0)};  // almost start = goal

    std::ostringstream y;
    y.precision(17);
    y << "name: prop" << index << "\nseed: " << (index * 7919 + 1) << "\n";
    y << "map: {bounds: [0, 0, " << w << ", " << h << "]}\n";
    y << "start: [" << start.x << ", " << start.y << "]\ngoal: [" << goal.x << ", " << goal.y << "]\n";
    const int obstacles = pick(0, 8);
    y << "obstacles:" << (obstacles == 0 ? " []" : "") << "\n";
    for (int k = 0; k < obstacles; ++k) {
      Vec2 c;
      for (int tries = 0; tries < 100; ++tries) {
        c = {uni(2.0, w - 2.0), uni(2.0, h - 2.0)};
        if (std::hypot(c.x - start.x, c.y - start.y) > keep + 3.0 &&
            std::hypot(c.x - goal.x, c.y - goal.y) > keep + 3.0)
          break;
        c = {-100.0, -100.0};
      }
      if (c.x < 0.0) continue;
      switch (pick(0, 3)) {
        case 0:
          y << "  - {type: point, position: [" << c.x << ", " << c.y << "]}\n";
          break;
        case 1:
          y << "  - {type: circle, center: [" << c.x << ", " << c.y << "], radius: " << uni(0.2, 2.0) << "}\n";
          break;
        case 2:
          y << "  - {type: box, center: [" << c.x << ", " << c.y << "], size: [" << uni(0.3, 3.0) << ", "
            << uni(0.3, 3.0) << "], angle: " << uni(-3.0, 3.0) << "}\n";
          break;
        default: {
          const double r = uni(0.5, 2.0);
          y << "  - {type: polygon, vertices: [[" << c.x - r << ", " << c.y - r << "], [" << c.x + r << ", " << c.y - r
            << "], [" << c.x << ", " << c.y << "], [" << c.x + r << ", " << c.y + r << "], [" << c.x - r << ", "
            << c.y + r << "]]}\n";  // a non-convex "arrow"
        }
      }
    }
    const std::string placement = std::vector<std::string>{"disc", "grid", "random_box"}[pick(0, 2)];
    y << "swarm:\n  n: " << n << "\n  placement: {type: " << placement;
    if (placement == "grid") y << ", spacing: " << uni(2.0 * body + 0.3, 2.0 * body + 1.5);
    y << "}\n  body_radius: " << body << "\n  r_avoid: " << r_avoid << "\n  r_sense: " << r_sense
      << "\n  v_max: " << v_max << "\n  informed_fraction: " << uni(0.1, 1.0) << "\n";
    y << "dt: " << dt << "\nduration: " << duration << "\nrecord_every: " << pick(1, 10) << "\n";
    switch (pick(0, 3)) {
      case 0:
        y << "shape: {file: square.pgm, K: " << pick(1, 30) << "}\n";
        break;
      case 1:
        y << "shape: {file: plus.pgm, K: " << pick(1, 30) << ", heading: " << uni(-3.0, 3.0) << "}\n";
        break;
      case 2:
        y << "shape: {file: dot.pgm, K: " << pick(1, 10) << "}\n";
        break;
      default:
        y << "shape: {polygon: [[[0, 0], [3, 0], [1.5, 2.6]]], resolution: " << uni(0.1, 0.5) << "}\n";
    }
    const bool paper = pick(0, 1) == 0;
    if (paper) {
      y << "controller: {name: paper, paper: {c1: 50.0, c2: 4.0, c3: 25.0, lambda: 0.4, exp_soft: 0.2, safety: 1.0, "
           "safety_gap: 0.02}}\n";
    } else {
      y << "controller: {name: shape_assembly}\n";
    }
    y << "reference: {speed: " << uni(0.5, 5.0) << "}\n";
    const bool straight = pick(0, 4) == 0;
    y << "planner:\n  id: p\n  clearance: " << uni(0.0, 1.5) << "\n  instances:\n    p: {type: "
      << (straight ? "straight" : "grid_astar, resolution: " + std::to_string(uni(0.3, 1.0))) << "}\n";
    return {y.str(), "case " + std::to_string(index) + " (n " + std::to_string(n) + ", " +
                         (paper ? "paper" : "shape_assembly") + ", " + placement + ")"};
  }

 private:
  std::filesystem::path dir_;
};

struct Checked {
  bool ran = false;
  std::size_t steps = 0;
};

// Plans and steps one scenario, checking every property at every step.
Checked checkRun(const Scenario& s, const std::string& label) {
  Checked out;
  collision::ObstacleWorld world;
  for (const collision::Obstacle& o : s.obstacles) world.add(o);
  planners::PlanningSpace space;
  space.world = &world;
  space.bounds = s.bounds;
  planners::PlanRequest req;
  req.start = s.start;
  req.goal = s.goal;
  req.clearance = s.planner.clearance >= 0.0 ? s.planner.clearance : s.agents.r_avoid;
  req.time_budget_s = 5.0;
  req.seed = s.seed;
  auto planner = planners::PlannerRegistry::instance().create(s.planner.type, s.planner.params, space);
  const planners::PlanResult plan = planner->plan(req);
  std::vector<Vec2> path{s.start};
  if (planners::solved(plan.status)) {
    EXPECT_GE(plan.path.size(), 1u) << label;
    if (plan.path.empty()) return out;
    EXPECT_EQ(plan.path.front().x, s.start.x) << label;
    EXPECT_EQ(plan.path.front().y, s.start.y) << label;
    if (plan.status == planners::PlanStatus::kExact) {
      EXPECT_NEAR(plan.path.back().x, s.goal.x, 1e-9) << label;
      EXPECT_NEAR(plan.path.back().y, s.goal.y, 1e-9) << label;
    }
    if (s.planner.type != "straight") {  // the straight baseline knows no obstacles, by definition
      for (std::size_t k = 0; k + 1 < plan.path.size(); ++k) {
        EXPECT_TRUE(world.segmentFree(plan.path[k], plan.path[k + 1], req.clearance * (1.0 - 1e-9) - 1e-12))
            << label << ": path segment " << k << " comes closer than the clearance " << req.clearance;
      }
    }
    EXPECT_NEAR(plan.length, planners::pathLength(plan.path), 1e-9 * std::max(1.0, plan.length)) << label;
    path = plan.path;
  }

  Simulation sim(s, world, path);
  const std::size_t n = sim.size();
  EXPECT_EQ(n, s.n) << label;
  const double r2 = 2.0 * s.agents.body_radius;
  std::vector<Vec2> prev = sim.positions();
  auto checkState = [&](std::size_t k) {
    const std::vector<Vec2>& p = sim.positions();
    const std::vector<Vec2>& v = sim.velocities();
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(finite(p[i]) && finite(v[i]) && finite(sim.estimates()[i]))
          << label << ": non-finite state of agent " << i << " at step " << k;
      ASSERT_LE(norm(v[i]), s.agents.v_max + 1e-9) << label << ": agent " << i << " too fast at step " << k;
      ASSERT_LE(norm(p[i] - prev[i]), s.agents.v_max * s.dt * (1.0 + 1e-12) + 1e-12)
          << label << ": agent " << i << " jumped at step " << k;
      for (std::size_t j = i + 1; j < n; ++j) {
        ASSERT_GE(norm(p[i] - p[j]), r2 - kOverlapTolerance)
            << label << ": bodies " << i << " and " << j << " overlap at step " << k << " (distance "
            << norm(p[i] - p[j]) << ")";
      }
      if (!world.empty()) {
        ASSERT_GE(world.nearest(p[i]).distance, s.agents.body_radius - kOverlapTolerance)
            << label << ": agent " << i << " overlaps an obstacle at step " << k;
      }
    }
    const StateMetrics m = sim.evaluate();
    for (double x : {m.coverage, m.entering, m.polarisation}) {
      ASSERT_TRUE(x >= 0.0 && x <= 1.0) << label << ": metric " << x << " outside [0, 1] at step " << k;
    }
    ASSERT_TRUE(std::isfinite(m.uniformity) && m.uniformity >= 0.0) << label << ": uniformity " << m.uniformity;
    prev = p;
  };
  checkState(0);
  if (::testing::Test::HasFatalFailure()) return out;
  const std::size_t steps = planners::solved(plan.status) ? s.steps() : 0;
  for (std::size_t k = 1; k <= steps; ++k) {
    sim.advance();
    checkState(k);
    if (::testing::Test::HasFatalFailure()) return out;
  }
  out.ran = true;
  out.steps = steps;
  return out;
}

TEST(PropertyTest, RandomScenariosKeepEveryInvariant) {
  const std::filesystem::path dir = test::tempDir("property");
  Generator gen(dir);
  const std::uint64_t cases = sanitizerBuild() ? 60 : 300;
  std::size_t ran = 0, refused = 0, steps = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    const Case k = gen.make(c);
    Scenario s;
    try {
      s = loadScenarioFromString(k.yaml, k.label, dir.string());
    } catch (const core::InputError& e) {
      // Only an over-full random placement may be refused; anything else is a generator bug.
      ADD_FAILURE() << k.label << " refused: " << e.what() << "\n" << k.yaml;
      continue;
    }
    Checked r;
    try {
      r = checkRun(s, k.label);
    } catch (const core::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("placement"), std::string::npos) << k.label << ": " << what;
      ++refused;
      continue;
    }
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "scenario of the first failure:\n" << k.yaml;
      return;
    }
    ran += r.ran;
    steps += r.steps;
  }
  // Most cases must actually run (the generator leaves room), or the test checks nothing.
  EXPECT_GE(ran, cases * 9 / 10) << "refused " << refused;
  EXPECT_GT(steps, cases * 20);
  std::printf("property: %zu of %llu scenarios ran (%zu refused placements), %zu steps checked\n", ran,
              static_cast<unsigned long long>(cases), refused, steps);
}

TEST(PropertyTest, SameSeedSameBytes) {
  const std::filesystem::path dir = test::tempDir("property_det");
  Generator gen(dir);
  const std::uint64_t cases = sanitizerBuild() ? 4 : 12;
  for (std::uint64_t c = 0; c < cases; ++c) {
    const Case k = gen.make(1000 + c);
    const Scenario s = loadScenarioFromString(k.yaml, k.label, dir.string());
    RunResult a, b;
    try {
      a = runScenario(s);
      b = runScenario(s);
    } catch (const core::InputError&) {
      continue;  // an over-full placement, refused the same way twice
    }
    ASSERT_EQ(a.record_pos.size(), b.record_pos.size()) << k.label;
    ASSERT_EQ(a.metrics.size(), b.metrics.size()) << k.label;
    EXPECT_EQ(0, std::memcmp(a.record_pos.data(), b.record_pos.data(), a.record_pos.size() * sizeof(Vec2))) << k.label;
    EXPECT_EQ(0, std::memcmp(a.record_vel.data(), b.record_vel.data(), a.record_vel.size() * sizeof(Vec2))) << k.label;
    EXPECT_EQ(0, std::memcmp(a.metrics.data(), b.metrics.data(), a.metrics.size() * sizeof(MetricsRow))) << k.label;
    EXPECT_EQ(a.plan.path.size(), b.plan.path.size()) << k.label;
    EXPECT_EQ(a.summary.collisions, b.summary.collisions) << k.label;
  }
}

}  // namespace
}  // namespace swarmform::sim
