// The OMPL type table is the single place a planner type is declared: every row becomes a registry type
// with exactly the row's description, capabilities and parameters (its own OMPL ones, then the common
// ones with the row's defaults), and every row's factory makes a working planner.
#include "planners/ompl/type_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "collision/world.h"
#include "planners/ompl/ompl_planners.h"
#include "planners/registry.h"

namespace swarmform::ompl_planners {
namespace {

using planners::ParamSpec;
using planners::PlannerRegistry;
using planners::PlannerType;

void expectSameSpec(const ParamSpec& got, const ParamSpec& want, const std::string& where) {
  EXPECT_EQ(got.name, want.name) << where;
  EXPECT_EQ(got.kind, want.kind) << where;
  EXPECT_EQ(got.default_value, want.default_value) << where;
  EXPECT_EQ(got.min, want.min) << where;
  EXPECT_EQ(got.max, want.max) << where;
  EXPECT_EQ(got.choices, want.choices) << where;
  EXPECT_EQ(got.description, want.description) << where;
}

TEST(OmplTypeTable, EveryRowIsRegisteredWithItsMetadataAndParameters) {
  PlannerRegistry registry;
  registerOmplPlanners(registry);
  const auto& table = omplPlannerTypes();
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(registry.all().size(), table.size());  // nothing registered that is not a row
  std::set<std::string> ids;
  for (const OmplPlannerType& row : table) {
    EXPECT_TRUE(ids.insert(row.id).second) << "duplicate row " << row.id;
    EXPECT_EQ(row.id.rfind("ompl_", 0), 0u) << row.id;
    ASSERT_NE(row.make, nullptr) << row.id;
    const PlannerType* type = registry.find(row.id);
    ASSERT_NE(type, nullptr) << row.id;
    EXPECT_EQ(type->description, row.description);
    EXPECT_EQ(type->capabilities.optimizing, row.capabilities.optimizing) << row.id;
    EXPECT_EQ(type->capabilities.anytime, row.capabilities.anytime) << row.id;
    EXPECT_EQ(type->capabilities.deterministic, row.capabilities.deterministic) << row.id;
    std::vector<ParamSpec> want = row.ompl_params;
    for (const ParamSpec& p : commonParams(row)) want.push_back(p);
    ASSERT_EQ(type->params.size(), want.size()) << row.id;
    for (std::size_t i = 0; i < want.size(); ++i) expectSameSpec(type->params[i], want[i], row.id + "." + want[i].name);
    for (const ParamSpec& p : row.ompl_params) EXPECT_FALSE(isCommonParam(p.name)) << row.id << "." << p.name;
  }
}

TEST(OmplTypeTable, CommonParametersFollowTheRowsDefaults) {
  for (const OmplPlannerType& row : omplPlannerTypes()) {
    std::vector<std::string> names;
    const ParamSpec* stop = nullptr;
    const ParamSpec* improve = nullptr;
    const std::vector<ParamSpec> common = commonParams(row);  // kept: stop / improve point into it
    for (const ParamSpec& p : common) {
      EXPECT_TRUE(isCommonParam(p.name)) << p.name;
      names.push_back(p.name);
      if (p.name == "stop_on_first") stop = &p;
      if (p.name == "improve_iterations") improve = &p;
    }
    EXPECT_EQ(stop != nullptr, row.has_stop) << row.id;
    if (stop != nullptr) {
      EXPECT_EQ(stop->default_value, row.stop_on_first_default ? "true" : "false") << row.id;
    }
    EXPECT_EQ(improve != nullptr, row.improve_default > 0) << row.id;
    if (improve != nullptr) {
      EXPECT_EQ(improve->default_value, std::to_string(row.improve_default)) << row.id;
    }
    for (const char* always : {"simplify", "max_iterations", "allow_approximate", "objective"})
      EXPECT_NE(std::find(names.begin(), names.end(), always), names.end()) << row.id << " lacks " << always;
  }
  EXPECT_FALSE(isCommonParam("range"));
}

TEST(OmplTypeTable, EveryRowsFactoryMakesAPlannerThatSolvesAnOpenMap) {
  PlannerRegistry registry;
  registerOmplPlanners(registry);
  const collision::ObstacleWorld empty;
  const planners::PlanningSpace space{&empty, nullptr, core::Bounds{0.0, 0.0, 10.0, 10.0}};
  for (const OmplPlannerType& row : omplPlannerTypes()) {
    auto planner = registry.create(row.id, {}, space);
    planners::PlanRequest req;
    req.start = {1.0, 1.0};
    req.goal = {9.0, 8.0};
    req.clearance = 0.1;
    req.time_budget_s = 10.0;
    req.seed = 3;
    const planners::PlanResult r = planner->plan(req);
    EXPECT_EQ(r.status, planners::PlanStatus::kExact) << row.id << ": " << r.message;
    ASSERT_GE(r.path.size(), 2u) << row.id;
    EXPECT_EQ(r.path.front(), req.start) << row.id;
  }
}

}  // namespace
}  // namespace swarmform::ompl_planners
