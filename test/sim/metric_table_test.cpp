// The metric tables (sim/metric_table.h): the rules the writers rely on, and each run figure's
// compute function on a hand-made run. How the outputs follow the tables is tested where they are
// written (test/report/run_outputs_test.cpp, test/benchmark/metric_outputs_test.cpp).
#include "sim/metric_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <cstddef>
#include <set>
#include <string>

#include "collision/world.h"
#include "sim/path_metrics.h"
#include "sim/simulation.h"

namespace swarmform::sim {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(MetricTable, StepMetricsAreDistinctFieldsWithDistinctColumns) {
  std::set<std::string> columns;
  std::set<const double*> fields;
  StateMetrics m;
  for (const StepMetricInfo& s : stepMetrics()) {
    EXPECT_TRUE(columns.insert(s.column).second) << s.column;
    EXPECT_NE(std::string(s.column), "t") << "t is the first column of every row, not a metric";
    EXPECT_TRUE(fields.insert(&(m.*s.value)).second) << s.column;
  }
  // Every double of StateMetrics has an entry (a field without one would never be written); after
  // them only the registered metrics' values (sim/metric_registry.h, written by their own loop).
  EXPECT_EQ(fields.size() * sizeof(double) + sizeof(std::vector<double>), sizeof(StateMetrics));
  EXPECT_EQ(offsetof(StateMetrics, plugin), fields.size() * sizeof(double));
  EXPECT_EQ(stepMetrics()[kStepUniformity].column, std::string("uniformity"));
  EXPECT_EQ(stepMetrics()[kStepMinSeparation].value, &StateMetrics::min_separation);
}

TEST(MetricTable, RunFigureRulesHold) {
  const auto& table = runFigures();
  std::set<std::string> columns, keys, properties;
  bool columns_ended = false;
  for (std::size_t f = 0; f < table.size(); ++f) {
    const RunFigureInfo& info = table[f];
    SCOPED_TRACE(info.label);
    ASSERT_NE(info.compute, nullptr);
    // Entries with a runs.csv column come first (the enum's order is the column order).
    if (!info.column) columns_ended = true;
    EXPECT_TRUE(!info.column || !columns_ended) << "a column after an entry without one";
    if (info.column) {
      EXPECT_TRUE(columns.insert(info.column).second);
      // The column's unit suffix is the unit, and the label shows it.
      const std::string unit = info.unit;
      if (unit == "s" || unit == "m" || unit == "rad") {
        EXPECT_TRUE(endsWith(info.column, "_" + unit)) << info.column;
        EXPECT_TRUE(endsWith(info.label, "(" + unit + ")")) << info.label;
      }
    }
    if (info.summary_key) {
      EXPECT_EQ(info.summary_key[0], '/') << "a JSON pointer";
      EXPECT_TRUE(keys.insert(info.summary_key).second);
    }
    if (info.ompl_property) {
      EXPECT_TRUE(properties.insert(info.ompl_property).second);
      EXPECT_NE(info.column, nullptr) << "the OMPL log is rebuilt from runs.csv";
    }
    if (info.box_plot) {
      EXPECT_NE(info.column, nullptr) << "box plots are drawn from runs.csv";
    }
    EXPECT_TRUE(info.column || info.summary_key) << "written nowhere";
  }
  EXPECT_EQ(std::string(table[kTransit].column), "transit_s");
  EXPECT_EQ(std::string(table[kSimTime].summary_key), "/sim_time_s");
}

// A run made by hand: a 3-4-5 path between two obstacles' worth of clearance, two agents recorded at
// two times, the second time at the goal.
struct HandRun {
  HandRun() {
    collision::Obstacle o;
    o.type = "circle";
    o.circles.push_back({{1.5, 2.0}, 0.5});
    scenario.obstacles.push_back(o);
    scenario.goal = {3.0, 4.0};
    scenario.agents.r_sense = 1.0;
    result.plan.status = planners::PlanStatus::kExact;
    result.plan.path = {{0, 0}, {3, 0}, {3, 4}};
    result.plan.time_s = 0.25;
    result.n = 2;
    result.record_t = {0.0, 2.5};
    result.record_pos = {{0, 0}, {0, 1}, {3, 3.5}, {3, 4.5}};
    RunSummary& s = result.summary;
    s.t_enter95_s = 1.5;
    s.final_coverage = 0.9;
    s.collisions = 3;
    s.initial_overlaps = 1;
    s.min_separation_m = 0.4;
    s.wall_time_s = 2.0;
  }
  Scenario scenario;
  RunResult result;
};

TEST(MetricTable, ComputeFunctionsReadTheRun) {
  HandRun run;
  RunFigureInputs in(run.scenario, run.result);
  const auto& t = runFigures();
  ASSERT_TRUE(in.planned());
  EXPECT_EQ(t[kPlanTime].compute(in), 0.25);
  EXPECT_DOUBLE_EQ(t[kPathLength].compute(in), 7.0);
  EXPECT_EQ(t[kWaypoints].compute(in), 3.0);
  EXPECT_NEAR(t[kSmoothness].compute(in), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(t[kClearance].compute(in), 1.0, 1e-6);
  EXPECT_EQ(t[kTEnter95].compute(in), 1.5);
  EXPECT_TRUE(std::isnan(t[kTCover95].compute(in)));  // never reached
  EXPECT_EQ(t[kFinalCoverage].compute(in), 0.9);
  EXPECT_EQ(t[kCollisions].compute(in), 3.0);
  EXPECT_EQ(t[kInitialOverlaps].compute(in), 1.0);
  EXPECT_EQ(t[kMinSeparation].compute(in), 0.4);
  EXPECT_EQ(t[kSimWall].compute(in), 2.0);
  EXPECT_EQ(t[kTransit].compute(in), 2.5);  // centroid (3, 4) = the goal at t = 2.5
}

TEST(MetricTable, PathFiguresNeedAPlan) {
  HandRun run;
  run.result.plan.status = planners::PlanStatus::kNoPath;
  run.result.plan.path.clear();
  RunFigureInputs in(run.scenario, run.result);
  EXPECT_FALSE(in.planned());
  for (RunFigure f : {kPathLength, kClearance, kWaypoints, kSmoothness, kTransit})
    EXPECT_TRUE(std::isnan(runFigures()[f].compute(in))) << runFigures()[f].label;
  EXPECT_EQ(runFigures()[kPlanTime].compute(in), 0.25);  // planning took its time all the same
}

TEST(PathMetrics, HandCheckedValues) {
  collision::ObstacleWorld world;
  collision::Obstacle o;
  o.type = "circle";
  o.circles.push_back({{1.5, 2.0}, 0.5});
  world.add(o);
  // L-shaped path: segment (0,0)-(3,0) is 2 - 0.5 = 1.5 from the disc, (3,0)-(3,4) is 1.5 - 0.5 = 1.0.
  const PathMetrics m = computePathMetrics({{0, 0}, {3, 0}, {3, 4}}, &world);
  EXPECT_DOUBLE_EQ(m.length, 7.0);
  EXPECT_EQ(m.waypoints, 3u);
  EXPECT_NEAR(m.smoothness, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(m.clearance, 1.0, 1e-6);
  // The minimum lies inside a segment, not at a vertex: (0,2.6)-(3,2.6) passes 0.6 - 0.5 = 0.1 above.
  EXPECT_NEAR(computePathMetrics({{0, 2.6}, {3, 2.6}}, &world).clearance, 0.1, 1e-6);
  // Zig-zag: +90 then -90 degrees -> pi in total; a repeated vertex adds nothing.
  EXPECT_NEAR(computePathMetrics({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {2, 1}}, nullptr).smoothness, std::numbers::pi,
              1e-12);
  // Through the disc: the deepest sample is the centre line, 0.5 inside.
  EXPECT_NEAR(computePathMetrics({{0, 2}, {3, 2}}, &world).clearance, -0.5, 1e-9);
  // No obstacles: infinite clearance.
  EXPECT_TRUE(std::isinf(computePathMetrics({{0, 0}, {1, 1}}, nullptr).clearance));
  EXPECT_EQ(computePathMetrics({}, &world).waypoints, 0u);
}

}  // namespace
}  // namespace swarmform::sim
