// Adding a controller, an obstacle geometry or a planner type is one registration: a test-only type
// of each, registered below with one line, is selected by name through the scenario loader (and the
// simulation) exactly like the built-in ones, and its parameters are validated from its declaration.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "collision/geometry_registry.h"
#include "collision/world.h"
#include "core/error.h"
#include "formation/controller.h"
#include "planners/registry.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

using core::ParamKind;
using core::ParamSpec;
using core::Vec2;

// --- a controller: every agent moves at `speed` along +x ---------------------------------------

class DriftController final : public formation::Controller {
 public:
  explicit DriftController(double speed) : speed_(speed) {}
  std::string_view name() const override { return "test_drift"; }
  void computeCommands(const formation::SwarmView&, std::size_t begin, std::size_t end,
                       std::span<Vec2> out) const override {
    for (std::size_t i = begin; i < end; ++i) out[i] = {speed_, 0.0};
  }

 private:
  double speed_;
};

void registerDriftController(formation::ControllerRegistry& registry) {
  formation::ControllerType t;
  t.name = "test_drift";
  t.description = "test only: every agent drifts along +x";
  t.params = {ParamSpec{"speed", ParamKind::kReal, "1", 0.0, 2.0, {}, "drift speed", "m/s"}};
  t.factory = [](const formation::Gains& g, const formation::ShapeLayers&, const formation::AgentParams&) {
    return std::unique_ptr<formation::Controller>(new DriftController(g.at("speed")));
  };
  t.placement = "travel";
  registry.add(std::move(t));
}

// --- a geometry: an axis-aligned square {center: [x, y], side: m} --------------------------------

void registerSquareGeometry(collision::GeometryRegistry& registry) {
  registry.add({"test_square",
                "test only: an axis-aligned square",
                {ParamSpec{"center", ParamKind::kPoint, "", 0, 0, {}, "centre", "m"},
                 ParamSpec{"side", ParamKind::kReal, "1", 0, 1e9, {}, "side length", "m", true}},
                [](const collision::EntryReader& entry, std::vector<collision::Obstacle>& out) {
                  const Vec2 c = entry.point("center");
                  const double h = 0.5 * entry.number("side", 1.0);
                  if (!(h > 0.0)) entry.fail("side", "side must be > 0", "a length > 0");
                  collision::Obstacle ob;
                  ob.convex_pieces.push_back({{c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}}});
                  ob.outline.push_back(ob.convex_pieces.back().vertices);
                  out.push_back(std::move(ob));
                }});
}

// --- a planner type: the straight segment, with one integer knob ---------------------------------

void registerLinePlanner(planners::PlannerRegistry& registry) {
  planners::PlannerType t;
  t.type = "test_line";
  t.description = "test only: the straight segment";
  t.params = {ParamSpec{"knob", ParamKind::kInt, "2", 1, 5, {}, "does nothing", ""}};
  t.factory = [](const planners::PlanningSpace& space, const planners::Params& p) {
    return planners::PlannerRegistry::instance().create("straight", {}, space);
  };
  registry.add(std::move(t));
}

void registerTestTypes() {
  static const bool done = [] {
    registerDriftController(formation::ControllerRegistry::instance());
    registerSquareGeometry(collision::GeometryRegistry::instance());
    registerLinePlanner(planners::PlannerRegistry::instance());
    return true;
  }();
  (void)done;
}

class ExtensionPoints : public ::testing::Test {
 protected:
  void SetUp() override {
    registerTestTypes();
    dir = test::tempDir("extension_points");
    base = test::minimalScenario(dir);
  }
  Scenario load(const std::string& text) { return loadScenarioFromString(text, "ext.yaml", dir.string(), {}); }
  std::string error(const std::string& text) {
    try {
      load(text);
    } catch (const core::InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      return msg;
    }
    ADD_FAILURE() << "no error";
    return "";
  }
  std::filesystem::path dir;
  std::string base;
};

TEST_F(ExtensionPoints, ControllerIsSelectedByNameAndItsGainsValidated) {
  const Scenario s = load(base + "controller: {name: test_drift, test_drift: {speed: 0.5}}\n");
  EXPECT_EQ(s.controller, "test_drift");
  EXPECT_DOUBLE_EQ(s.gains.at("speed"), 0.5);
  EXPECT_EQ(resolvedPlacement(s), "travel");  // shape.placement auto asks the controller

  collision::ObstacleWorld world;
  for (const collision::Obstacle& o : s.obstacles) world.add(o);
  Simulation sim(s, world, {{8, 8}, {20, 20}}, 1);
  EXPECT_EQ(sim.placementMode(), "travel");
  const std::vector<Vec2> before = sim.positions();
  for (int k = 0; k < 10; ++k) sim.advance();
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_NEAR(sim.positions()[i].x - before[i].x, 10 * s.dt * 0.5, 1e-9) << i;
    EXPECT_NEAR(sim.positions()[i].y, before[i].y, 1e-12) << i;
  }

  const std::string range = error(base + "controller: {name: test_drift, gains: {speed: 3}}\n");
  EXPECT_NE(range.find("ext.yaml:"), std::string::npos) << range;
  // The range is checked on the gain's own key (issue 31: so a --set is blamed, not a file line).
  EXPECT_NE(range.find("controller.gains.speed = 3 is out of range [0, 2] for controller 'test_drift'"), std::string::npos)
      << range;
  const std::string unknown = error(base + "controller: {name: test_drift, gains: {sped: 1}}\n");
  EXPECT_NE(unknown.find("unknown key 'controller.gains.sped'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("speed"), std::string::npos) << unknown;
  const std::string name = error(base + "controller: {name: nope}\n");
  EXPECT_NE(name.find("unknown controller 'nope'"), std::string::npos) << name;
  EXPECT_NE(name.find("paper, shape_assembly, test_drift"), std::string::npos) << name;
}

TEST_F(ExtensionPoints, GeometryIsSelectedByTypeAndItsKeysValidated) {
  std::string text = base;
  const std::string point = "  - {type: point, position: [15, 12]}\n";
  text.replace(text.find(point), point.size(), "  - {type: test_square, name: sq, center: [15, 12], side: 2}\n");
  const Scenario s = load(text);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].type, "test_square");
  EXPECT_EQ(s.obstacles[0].name, "sq");  // its name: labels it (errors, figures), as for every type
  ASSERT_EQ(s.obstacles[0].convex_pieces.size(), 1u);
  EXPECT_EQ(s.obstacles[0].convex_pieces[0].vertices[0], (Vec2{14, 11}));

  std::string typo = text;
  typo.replace(typo.find("side: 2"), 7, "sid: 2");
  // Errors name the entry's name: (issue 31).
  EXPECT_NE(error(typo).find("ext.yaml:5: obstacles[0] 'sq' (test_square): unknown key 'sid' (expected one of: center, "
                             "side)"),
            std::string::npos)
      << error(typo);
  std::string bad = text;
  bad.replace(bad.find("side: 2"), 7, "side: -2");
  // The registry checks the declared range (0, 1e9] before the builder runs (issue 28): its message,
  // not the builder's own "side must be > 0".
  EXPECT_NE(error(bad).find("obstacles[0] 'sq' (test_square): side -2 is out of range (0, 1e+09] (expected a number "
                            "in (0, 1e+09])"),
            std::string::npos)
      << error(bad);
}

TEST_F(ExtensionPoints, PlannerTypeIsSelectedByIdAndItsParametersValidated) {
  std::string text = base;
  text.replace(text.find("  id: astar\n"), 12, "  id: mine\n  instances: {mine: {type: test_line, knob: 3}}\n");
  const Scenario s = load(text);
  EXPECT_EQ(s.planner.type, "test_line");
  EXPECT_EQ(s.planner.params.at("knob"), "3");
  std::string bad = text;
  bad.replace(bad.find("knob: 3"), 7, "knob: 9");
  EXPECT_NE(error(bad).find("planner type 'test_line': parameter 'knob' = '9' is out of range [1, 5]"),
            std::string::npos)
      << error(bad);
}

}  // namespace
}  // namespace swarmform::sim
