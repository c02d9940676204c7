// OMPL adapters: every type solves the paper map with an exactly collision-free path, seeds reproduce
// paths, statuses for invalid input / timeout / cancel, parameters reach OMPL, grid (MovingAI) mode.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "collision/occupancy_grid.h"
#include "collision/world.h"
#include "planners/ompl/grid_collision.h"
#include "planners/ompl/ompl_planners.h"
#include "planners/ompl/type_table.h"
#include "planners/registry.h"

namespace swarmform::ompl_planners {
using namespace swarmform::core;
using namespace swarmform::planners;
namespace {

using core::Bounds;
using collision::Circle;
using collision::Obstacle;
using collision::ObstacleWorld;
using collision::OccupancyGrid;

const std::vector<std::string> kOmplTypes = {"ompl_rrtstar", "ompl_informed_rrtstar", "ompl_rrtconnect", "ompl_prm",
                                             "ompl_prmstar", "ompl_lazyprmstar",      "ompl_bitstar",    "ompl_fmt"};

constexpr double kClearance = 1.2;  // gaps of 2 m between the points are closed at 2 x 1.2 m
const double kS = std::sqrt(2.0);

// The paper map: 50 m x 50 m, 10 point obstacles 2 m apart on the anti-diagonal x + y = 50, centred on
// (25, 25), so the straight line (10,10)->(40,40) is blocked at clearance 1.2 m. The wall ends are
// (25 +- 4.5 sqrt2, 25 -+ 4.5 sqrt2), so every path is at least |(10,10)-(31.364,18.636)| +
// |(31.364,18.636)-(40,40)| = 2 x 23.044 = 46.09 m long.
ObstacleWorld paperWorld() {
  ObstacleWorld w;
  for (int i = 0; i < 10; ++i) {
    const double j = i - 4.5;
    w.add(Obstacle{"circle", std::to_string(i), {Circle{{25.0 + kS * j, 25.0 - kS * j}, 0.0}}, {}, {}});
  }
  return w;
}

const Bounds kBounds{0.0, 0.0, 50.0, 50.0};
constexpr double kLowerBound = 46.08;

PlannerRegistry& omplRegistry() {
  static PlannerRegistry* r = [] {
    auto* reg = new PlannerRegistry;
    registerOmplPlanners(*reg);
    return reg;
  }();
  return *r;
}

PlanRequest paperRequest(std::uint64_t seed = 7) {
  PlanRequest req;
  req.start = {10.0, 10.0};
  req.goal = {40.0, 40.0};
  req.clearance = kClearance;
  req.time_budget_s = 30.0;  // generous: the default iteration caps end these plans, not the clock
  req.seed = seed;
  return req;
}

void expectCollisionFree(const ObstacleWorld& w, const PlanResult& r, double clearance) {
  for (std::size_t i = 1; i < r.path.size(); ++i)
    EXPECT_TRUE(w.segmentFree(r.path[i - 1], r.path[i], clearance))
        << "segment " << i << " (" << r.path[i - 1].x << "," << r.path[i - 1].y << ")->(" << r.path[i].x << ","
        << r.path[i].y << ")";
}

TEST(OmplAdapters, AllTypesRegisteredWithMetadata) {
  auto& reg = omplRegistry();
  EXPECT_EQ(reg.typeIds().size(), kOmplTypes.size());
  for (const auto& id : kOmplTypes) {
    const PlannerType* t = reg.find(id);
    ASSERT_NE(t, nullptr) << id;
    EXPECT_FALSE(t->description.empty());
    EXPECT_FALSE(t->capabilities.deterministic) << id;  // sampling planners depend on the seed
    std::set<std::string> names;
    for (const auto& p : t->params) names.insert(p.name);
    EXPECT_EQ(names.size(), t->params.size()) << id << ": duplicate parameter";
    EXPECT_TRUE(names.count("simplify")) << id;
    EXPECT_TRUE(names.count("max_iterations")) << id;
    EXPECT_TRUE(names.count("objective")) << id;
    // Defaults validate.
    EXPECT_NO_THROW(reg.validate(id, {})) << id;
  }
  EXPECT_TRUE(reg.find("ompl_rrtstar")->capabilities.optimizing);
  EXPECT_FALSE(reg.find("ompl_rrtconnect")->capabilities.optimizing);
  for (const char* p : {"range", "goal_bias", "rewire_factor"}) {
    bool found = false;
    for (const auto& s : reg.find("ompl_rrtstar")->params) found = found || s.name == p;
    EXPECT_TRUE(found) << p;
  }
}

class EachOmplPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EachOmplPlanner, SolvesPaperMapCollisionFree) {
  const ObstacleWorld w = paperWorld();
  ASSERT_FALSE(w.segmentFree({10, 10}, {40, 40}, kClearance));  // the map really blocks the line
  PlanningSpace space{&w, nullptr, kBounds};
  auto planner = omplRegistry().create(GetParam(), {}, space);
  const PlanResult r = planner->plan(paperRequest());
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
  ASSERT_GE(r.path.size(), 3u);  // at least one turn around the wall
  EXPECT_EQ(r.path.front(), (Vec2{10, 10}));
  EXPECT_LT(distance(r.path.back(), {40, 40}), 1e-9);
  expectCollisionFree(w, r, kClearance);
  EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
  EXPECT_GE(r.length, kLowerBound);
  EXPECT_LE(r.length, 70.0);  // simplified: no wild detours
  EXPECT_GT(r.expansions, 0u);
}

TEST_P(EachOmplPlanner, SameSeedSamePathDifferentSeedDifferentPath) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  const ParamValues raw{{"simplify", "false"}};
  auto a = omplRegistry().create(GetParam(), raw, space);
  auto b = omplRegistry().create(GetParam(), raw, space);
  const PlanResult r1 = a->plan(paperRequest(7));
  const PlanResult r3 = a->plan(paperRequest(8));
  const PlanResult r2 = b->plan(paperRequest(7));  // another instance, after other plans in between
  a->clear();
  const PlanResult r4 = a->plan(paperRequest(7));
  ASSERT_EQ(r1.status, PlanStatus::kExact) << r1.message;
  ASSERT_EQ(r3.status, PlanStatus::kExact) << r3.message;
  EXPECT_EQ(r1.path, r2.path);
  EXPECT_EQ(r1.path, r4.path);
  EXPECT_EQ(r1.expansions, r2.expansions);
  EXPECT_NE(r1.path, r3.path);
}

TEST_P(EachOmplPlanner, InvalidStartAndGoal) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  auto planner = omplRegistry().create(GetParam(), {}, space);
  PlanRequest req = paperRequest();
  req.start = {25.0 + kS * 0.5 + 0.5, 25.0 - kS * 0.5};  // 0.5 m from a point: inside the clearance
  EXPECT_EQ(planner->plan(req).status, PlanStatus::kInvalidStart);
  req.start = {-1.0, 10.0};
  EXPECT_EQ(planner->plan(req).status, PlanStatus::kInvalidStart);
  req = paperRequest();
  req.goal = {40.0, 50.5};
  const PlanResult r = planner->plan(req);
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.message.empty());
}

// Every row of the type table (a planner added as a row gets these tests without listing it here).
std::vector<std::string> tableIds() {
  std::vector<std::string> ids;
  for (const OmplPlannerType& row : omplPlannerTypes()) ids.push_back(row.id);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(OmplAdapters, EachOmplPlanner, ::testing::ValuesIn(tableIds()),
                         [](const auto& info) { return info.param; });

// A goal enclosed by a ring of points 0.5 m apart (at clearance 0.3 the ring is closed).
ObstacleWorld enclosedGoalWorld() {
  ObstacleWorld w;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * pi * i / 64;
    w.add(Obstacle{
        "circle", std::to_string(i), {Circle{{40.0 + 5.0 * std::cos(a), 40.0 + 5.0 * std::sin(a)}, 0.0}}, {}, {}});
  }
  return w;
}

TEST(OmplAdapters, UnreachableGoalIsNoPathWhenTheIterationCapEndsThePlan) {
  const ObstacleWorld w = enclosedGoalWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  PlanRequest req = paperRequest();
  req.clearance = 0.3;
  for (const char* id : {"ompl_rrtstar", "ompl_prm", "ompl_rrtconnect"}) {
    ParamValues pv{{"max_iterations", "300"}};
    auto planner = omplRegistry().create(id, pv, space);
    const PlanResult r = planner->plan(req);
    EXPECT_EQ(r.status, PlanStatus::kNoPath) << id << ": " << r.message;
    EXPECT_TRUE(r.path.empty());
  }
}

TEST(OmplAdapters, UnreachableGoalTimesOutOnTheClock) {
  const ObstacleWorld w = enclosedGoalWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  PlanRequest req = paperRequest();
  req.clearance = 0.3;
  req.time_budget_s = 0.05;
  auto planner = omplRegistry().create("ompl_rrtstar", {{"max_iterations", "0"}}, space);
  const PlanResult r = planner->plan(req);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << r.message;
  EXPECT_GE(r.time_s, 0.05);
}

TEST(OmplAdapters, ANanOrNegativeBudgetEndsAtOnce) {
  // Unreachable goal, no iteration cap: only the clock ends the plan. A NaN or negative budget ends
  // it at once (a timeout, a handful of samples), not after some default time: counted in the
  // roadmap's or tree's size, which a busy machine does not stretch (a 0.05 s budget already grows
  // hundreds of vertices here).
  const ObstacleWorld w = enclosedGoalWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  PlanRequest req = paperRequest();
  req.clearance = 0.3;
  for (const char* id : {"ompl_rrtstar", "ompl_prm"}) {
    for (const double budget : {std::nan(""), -1.0}) {
      req.time_budget_s = budget;
      auto planner = omplRegistry().create(id, {{"max_iterations", "0"}}, space);
      const PlanResult r = planner->plan(req);
      EXPECT_EQ(r.status, PlanStatus::kTimeout) << id << " budget " << budget << ": " << r.message;
      EXPECT_LT(r.expansions, 20u) << id << " budget " << budget;
    }
  }
}

TEST(OmplAdapters, ApproximateOnlyWhenAllowed) {
  const ObstacleWorld w = enclosedGoalWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  PlanRequest req = paperRequest();
  req.clearance = 0.3;
  auto planner =
      omplRegistry().create("ompl_rrtstar", {{"max_iterations", "500"}, {"allow_approximate", "true"}}, space);
  const PlanResult r = planner->plan(req);
  ASSERT_EQ(r.status, PlanStatus::kApproximate) << r.message;
  // Ends outside the ring (radius 5 m around the goal, minus the clearance).
  EXPECT_GT(distance(r.path.back(), {40, 40}), 4.6);
  expectCollisionFree(w, r, 0.3);
}

TEST(OmplAdapters, CancelFlag) {
  const ObstacleWorld w = enclosedGoalWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  std::atomic<bool> cancel{true};
  PlanRequest req = paperRequest();
  req.clearance = 0.3;
  req.cancel = &cancel;
  auto planner = omplRegistry().create("ompl_rrtstar", {{"max_iterations", "0"}}, space);
  EXPECT_EQ(planner->plan(req).status, PlanStatus::kCancelled);
  // Raised while planning (the goal is unreachable, so only the flag or the 60 s budget ends it).
  cancel = false;
  req.time_budget_s = 60.0;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancel = true;
  });
  const PlanResult r = planner->plan(req);
  raiser.join();
  EXPECT_EQ(r.status, PlanStatus::kCancelled);
  EXPECT_LT(r.time_s, 30.0);
}

TEST(OmplAdapters, RangeReachesOmpl) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  for (double range : {0.75, 3.0}) {
    auto planner =
        omplRegistry().create("ompl_rrtconnect", {{"range", std::to_string(range)}, {"simplify", "false"}}, space);
    const PlanResult r = planner->plan(paperRequest());
    ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
    double longest = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i) longest = std::max(longest, distance(r.path[i - 1], r.path[i]));
    EXPECT_LE(longest, range + 1e-9);
    // The path is at least 46 m long, so it needs that many edges of at most `range`.
    EXPECT_GE(r.path.size() - 1, static_cast<std::size_t>(kLowerBound / range));
  }
  // OMPL rejects what our spec allows only for unknown names; unknown names are caught by the registry.
  EXPECT_THROW(omplRegistry().create("ompl_rrtconnect", {{"rnage", "1"}}, space), std::invalid_argument);
  EXPECT_THROW(omplRegistry().create("ompl_rrtstar", {{"goal_bias", "1.5"}}, space), std::invalid_argument);
}

TEST(OmplAdapters, SimplifyShortensAndStaysFree) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  auto raw = omplRegistry().create("ompl_rrtconnect", {{"simplify", "false"}}, space);
  auto smooth = omplRegistry().create("ompl_rrtconnect", {}, space);
  const PlanResult a = raw->plan(paperRequest());
  const PlanResult b = smooth->plan(paperRequest());
  ASSERT_EQ(a.status, PlanStatus::kExact);
  ASSERT_EQ(b.status, PlanStatus::kExact);
  EXPECT_LE(b.length, a.length + 1e-9);
  EXPECT_LE(b.path.size(), a.path.size());
  expectCollisionFree(w, b, kClearance);
  // Shortcutting around a 18 m wall: close to the 46.09 m lower bound.
  EXPECT_LT(b.length, 50.0);
}

TEST(OmplAdapters, StopOnFirstUsesFewerIterationsThanOptimising) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  auto first = omplRegistry().create("ompl_rrtstar", {{"stop_on_first", "true"}, {"simplify", "false"}}, space);
  auto full = omplRegistry().create("ompl_rrtstar", {{"simplify", "false"}}, space);
  auto brief = omplRegistry().create("ompl_rrtstar", {{"improve_iterations", "100"}, {"simplify", "false"}}, space);
  const PlanResult a = first->plan(paperRequest());
  const PlanResult b = full->plan(paperRequest());
  const PlanResult c = brief->plan(paperRequest());
  ASSERT_EQ(a.status, PlanStatus::kExact);
  ASSERT_EQ(b.status, PlanStatus::kExact);
  ASSERT_EQ(c.status, PlanStatus::kExact);
  // Same seed: the runs share the tree up to the first solution, then grow it 0, 100 or 1000 more
  // iterations (a tree vertex per successful iteration at most).
  EXPECT_LT(a.expansions, c.expansions);
  EXPECT_LT(c.expansions, b.expansions);
  EXPECT_LE(c.expansions, a.expansions + 100);
  EXPECT_LE(b.length, c.length + 1e-9);
  EXPECT_LE(c.length, a.length + 1e-9);
}

TEST(OmplAdapters, HardIterationCapEndsASolvablePlanToo) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  auto planner = omplRegistry().create("ompl_rrtstar", {{"max_iterations", "3"}}, space);
  const PlanResult r = planner->plan(paperRequest());
  EXPECT_EQ(r.status, PlanStatus::kNoPath) << r.message;  // 3 samples cannot get round the wall
  EXPECT_LE(r.expansions, 4u);
}

TEST(OmplAdapters, MaxMinClearanceObjectiveKeepsAwayFromObstacles) {
  const ObstacleWorld w = paperWorld();
  PlanningSpace space{&w, nullptr, kBounds};
  auto planner = omplRegistry().create(
      "ompl_rrtstar", {{"objective", "max_min_clearance"}, {"simplify", "false"}, {"max_iterations", "500"}}, space);
  const PlanResult r = planner->plan(paperRequest());
  ASSERT_EQ(r.status, PlanStatus::kExact) << r.message;
  expectCollisionFree(w, r, kClearance);
  OccupancyGrid g;
  g.width = 2;
  g.height = 2;
  g.blocked = {0, 0, 0, 0};
  PlanningSpace grid_space{nullptr, &g, {0, 0, 2, 2}};
  EXPECT_THROW(omplRegistry().create("ompl_rrtstar", {{"objective", "max_min_clearance"}}, grid_space),
               std::invalid_argument);
}

TEST(OmplAdapters, SpaceMustHaveExactlyOneModel) {
  const ObstacleWorld w = paperWorld();
  OccupancyGrid g;
  g.width = g.height = 1;
  g.blocked = {0};
  EXPECT_THROW(omplRegistry().create("ompl_prm", {}, PlanningSpace{nullptr, nullptr, kBounds}), std::invalid_argument);
  EXPECT_THROW(omplRegistry().create("ompl_prm", {}, PlanningSpace{&w, &g, kBounds}), std::invalid_argument);
  EXPECT_THROW(omplRegistry().create("ompl_prm", {}, PlanningSpace{&w, nullptr, Bounds{}}), std::invalid_argument);
}

// --- grid (MovingAI) mode --------------------------------------------------------------------------

// Rows listed top row first, as a .map file shows them; '@' blocked.
OccupancyGrid gridFromRows(const std::vector<std::string>& rows) {
  OccupancyGrid g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows.front().size());
  g.resolution = 1.0;
  g.blocked.assign(static_cast<std::size_t>(g.width * g.height), 0);
  for (int r = 0; r < g.height; ++r)
    for (int x = 0; x < g.width; ++x)
      g.blocked[static_cast<std::size_t>((g.height - 1 - r) * g.width + x)] = rows[r][x] == '@';
  return g;
}

TEST(GridCollision, SupercoverAtZeroClearance) {
  // y=1: .@.   y=0: @..   (cells (1,1) and (0,0) blocked: they touch at the corner (1,1))
  const OccupancyGrid g = gridFromRows({"...", ".@.", "@.."});
  EXPECT_TRUE(gridDiscFree(g, {2.5, 0.5}, 0.0));
  EXPECT_FALSE(gridDiscFree(g, {0.5, 0.5}, 0.0));
  EXPECT_FALSE(gridDiscFree(g, {1.0, 0.5}, 0.0));   // on the edge of the blocked cell (0,0)
  EXPECT_FALSE(gridDiscFree(g, {-0.5, 0.5}, 0.0));  // outside the grid
  EXPECT_TRUE(gridSegmentFree(g, {1.5, 0.5}, {2.5, 0.5}, 0.0));
  EXPECT_FALSE(gridSegmentFree(g, {1.5, 0.5}, {2.5, 2.5}, 0.0));  // crosses the square of (1,1)
  // The diagonal through the corner shared by blocked (1,1) and free (0,1)/(1,0): touches (1,1).
  EXPECT_FALSE(gridSegmentFree(g, {0.5, 1.5}, {1.5, 0.5}, 0.0));
  // Horizontal along y = 2 touches the top edge of blocked (1,1).
  EXPECT_FALSE(gridSegmentFree(g, {0.5, 2.0}, {2.5, 2.0}, 0.0));
  EXPECT_TRUE(gridSegmentFree(g, {0.5, 2.01}, {2.5, 2.01}, 0.0));
  // Vertical through blocked (1,1).
  EXPECT_FALSE(gridSegmentFree(g, {1.5, 0.5}, {1.5, 2.5}, 0.0));
  EXPECT_TRUE(gridSegmentFree(g, {2.5, 0.5}, {2.5, 2.5}, 0.0));
}

TEST(GridCollision, ClearanceIsExactDistance) {
  std::vector<std::string> rows(9, std::string(9, '.'));
  rows[8 - 4][4] = '@';  // cell (4,4): the square [4,5]^2
  const OccupancyGrid g = gridFromRows(rows);
  EXPECT_TRUE(gridDiscFree(g, {2.5, 4.5}, 1.5));  // 1.5 m left of the square: touching allowed
  EXPECT_FALSE(gridDiscFree(g, {2.5, 4.5}, 1.51));
  // Corner distance: (3,3) -> square corner (4,4) = sqrt2.
  EXPECT_TRUE(gridDiscFree(g, {3.0, 3.0}, 1.41));
  EXPECT_FALSE(gridDiscFree(g, {3.0, 3.0}, 1.42));
  // A segment passing 0.4 m above the blocked square (y = 5.4).
  EXPECT_TRUE(gridSegmentFree(g, {0.5, 5.4}, {8.5, 5.4}, 0.39));
  EXPECT_FALSE(gridSegmentFree(g, {0.5, 5.4}, {8.5, 5.4}, 0.41));
  // Near the grid border: outside counts as blocked.
  EXPECT_TRUE(gridDiscFree(g, {0.3, 7.5}, 0.3));
  EXPECT_FALSE(gridDiscFree(g, {0.3, 7.5}, 0.31));
  EXPECT_NEAR(segmentBoxDistance({0, 0}, {4, 0}, {1, 1}, {2, 2}), 1.0, 1e-12);
  EXPECT_NEAR(segmentBoxDistance({0, 3}, {3, 0}, {2, 2}, {3, 3}), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(segmentBoxDistance({0, 0}, {4, 4}, {1, 1}, {2, 2}), 0.0);
}

TEST(OmplAdapters, GridModeSolvesAroundAWall) {
  // 12 x 8 map, a wall at x = 5 from the bottom up to y = 6: the path must pass above it.
  std::vector<std::string> rows(8, std::string(12, '.'));
  for (int y = 0; y <= 5; ++y) rows[7 - y][5] = '@';
  const OccupancyGrid g = gridFromRows(rows);
  PlanningSpace space{nullptr, &g, {0, 0, 12, 8}};
  PlanRequest req;
  req.start = {1.5, 1.5};
  req.goal = {10.5, 1.5};
  req.time_budget_s = 30.0;
  for (const auto& id : kOmplTypes) {
    ParamValues pv;
    if (omplRegistry().validate(id, {}).values().count("improve_iterations")) pv["improve_iterations"] = "300";
    auto planner = omplRegistry().create(id, pv, space);
    const PlanResult r = planner->plan(req);
    ASSERT_EQ(r.status, PlanStatus::kExact) << id << ": " << r.message;
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(gridSegmentFree(g, r.path[i - 1], r.path[i], 0.0)) << id;
    // Over the wall top (y >= 6): at least 2 * |(1.5,1.5)-(5,6)| = 2 * 5.70 m.
    EXPECT_GE(r.length, 2 * std::hypot(3.5, 4.5) - 1e-6) << id;
    PlanRequest bad = req;
    bad.goal = {5.5, 2.5};
    EXPECT_EQ(planner->plan(bad).status, PlanStatus::kInvalidGoal) << id;
  }
}

}  // namespace
}  // namespace swarmform::ompl_planners
