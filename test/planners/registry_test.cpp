// Registry: built-in types, parameter validation errors (one line each), instances, Params getters.
#include "planners/registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "collision/world.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

std::string validateError(const std::string& type, const ParamValues& values) {
  try {
    PlannerRegistry::instance().validate(type, values);
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no error for " << type;
  return "";
}

TEST(PlannerRegistry, HasBuiltins) {
  const auto& reg = PlannerRegistry::instance();
  ASSERT_NE(reg.find("grid_astar"), nullptr);
  ASSERT_NE(reg.find("straight"), nullptr);
  EXPECT_EQ(reg.find("nope"), nullptr);
  EXPECT_TRUE(reg.find("grid_astar")->capabilities.deterministic);
  EXPECT_FALSE(reg.find("grid_astar")->capabilities.optimizing);
  const auto ids = reg.typeIds();
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  EXPECT_EQ(ids.size(), reg.all().size());
  EXPECT_EQ(&PlannerRegistry::instance(), &reg);
}

TEST(PlannerRegistry, UnknownTypeListsValidOnes) {
  const std::string msg = validateError("a_star", {});
  EXPECT_NE(msg.find("unknown planner type 'a_star'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("grid_astar"), std::string::npos) << msg;
  EXPECT_NE(msg.find("straight"), std::string::npos) << msg;
}

TEST(PlannerRegistry, UnknownParameterListsDeclaredOnes) {
  const std::string msg = validateError("grid_astar", {{"resolutoin", "0.1"}});
  EXPECT_NE(msg.find("unknown parameter 'resolutoin'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("declared: resolution, connectivity, corner_cutting, smooth, max_cells"), std::string::npos)
      << msg;
  EXPECT_NE(validateError("straight", {{"x", "1"}}).find("declared: none"), std::string::npos);
}

TEST(PlannerRegistry, WrongKindAndRange) {
  EXPECT_NE(validateError("grid_astar", {{"resolution", "fine"}}).find("'resolution' = 'fine' is not a real number"),
            std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"resolution", "0.5m"}}).find("is not a real number"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"resolution", "0"}}).find("out of range [0.0001, 1e+06]"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"resolution", "-1"}}).find("out of range"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"resolution", "nan"}}).find("not a real number"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"max_cells", "1.5"}}).find("is not an integer"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"max_cells", "0"}}).find("out of range [1, 1e+09]"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"smooth", "maybe"}}).find("is not a boolean"), std::string::npos);
  EXPECT_NE(validateError("grid_astar", {{"connectivity", "6"}}).find("'connectivity' = '6' is not one of 4|8"),
            std::string::npos);
}

TEST(PlannerRegistry, FillsDefaultsAndNormalisesBooleans) {
  const Params p = PlannerRegistry::instance().validate("grid_astar", {{"smooth", "0"}, {"resolution", "0.25"}});
  EXPECT_EQ(p.values().size(), 5u);
  EXPECT_DOUBLE_EQ(p.real("resolution"), 0.25);
  EXPECT_EQ(p.integer("connectivity"), 8);
  EXPECT_FALSE(p.boolean("corner_cutting"));
  EXPECT_FALSE(p.boolean("smooth"));
  EXPECT_EQ(p.text("smooth"), "false");
  EXPECT_EQ(p.integer("max_cells"), 16777216);
  EXPECT_THROW(p.real("missing"), std::invalid_argument);
  EXPECT_THROW(p.integer("resolution"), std::invalid_argument);  // "0.25" is no integer
}

TEST(PlannerRegistry, AddAndCreate) {
  PlannerRegistry reg;
  PlannerType t;
  t.type = "dummy";
  t.params = {{"k", ParamKind::kInt, "3", 1, 5, {}, "a knob", ""}};
  long seen = 0;
  t.factory = [&seen](const PlanningSpace&, const Params& p) -> std::unique_ptr<Planner> {
    seen = p.integer("k");
    return nullptr;
  };
  reg.add(t);
  EXPECT_THROW(reg.add(t), std::logic_error);
  collision::ObstacleWorld world;
  PlanningSpace space{&world, nullptr, {0, 0, 10, 10}};
  reg.create("dummy", {{"k", "4"}}, space);
  EXPECT_EQ(seen, 4);
  EXPECT_THROW(reg.create("dummy", {{"k", "9"}}, space), std::invalid_argument);
  EXPECT_THROW(reg.create("dummy", {}, PlanningSpace{}), std::invalid_argument);  // neither world nor grid
  PlannerType unnamed;
  EXPECT_THROW(reg.add(unnamed), std::logic_error);
}

TEST(PlannerRegistry, StatusNames) {
  EXPECT_EQ(toString(PlanStatus::kExact), "exact");
  EXPECT_EQ(toString(PlanStatus::kApproximate), "approximate");
  EXPECT_EQ(toString(PlanStatus::kTimeout), "timeout");
  EXPECT_EQ(toString(PlanStatus::kInvalidStart), "invalid_start");
  EXPECT_EQ(toString(PlanStatus::kInvalidGoal), "invalid_goal");
  EXPECT_EQ(toString(PlanStatus::kNoPath), "no_path");
  EXPECT_EQ(toString(PlanStatus::kCancelled), "cancelled");
  EXPECT_DOUBLE_EQ(pathLength({{0, 0}, {3, 4}, {3, 5}}), 6.0);
  EXPECT_DOUBLE_EQ(pathLength({{1, 1}}), 0.0);
}

}  // namespace
}  // namespace swarmform::planners
