// The planner contract in 3D: every registered type that declares Capabilities::plans_3d plans on a
// 3D space (docs/3d.md) to a path inside the box and collision-free at the clearance against the FCL
// world; every type that does not is refused on a 3D space with one line. New 3D planners are covered
// without touching this file.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "collision/solid_world.h"
#include "planners/registry.h"

namespace swarmform::planners {
namespace {

using collision::Obstacle;
using collision::Solid;
using collision::SolidWorld;
using core::Vec3;

constexpr core::Bounds3 kBox{0, 0, 0, 20, 20, 10};
constexpr double kClearance = 0.3;

std::vector<std::string> types3d(bool plans_3d) {
  std::vector<std::string> ids;
  for (const auto& [id, t] : PlannerRegistry::instance().all())
    if (t.capabilities.plans_3d == plans_3d) ids.push_back(id);
  return ids;
}

Obstacle cuboid(Vec3 center, Vec3 size) {
  Solid s;
  s.kind = Solid::Kind::kBox;
  s.pose.position = center;
  s.size = size;
  Obstacle o;
  o.solids.push_back(s);
  return o;
}

// A wall across the whole box at x = 10 but for a window high up (z in [7, 9], y in [8, 12]): a path
// from low on one side to low on the other must climb through the window.
void buildWallWithWindow(SolidWorld& w) {
  w.add(cuboid({10, 10, 3.5}, {1, 20, 7}));     // below the window, z in [0, 7]
  w.add(cuboid({10, 10, 9.5}, {1, 20, 1}));     // above it, z in [9, 10]
  w.add(cuboid({10, 4, 8}, {1, 8, 2}));         // beside it, y in [0, 8]
  w.add(cuboid({10, 16, 8}, {1, 8, 2}));        // and y in [12, 20]
}

PlanningSpace space3d(const SolidWorld& w) {
  PlanningSpace space;
  space.dimensions = 3;
  space.solids = &w;
  space.bounds = kBox.xy();
  space.bounds3 = kBox;
  return space;
}

PlanRequest3 request(Vec3 s, Vec3 g, std::uint64_t seed = 1) {
  PlanRequest3 r;
  r.start = s;
  r.goal = g;
  r.clearance = kClearance;
  r.time_budget_s = 10.0;
  r.seed = seed;
  return r;
}

class PlannerContract3d : public ::testing::TestWithParam<std::string> {
 protected:
  void expectValid(const PlanResult3& r, const PlanRequest3& req, const SolidWorld& w) {
    ASSERT_EQ(r.status, PlanStatus::kExact) << GetParam() << ": " << r.message;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.front(), req.start);
    EXPECT_EQ(r.path.back(), req.goal);
    EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
    EXPECT_GE(r.length, distance(req.start, req.goal) - 1e-9);
    for (const Vec3& q : r.path) EXPECT_TRUE(kBox.contains(q)) << q.x << "," << q.y << "," << q.z;
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(w.segmentFree(r.path[i - 1], r.path[i], req.clearance)) << GetParam() << " segment " << i;
  }
};

TEST_P(PlannerContract3d, SolvesOpenSpace) {
  SolidWorld w;
  auto p = PlannerRegistry::instance().create(GetParam(), {}, space3d(w));
  const PlanRequest3 req = request({2, 2, 1}, {18, 17, 9});
  expectValid(p->plan3(req), req, w);
}

TEST_P(PlannerContract3d, ClimbsThroughTheWindow) {
  SolidWorld w;
  buildWallWithWindow(w);
  ASSERT_FALSE(w.segmentFree({2, 10, 1}, {18, 10, 1}, kClearance));
  auto p = PlannerRegistry::instance().create(GetParam(), {}, space3d(w));
  const PlanRequest3 req = request({2, 10, 1}, {18, 10, 1});
  const PlanResult3 r = p->plan3(req);
  expectValid(r, req, w);
  // Up to the window (z >= 7 + clearance) and back down: at least 2 * sqrt(8^2 + 6.3^2) = 20.4 m.
  double top = 0.0;
  for (const Vec3& q : r.path) top = std::max(top, q.z);
  EXPECT_GE(top, 7.0 + kClearance - 1e-9);
  EXPECT_GT(r.length, 20.0);
}

TEST_P(PlannerContract3d, InvalidStartAndGoal) {
  SolidWorld w;
  buildWallWithWindow(w);
  auto p = PlannerRegistry::instance().create(GetParam(), {}, space3d(w));
  EXPECT_EQ(p->plan3(request({2, 2, -1}, {18, 2, 1})).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(p->plan3(request({2, 2, 1}, {18, 2, 10.5})).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(p->plan3(request({10, 2, 1}, {18, 2, 1})).status, PlanStatus::kInvalidStart);   // inside the wall
  EXPECT_EQ(p->plan3(request({2, 2, 1}, {10.6, 2, 1})).status, PlanStatus::kInvalidGoal);   // within the clearance
}

TEST_P(PlannerContract3d, SameSeedSameResult) {
  SolidWorld w;
  buildWallWithWindow(w);
  auto a = PlannerRegistry::instance().create(GetParam(), {}, space3d(w));
  auto b = PlannerRegistry::instance().create(GetParam(), {}, space3d(w));
  const PlanRequest3 req = request({2, 10, 1}, {18, 10, 1}, 42);
  const PlanResult3 ra = a->plan3(req), rb = b->plan3(req);
  ASSERT_EQ(ra.status, PlanStatus::kExact) << ra.message;
  EXPECT_EQ(ra.path, rb.path);
  EXPECT_EQ(ra.expansions, rb.expansions);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerContract3d, ::testing::ValuesIn(types3d(true)), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PlannerContract3d);

TEST(PlannerDimensions, TwoDOnlyTypesAreRefusedOnA3dSpace) {
  SolidWorld w;
  const std::vector<std::string> flat = types3d(false);
  ASSERT_FALSE(flat.empty());
  for (const std::string& id : flat) {
    try {
      PlannerRegistry::instance().create(id, {}, space3d(w));
      ADD_FAILURE() << id << " was made on a 3D space";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("planner type '" + id + "' plans in 2D only, the scenario is 3D"), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos);
    }
  }
}

// A planner built before 3D (or a plugin) answers plan3 with kNoPath, never a crash.
TEST(PlannerDimensions, DefaultPlan3SaysTwoDOnly) {
  struct Flat : Planner {
    PlanResult plan(const PlanRequest&) override { return {}; }
    void clear() override {}
  } flat;
  const PlanResult3 r = flat.plan3(request({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.message, "this planner plans in 2D only");
}

}  // namespace
}  // namespace swarmform::planners
