// The planner contract (issue 3, item 5), run for every type in PlannerRegistry::instance(): the
// built-ins, the OMPL adapters, and the example plugin when it is built (loaded here). A new planner
// type is covered without touching this file.
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "test/common/obstacles.h"
#include "collision/world.h"
#include "core/param_spec.h"
#include "planners/registry.h"

namespace swarmform::planners {
using namespace swarmform::core;
namespace {

using collision::Circle;
using collision::ConvexPolygon;
using collision::Obstacle;
using collision::ObstacleWorld;

// Types that by design ignore obstacles, with the reason; they still must honour bounds and status.
const std::map<std::string, std::string> kObstacleBlind = {
    {"straight", "the no-global-planner baseline: the straight segment, no obstacle knowledge"},
};

bool obstacleBlind(const std::string& type) { return kObstacleBlind.count(type) != 0; }

std::vector<std::string> contractTypes() {
  auto& registry = PlannerRegistry::instance();
  // The example plugin, when the examples were built: plugins go through the same contract.
  // gtest evaluates the generator once per TEST_P, so load only once.
  static bool loaded = false;
  const std::filesystem::path plugin = SWARMFORM_BINARY_DIR "/examples/libexample_plugin.so";
  std::error_code ec;
  if (!loaded && std::filesystem::exists(plugin, ec)) {
    loaded = true;
    try {
      loadPlannerPlugin(plugin.string(), registry);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
  return registry.typeIds();
}

collision::Obstacle box(double x0, double y0, double x1, double y1) { return test::boxObstacle(x0, y0, x1, y1); }

collision::Obstacle circle(double x, double y, double r) { return test::circleObstacle(x, y, r); }

constexpr core::Bounds kBounds{0, 0, 20, 20};
constexpr double kClearance = 0.3;

// How long plan() may take for a budget: the budget itself once more (a planner checks its clock
// between steps, and a step may be long) plus a fixed 0.25 s for set-up and tear-down. It scales with
// the budget, so a planner that runs 0.9 s on a 0.05 s budget fails. Checked on the calling thread's
// own time, never on the wall clock alone, which a busy machine (the tests run niced next to builds)
// stretches at will:
// - CPU time: a planner that ignores its budget and keeps computing;
// - time off the CPU while not waiting for it (the thread slept or blocked): a planner that sleeps
//   or waits past its budget. The kernel's per-thread schedstat gives the time the thread ran and the
//   time it sat runnable in the run queue (the load's share); the wall time minus both is the time it
//   was not runnable at all, which a loaded machine does not stretch.
// Helper threads such as PRM's solution checker are not counted. The wall clock gets a bound only
// against hanging (10x the allowance + 10 s).
double allowedTime(double budget_s) { return 2.0 * budget_s + 0.25; }

// Empty when plan() kept to its budget, else why not. off_cpu_s < 0: not measured.
std::string budgetOverrun(double budget_s, double wall_s, double cpu_s, double off_cpu_s = -1.0) {
  const double allowed = allowedTime(budget_s);
  if (cpu_s > allowed)
    return "used " + std::to_string(cpu_s) + " s of CPU on a " + std::to_string(budget_s) + " s budget (allowed " +
           std::to_string(allowed) + " s)";
  if (off_cpu_s > allowed)
    return "slept or blocked " + std::to_string(off_cpu_s) + " s on a " + std::to_string(budget_s) +
           " s budget (allowed " + std::to_string(allowed) + " s)";
  if (wall_s > 10.0 * allowed + 10.0)
    return "took " + std::to_string(wall_s) + " s on a " + std::to_string(budget_s) + " s budget (hanging?)";
  return "";
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The calling thread's time on the CPU and waiting in the run queue (s), from
// /proc/thread-self/schedstat ("run_ns wait_ns slices"); false where the kernel does not provide it.
bool threadRunAndWaitSeconds(double& run_s, double& wait_s) {
  std::ifstream in("/proc/thread-self/schedstat");
  unsigned long long run = 0, wait = 0;
  if (!(in >> run >> wait)) return false;
  run_s = 1e-9 * static_cast<double>(run), wait_s = 1e-9 * static_cast<double>(wait);
  return true;
}

struct Timed {
  PlanResult result;
  double wall_s = 0.0, cpu_s = 0.0;
  double off_cpu_s = -1.0;  // wall time neither running nor runnable; < 0: not measured
};
template <class P>
Timed measure(P& p, const PlanRequest& req) {
  double run0 = 0.0, wait0 = 0.0, run1 = 0.0, wait1 = 0.0;
  const bool sched = threadRunAndWaitSeconds(run0, wait0);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuSeconds();
  Timed t;
  t.result = p.plan(req);
  t.cpu_s = threadCpuSeconds() - c0;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (sched && threadRunAndWaitSeconds(run1, wait1))
    t.off_cpu_s = std::max(0.0, t.wall_s - (run1 - run0) - (wait1 - wait0));
  return t;
}

// Three walls in a zig-zag plus round clutter: the straight line is blocked, a path exists.
void buildCluttered(ObstacleWorld& w) {
  w.add(box(4, 0, 5, 12));
  w.add(box(9, 8, 10, 20));
  w.add(box(14, 0, 15, 12));
  w.add(circle(7, 15, 1.0));
  w.add(circle(12, 4, 1.2));
  w.add(circle(17, 15, 1.0));
  w.add(circle(2.5, 17, 0.8));
}

// The goal (15, 15) inside a closed ring of walls.
void buildRing(ObstacleWorld& w) {
  w.add(box(12, 12, 18, 12.6));
  w.add(box(12, 17.4, 18, 18));
  w.add(box(12, 12, 12.6, 18));
  w.add(box(17.4, 12, 18, 18));
  w.add(circle(5, 5, 1.0));
}

class PlannerContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Planner> make(const ObstacleWorld& world) {
    return PlannerRegistry::instance().create(GetParam(), {}, PlanningSpace{&world, nullptr, kBounds});
  }
  static PlanRequest request(Vec2 s, Vec2 g, double budget = 5.0, std::uint64_t seed = 1) {
    PlanRequest r;
    r.start = s;
    r.goal = g;
    r.clearance = kClearance;
    r.time_budget_s = budget;
    r.seed = seed;
    return r;
  }
  // plan() with a wall clock around it; checks the time bound every call.
  PlanResult timedPlan(Planner& p, const PlanRequest& req) {
    Timed t = measure(p, req);
    EXPECT_EQ(budgetOverrun(req.time_budget_s, t.wall_s, t.cpu_s, t.off_cpu_s), "")
        << GetParam() << " overran its budget";
    EXPECT_LE(t.result.time_s, t.wall_s + 1e-3);
    EXPECT_GE(t.result.time_s, 0.0);
    return std::move(t.result);
  }
  void expectValidSolution(const PlanResult& r, const PlanRequest& req, const ObstacleWorld& world) {
    ASSERT_EQ(r.status, PlanStatus::kExact) << GetParam() << ": " << r.message;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_NEAR(r.path.front().x, req.start.x, 1e-9);
    EXPECT_NEAR(r.path.front().y, req.start.y, 1e-9);
    EXPECT_NEAR(r.path.back().x, req.goal.x, 1e-9);
    EXPECT_NEAR(r.path.back().y, req.goal.y, 1e-9);
    EXPECT_NEAR(r.length, pathLength(r.path), 1e-9);
    EXPECT_GE(r.length, distance(req.start, req.goal) - 1e-9);
    for (const Vec2& q : r.path) EXPECT_TRUE(kBounds.contains(q)) << q.x << "," << q.y;
    if (obstacleBlind(GetParam())) return;
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(world.segmentFree(r.path[i - 1], r.path[i], req.clearance))
          << GetParam() << " segment " << i << ": (" << r.path[i - 1].x << ", " << r.path[i - 1].y << ") -> ("
          << r.path[i].x << ", " << r.path[i].y << ")";
  }
};

TEST_P(PlannerContract, SolvesOpenMap) {
  ObstacleWorld world;
  auto p = make(world);
  const PlanRequest req = request({2, 2}, {18, 17});
  const PlanResult r = timedPlan(*p, req);
  expectValidSolution(r, req, world);
}

TEST_P(PlannerContract, SolvesClutteredMap) {
  ObstacleWorld world;
  buildCluttered(world);
  ASSERT_FALSE(world.segmentFree({1.5, 1.5}, {18.5, 18.5}, kClearance));  // the straight line is blocked
  auto p = make(world);
  const PlanRequest req = request({1.5, 1.5}, {18.5, 18.5});
  const PlanResult r = timedPlan(*p, req);
  expectValidSolution(r, req, world);
  // Around three staggered walls: the detour is long (the straight line is 24.0 m).
  if (!obstacleBlind(GetParam())) {
    EXPECT_GT(r.length, 30.0);
  }
}

TEST_P(PlannerContract, RespectsATightBudget) {
  ObstacleWorld world;
  buildCluttered(world);
  auto p = make(world);
  const PlanResult r = timedPlan(*p, request({1.5, 1.5}, {18.5, 18.5}, 0.05));
  if (solved(r.status)) {
    EXPECT_FALSE(r.path.empty());
  } else {
    EXPECT_TRUE(r.path.empty());
  }
}

// No path to find: a planner that stops on its own rule (first solution, iteration counts) cannot
// stop early here, so this is where a budget that is not honoured shows.
TEST_P(PlannerContract, StopsOnTheClockWhenThereIsNoPath) {
  ObstacleWorld world;
  buildRing(world);
  auto p = make(world);
  const PlanResult r = timedPlan(*p, request({2, 2}, {15, 15}, 0.05));
  if (!obstacleBlind(GetParam())) {
    EXPECT_NE(r.status, PlanStatus::kExact) << GetParam();
  }
}

TEST_P(PlannerContract, InvalidStartAndGoal) {
  ObstacleWorld world;
  buildRing(world);
  auto p = make(world);
  EXPECT_EQ(timedPlan(*p, request({-1, 2}, {2, 18})).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(timedPlan(*p, request({2, 2}, {2, 20.5})).status, PlanStatus::kInvalidGoal);
  if (obstacleBlind(GetParam())) GTEST_SKIP() << kObstacleBlind.at(GetParam());
  PlanResult r = timedPlan(*p, request({5, 5.5}, {2, 18}));  // inside the circle
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart) << r.message;
  EXPECT_TRUE(r.path.empty());
  r = timedPlan(*p, request({5, 6.2}, {2, 18}));  // outside the circle but within the clearance
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart) << r.message;
  // The message names the clearance it was checked at (the grid planners may refuse at the cell).
  // (The built-in planners; a plugin words its messages as it likes.)
  const bool builtin = GetParam() == "grid_astar" || GetParam().rfind("ompl_", 0) == 0;
  if (builtin && r.message.find("blocked grid cell") == std::string::npos) {
    EXPECT_NE(r.message.find("clearance " + core::messageNumber(kClearance) + " m"), std::string::npos) << r.message;
  }
  r = timedPlan(*p, request({2, 2}, {15, 12.3}));  // inside a wall
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal) << r.message;
  if (builtin && r.message.find("blocked grid cell") == std::string::npos) {
    EXPECT_NE(r.message.find("clearance " + core::messageNumber(kClearance) + " m"), std::string::npos) << r.message;
  }
  EXPECT_TRUE(r.path.empty());
}

TEST_P(PlannerContract, NoPathToAnEnclosedGoal) {
  if (obstacleBlind(GetParam())) GTEST_SKIP() << kObstacleBlind.at(GetParam());
  ObstacleWorld world;
  buildRing(world);
  auto p = make(world);
  const PlanRequest req = request({2, 2}, {15, 15}, 1.0);
  const PlanResult r = timedPlan(*p, req);
  EXPECT_NE(r.status, PlanStatus::kExact) << GetParam();
  const PlannerType* type = PlannerRegistry::instance().find(GetParam());
  // A deterministic (complete) planner proves it; a sampling one may time out or end near the goal.
  if (type->capabilities.deterministic) {
    EXPECT_EQ(r.status, PlanStatus::kNoPath) << r.message;
  }
  if (r.status == PlanStatus::kApproximate) {
    for (std::size_t i = 1; i < r.path.size(); ++i)
      EXPECT_TRUE(world.segmentFree(r.path[i - 1], r.path[i], req.clearance));
  } else {
    EXPECT_TRUE(r.path.empty());
  }
  // The same planner still solves a reachable query afterwards.
  const PlanRequest ok = request({2, 2}, {19, 2});
  expectValidSolution(timedPlan(*p, ok), ok, world);
}

TEST_P(PlannerContract, SameSeedSameResult) {
  ObstacleWorld world;
  buildCluttered(world);
  const PlanRequest req = request({1.5, 1.5}, {18.5, 18.5}, 10.0, 42);
  auto a = make(world);
  auto b = make(world);
  const PlanResult ra = timedPlan(*a, req), rb = timedPlan(*b, req);
  ASSERT_EQ(ra.status, PlanStatus::kExact) << ra.message;
  EXPECT_EQ(ra.status, rb.status);
  EXPECT_EQ(ra.path, rb.path) << GetParam();
  EXPECT_EQ(ra.length, rb.length);
  EXPECT_EQ(ra.expansions, rb.expansions);
}

TEST_P(PlannerContract, ClearThenPlanAgain) {
  ObstacleWorld world;
  buildCluttered(world);
  const PlanRequest req = request({1.5, 1.5}, {18.5, 18.5}, 10.0, 9);
  auto p = make(world);
  const PlanResult first = timedPlan(*p, req);
  expectValidSolution(first, req, world);
  p->clear();
  p->clear();  // idempotent
  const PlanResult second = timedPlan(*p, req);
  expectValidSolution(second, req, world);
  // Cleared = fresh: the same seed reproduces the first plan.
  EXPECT_EQ(first.path, second.path) << GetParam();
  // And another query on the cleared planner.
  const PlanRequest other = request({18.5, 1.5}, {1.5, 18.5}, 10.0, 9);
  expectValidSolution(timedPlan(*p, other), other, world);
}

// The budget check itself: a planner that ignores a 0.05 s budget and computes for 0.6 s is flagged;
// one that stops at its budget passes.
class SpinningPlanner : public Planner {
 public:
  explicit SpinningPlanner(bool honour) : honour_(honour) {}
  PlanResult plan(const PlanRequest& req) override {
    const double stop = honour_ ? req.time_budget_s : 0.6;
    const double c0 = threadCpuSeconds();
    volatile double sink = 0.0;
    while (threadCpuSeconds() - c0 < stop) sink = sink + 1.0;
    PlanResult r;
    r.status = PlanStatus::kTimeout;
    return r;
  }
  void clear() override {}

 private:
  bool honour_;
};

// Sleeps `sleep_s` whenever the budget is under 0.1 s (it uses no CPU doing so), then returns.
class SleepingPlanner : public Planner {
 public:
  explicit SleepingPlanner(double sleep_s) : sleep_s_(sleep_s) {}
  PlanResult plan(const PlanRequest& req) override {
    if (req.time_budget_s < 0.1) std::this_thread::sleep_for(std::chrono::duration<double>(sleep_s_));
    PlanResult r;
    r.status = PlanStatus::kTimeout;
    return r;
  }
  void clear() override {}

 private:
  double sleep_s_;
};

TEST(PlannerBudgetCheck, FlagsAPlannerThatIgnoresItsBudget) {
  PlanRequest req;
  req.time_budget_s = 0.05;
  SpinningPlanner greedy(false), honest(true);
  const Timed bad = measure(greedy, req);
  EXPECT_NE(budgetOverrun(req.time_budget_s, bad.wall_s, bad.cpu_s, bad.off_cpu_s), "");
  const Timed good = measure(honest, req);
  EXPECT_EQ(budgetOverrun(req.time_budget_s, good.wall_s, good.cpu_s, good.off_cpu_s), "");
  // The allowance scales with the budget: 0.6 s is fine on a 1 s budget.
  EXPECT_EQ(budgetOverrun(1.0, bad.wall_s, bad.cpu_s, bad.off_cpu_s), "");
  EXPECT_DOUBLE_EQ(allowedTime(0.05), 0.35);
  EXPECT_DOUBLE_EQ(allowedTime(5.0), 10.25);
}

TEST(PlannerBudgetCheck, FlagsAPlannerThatSleepsPastASmallBudget) {
  double run = 0.0, wait = 0.0;
  if (!threadRunAndWaitSeconds(run, wait)) GTEST_SKIP() << "no /proc/thread-self/schedstat on this kernel";
  // 0.9 s asleep on a 0.05 s budget (18 times the budget, 2.6 times the 0.35 s allowance): no CPU
  // time to speak of, so only the time off the CPU shows it.
  PlanRequest req;
  req.time_budget_s = 0.05;
  SleepingPlanner sleeper(0.9), napper(0.01);
  const Timed bad = measure(sleeper, req);
  EXPECT_LT(bad.cpu_s, 0.1);
  EXPECT_GE(bad.off_cpu_s, 0.85);
  const std::string why = budgetOverrun(req.time_budget_s, bad.wall_s, bad.cpu_s, bad.off_cpu_s);
  EXPECT_NE(why.find("slept or blocked"), std::string::npos) << why;
  // A 10 ms nap is within the allowance.
  const Timed good = measure(napper, req);
  EXPECT_EQ(budgetOverrun(req.time_budget_s, good.wall_s, good.cpu_s, good.off_cpu_s), "");
  // Waiting in the run queue is not sleeping: a thread that only computes has (almost) no time off
  // the CPU however busy the machine is (the spinning planner honouring its 0.05 s budget).
  SpinningPlanner honest(true);
  EXPECT_LT(measure(honest, req).off_cpu_s, 0.05);
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Registry, PlannerContract, ::testing::ValuesIn(contractTypes()), testName);

}  // namespace
}  // namespace swarmform::planners
