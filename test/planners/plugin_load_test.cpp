// Run-time plugins: the example plugin loads into a registry and plans; every broken plugin gives a
// one-line core::InputError naming the file and leaves the registry unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "collision/world.h"
#include "core/error.h"
#include "planners/registry.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

const std::string kExample = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";
std::string fixture(const std::string& name) {
  return SWARMFORM_BINARY_DIR "/examples/test_plugins/lib" + name + "_plugin.so";
}

std::string loadError(const std::string& path, PlannerRegistry& reg) {
  const auto before = reg.typeIds();
  try {
    loadPlannerPlugin(path, reg);
  } catch (const core::InputError& e) {  // the one error type for bad input (a std::runtime_error)
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;  // names the file
    EXPECT_EQ(reg.typeIds(), before) << "a failed plugin changed the registry";
    return msg;
  }
  ADD_FAILURE() << "no error loading " << path;
  return "";
}

collision::ObstacleWorld paperWorld() {
  collision::ObstacleWorld w;
  const double s = std::sqrt(2.0);
  for (int i = 0; i < 10; ++i) {
    w.add(collision::Obstacle{
        "circle", std::to_string(i), {collision::Circle{{25.0 + s * (i - 4.5), 25.0 - s * (i - 4.5)}, 0.0}}, {}, {}});
  }
  return w;
}

TEST(PluginLoad, ExamplePluginRegistersAndPlans) {
  PlannerRegistry reg;
  loadPlannerPlugin(kExample, reg);
  const PlannerType* t = reg.find("example_visibility");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->capabilities.deterministic);
  ASSERT_EQ(t->params.size(), 2u);
  EXPECT_EQ(reg.validate("example_visibility", {}).real("margin"), 0.05);

  const collision::ObstacleWorld w = paperWorld();
  auto planner = reg.create("example_visibility", {}, PlanningSpace{&w, nullptr, {0, 0, 50, 50}});
  PlanRequest req;
  req.start = {10, 10};
  req.goal = {40, 40};
  req.clearance = 1.2;
  const PlanResult r = planner->plan(req);
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
  EXPECT_EQ(r.path.front(), (Vec2{10, 10}));
  EXPECT_EQ(r.path.back(), (Vec2{40, 40}));
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(w.segmentFree(r.path[i - 1], r.path[i], 1.2));
  // Around a wall end: the box corner of the end point (31.364, 18.636) grown by 1.25 m is
  // (32.614, 17.386); |(10,10)-(32.614,17.386)| + |(32.614,17.386)-(40,40)| = 23.79 + 23.79.
  EXPECT_NEAR(r.length, 2 * std::hypot(22.614, 7.386), 0.01);
  // Same again (deterministic), and invalid input.
  EXPECT_EQ(planner->plan(req).path, r.path);
  req.goal = {25.0 + std::sqrt(2.0) * 0.5, 25.0 - std::sqrt(2.0) * 0.5};
  EXPECT_EQ(planner->plan(req).status, PlanStatus::kInvalidGoal);
  EXPECT_THROW(reg.create("example_visibility", {{"margin", "-1"}}, PlanningSpace{&w, nullptr, {0, 0, 50, 50}}),
               std::invalid_argument);

  // Loading the same library a second time (e.g. --plugin and a scenario's plugins: list) is a
  // no-op, also through another spelling of its path; another library defining the same type is
  // a duplicate.
  const auto types = reg.typeIds();
  EXPECT_NO_THROW(loadPlannerPlugin(kExample, reg));
  EXPECT_NO_THROW(loadPlannerPlugin(SWARMFORM_BINARY_DIR "/examples/../examples/libexample_plugin.so", reg));
  EXPECT_EQ(reg.typeIds(), types);
  EXPECT_NE(loadError(fixture("duplicate"), reg).find("already registered"), std::string::npos);
}

TEST(PluginLoad, MissingFileAndNotALibrary) {
  PlannerRegistry reg;
  const std::string missing = SWARMFORM_BINARY_DIR "/examples/libdoes_not_exist.so";
  EXPECT_NE(loadError(missing, reg).find("cannot load"), std::string::npos);
  const std::string text_file = SWARMFORM_SOURCE_DIR "/examples/CMakeLists.txt";
  EXPECT_NE(loadError(text_file, reg).find("cannot load"), std::string::npos);
  EXPECT_NE(loadError("", reg).find("empty plugin path"), std::string::npos);
}

TEST(PluginLoad, BrokenEntryPoints) {
  PlannerRegistry reg;
  EXPECT_NE(loadError(fixture("no_entry"), reg).find("no entry point swarmform_register_planners"), std::string::npos);
  EXPECT_NE(loadError(fixture("failing_entry"), reg).find("returned 3 (expected 0)"), std::string::npos);
  EXPECT_NE(loadError(fixture("throwing"), reg).find("threw: fixture refuses to register"), std::string::npos);
  // A symbol the host does not export: refused at load time (RTLD_NOW), named in the message.
  const std::string undefined = loadError(fixture("undefined_symbol"), reg);
  EXPECT_NE(undefined.find("cannot load"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("undefined symbol"), std::string::npos) << undefined;
  EXPECT_TRUE(reg.all().empty());
  // The fixtures did not poison the registry: the example still loads afterwards.
  loadPlannerPlugin(kExample, reg);
  EXPECT_NE(reg.find("example_visibility"), nullptr);
}

}  // namespace
}  // namespace swarmform::planners
