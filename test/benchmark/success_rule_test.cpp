// The benchmark's success rule and transit time, judged on hand-made runs (no simulation): each case
// sits one step on either side of a threshold, so a rule that drops a condition, or moves a limit
// by one, gives a different verdict somewhere.
#include <gtest/gtest.h>

#include <cmath>

#include "benchmark/run_pipeline.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::benchmark {
namespace {

using core::Vec2;

struct Case {
  BenchScenario bs;
  sim::Scenario s;
  sim::RunResult rr;
};

// Two agents flying to the goal (40, 40), r_sense 2.5, recorded at t = 0, 1, ..., 12. The centroid
// is 2.6 m from the goal at t = 2 (outside r_sense), 2.4 m at t = 3 (inside), 1 m from t = 4 on.
// entering reaches 0.95 at t = 4 (t_enter95 = 4), coverage 0.9 at t = 6 and 0.95 at t = 8.
// Rule: entering >= 0.95 and coverage >= 0.9 by 10 s, at most 2 collisions; the run had 2.
Case baseCase() {
  Case c;
  c.bs.name = "hand";
  c.bs.success.entering = 0.95;
  c.bs.success.coverage = 0.9;
  c.bs.success.within_s = 10.0;
  c.bs.success.max_collisions = 2;
  c.s.goal = {40, 40};
  c.s.agents.r_sense = 2.5;
  c.s.duration = 12.0;
  c.rr.plan.status = planners::PlanStatus::kExact;
  c.rr.plan.path = {{10, 10}, {40, 40}};
  c.rr.n = 2;
  const Vec2 dir = Vec2{1, 1} / std::sqrt(2.0);
  for (int k = 0; k <= 12; ++k) {
    const double t = k;
    const double d = k == 0 ? 40.0 : k == 1 ? 10.0 : k == 2 ? 2.6 : k == 3 ? 2.4 : 1.0;
    const Vec2 centroid = c.s.goal - dir * d;
    c.rr.record_t.push_back(t);
    // The two agents sit symmetrically about the centroid, 3 m apart (each beyond r_sense alone).
    c.rr.record_pos.push_back(centroid + Vec2{-1.5, 0});
    c.rr.record_pos.push_back(centroid + Vec2{1.5, 0});
    sim::MetricsRow m;
    m.t = t;
    m.entering = k >= 4 ? 0.95 : 0.1 * k;
    m.coverage = k >= 8 ? 0.95 : k >= 6 ? 0.9 : 0.05 * k;
    c.rr.metrics.push_back(m);
  }
  c.rr.summary.t_enter95_s = 4.0;
  c.rr.summary.t_cover95_s = 8.0;
  c.rr.summary.collisions = 2;
  return c;
}

RunRow judge(const Case& c) {
  RunRow row;
  fillRow(c.bs, c.s, c.rr, row);
  return row;
}

TEST(SuccessRule, AllConditionsMetIsASuccess) { EXPECT_TRUE(judge(baseCase()).success); }

TEST(SuccessRule, CollisionLimitIsInclusiveAndEnforced) {
  Case c = baseCase();
  c.rr.summary.collisions = 3;  // one over the limit
  EXPECT_FALSE(judge(c).success);
  c.rr.summary.collisions = 0;
  EXPECT_TRUE(judge(c).success);
  c.bs.success.max_collisions = 0;
  EXPECT_TRUE(judge(c).success);
  c.rr.summary.collisions = 1;
  EXPECT_FALSE(judge(c).success);
  c.bs.success.max_collisions.reset();  // no limit
  c.rr.summary.collisions = 1000;
  EXPECT_TRUE(judge(c).success);
}

TEST(SuccessRule, CoverageMustBeReached) {
  Case c = baseCase();
  for (sim::MetricsRow& m : c.rr.metrics) m.coverage = std::min(m.coverage, 0.85);
  c.rr.summary.t_cover95_s.reset();
  EXPECT_FALSE(judge(c).success);
  c.bs.success.coverage.reset();  // no coverage condition: entering alone decides
  EXPECT_TRUE(judge(c).success);
}

TEST(SuccessRule, ThresholdsMustBeReachedWithinTheWindow) {
  Case c = baseCase();
  c.bs.success.within_s = 5.0;  // entering by 4 s, coverage 0.9 only at 6 s
  EXPECT_FALSE(judge(c).success);
  c.bs.success.within_s = 6.0;  // exactly at the window's end counts
  EXPECT_TRUE(judge(c).success);
  c.bs.success.within_s = 3.0;  // entering (t_enter95 = 4 s) too late as well
  c.bs.success.coverage.reset();
  EXPECT_FALSE(judge(c).success);
}

TEST(SuccessRule, TheExact95TimesDecideAt095) {
  Case c = baseCase();
  c.bs.success.coverage = 0.95;
  c.bs.success.within_s = 10.0;
  EXPECT_TRUE(judge(c).success);  // t_cover95 = 8
  c.rr.summary.t_cover95_s = 10.5;
  EXPECT_FALSE(judge(c).success);
  c.rr.summary.t_cover95_s.reset();
  EXPECT_FALSE(judge(c).success);
}

TEST(SuccessRule, AnEnteringThresholdOtherThan095UsesTheRecordedRows) {
  Case c = baseCase();
  c.bs.success.entering = 0.3;  // rows: 0.3 at t = 3
  c.bs.success.coverage.reset();
  c.bs.success.within_s = 3.0;
  c.rr.summary.t_enter95_s.reset();  // the 0.95 time must not matter here
  EXPECT_TRUE(judge(c).success);
  c.bs.success.within_s = 2.0;
  EXPECT_FALSE(judge(c).success);
}

TEST(SuccessRule, NoPlanOrACancelledRunIsNeverASuccess) {
  Case c = baseCase();
  c.rr.summary.cancelled = true;
  EXPECT_FALSE(judge(c).success);
  c = baseCase();
  c.rr.plan.status = planners::PlanStatus::kNoPath;
  c.rr.plan.path.clear();
  EXPECT_FALSE(judge(c).success);
}

TEST(TransitTime, FirstRecordedTimeTheCentroidIsWithinRSense) {
  const Case c = baseCase();
  const RunRow row = judge(c);
  // 2.6 m at t = 2 is outside r_sense 2.5; 2.4 m at t = 3 is inside.
  EXPECT_DOUBLE_EQ(row.fig[kTransit], 3.0);
  Case wide = baseCase();
  wide.s.agents.r_sense = 2.7;
  EXPECT_DOUBLE_EQ(judge(wide).fig[kTransit], 2.0);
  Case narrow = baseCase();
  narrow.s.agents.r_sense = 1.0;  // exactly 1 m from t = 4: the boundary counts
  EXPECT_DOUBLE_EQ(judge(narrow).fig[kTransit], 4.0);
  Case never = baseCase();
  never.s.agents.r_sense = 0.5;
  EXPECT_TRUE(std::isnan(judge(never).fig[kTransit]));
  Case unplanned = baseCase();
  unplanned.rr.plan.status = planners::PlanStatus::kTimeout;
  unplanned.rr.plan.path.clear();
  EXPECT_TRUE(std::isnan(judge(unplanned).fig[kTransit]));
}

TEST(TransitTime, UsesTheCentroidNotAnyOneAgent) {
  Case c = baseCase();
  // At t = 1 one agent is already at the goal while the centroid is 10 m away.
  c.rr.record_pos[2] = c.s.goal;
  c.rr.record_pos[3] = c.s.goal - Vec2{1, 1} / std::sqrt(2.0) * 20.0;
  EXPECT_DOUBLE_EQ(judge(c).fig[kTransit], 3.0);
}

TEST(RunFigures, CopiesTheSummary) {
  Case c = baseCase();
  c.rr.summary.final_coverage = 0.93;
  c.rr.summary.min_separation_m = 0.41;
  const RunRow row = judge(c);
  EXPECT_DOUBLE_EQ(row.fig[kTEnter95], 4.0);
  EXPECT_DOUBLE_EQ(row.fig[kTCover95], 8.0);
  EXPECT_DOUBLE_EQ(row.fig[kCollisions], 2.0);
  EXPECT_DOUBLE_EQ(row.fig[kFinalCoverage], 0.93);
  EXPECT_DOUBLE_EQ(row.fig[kMinSeparation], 0.41);
  EXPECT_DOUBLE_EQ(row.fig[kPathLength], std::sqrt(2.0) * 30.0);
  EXPECT_EQ(row.plan_status, "exact");
}

}  // namespace
}  // namespace swarmform::benchmark
