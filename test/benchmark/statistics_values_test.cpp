// The bench's statistics (benchmark/statistics.h) on small cases worked by hand; the comparison with
// SciPy on more data is benchmark.statistics_scipy (statistics_scipy_test.py).
#include "benchmark/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmform::benchmark {
namespace {

TEST(Statistics, WilsonIntervalsByHand) {
  // 0/5: the lower end is 0 and the upper z^2 / (n + z^2) = 3.84146 / 8.84146 = 0.434482.
  const Interval none = wilsonInterval(0, 5);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.434482465, 1e-9);
  // 5/5 mirrors it; 3/5: centre (0.6 + 0.384146) / 1.768292 = 0.556546, half-width
  // 1.959964 / 1.768292 * sqrt(0.048 + 0.038415) = 0.325910 -> [0.230724, 0.882379].
  const Interval all = wilsonInterval(5, 5);
  EXPECT_NEAR(all.lo, 1.0 - 0.434482465, 1e-9);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  const Interval three = wilsonInterval(3, 5);
  EXPECT_NEAR(three.lo, 0.230724281, 1e-8);
  EXPECT_NEAR(three.hi, 0.882379226, 1e-8);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).lo));
}

TEST(Statistics, FisherExactByHand) {
  // Margins 5/5 and 4/6: P(x) = C(5, x) C(5, 4 - x) / C(10, 4) = 5, 50, 100, 50, 5 (/210) for x = 0..4.
  // Seen x = 3 (P 50/210): the tables no more likely are x = 0, 1, 3, 4 -> 110/210.
  EXPECT_NEAR(fisherExactTwoSided(3, 2, 1, 4), 110.0 / 210.0, 1e-12);
  // 5/5 against 0/5: only the two extreme tables, each 1 / C(10, 5) -> 2/252.
  EXPECT_NEAR(fisherExactTwoSided(5, 0, 0, 5), 2.0 / 252.0, 1e-12);
  EXPECT_NEAR(fisherExactTwoSided(2, 3, 2, 3), 1.0, 1e-12);  // the most likely table
  EXPECT_DOUBLE_EQ(fisherExactTwoSided(0, 5, 0, 5), 1.0);  // no success anywhere: nothing to tell
}

TEST(Statistics, MannWhitneyByHand) {
  // Fully separated 5 vs 5, no ties: U1 = 0, exact p = 2 P(U >= 25) = 2 / C(10, 5) = 2/252.
  const MannWhitney sep = mannWhitneyU({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_TRUE(sep.exact);
  EXPECT_DOUBLE_EQ(sep.u1, 0.0);
  EXPECT_NEAR(sep.p, 2.0 / 252.0, 1e-12);
  // 3 vs 1 interleaved: ranks x {1, 3, 4}, y {2}: U1 = 8 - 6 = 2; U = max(2, 1) = 2, and of the 4
  // placements of y's rank, U >= 2 in 2 -> p = 2 * 2/4 = 1.
  EXPECT_DOUBLE_EQ(mannWhitneyU({1, 3, 4}, {2}).p, 1.0);
  // A tie: x {1, 2}, y {2, 3}: mid-ranks 1, 2.5 | 2.5, 4; U1 = 3.5 - 3 = 0.5, U = 3.5; the normal
  // approximation with sd = sqrt(4/12 (5 - 6/12)) = 1.224745, z = (3.5 - 2 - 0.5) / sd = 0.816497,
  // p = 2 * 0.207108 = 0.414216.
  const MannWhitney tie = mannWhitneyU({1, 2}, {2, 3});
  EXPECT_FALSE(tie.exact);
  EXPECT_DOUBLE_EQ(tie.u1, 0.5);
  EXPECT_NEAR(tie.p, 0.4142161782, 1e-9);
  EXPECT_DOUBLE_EQ(mannWhitneyU({4, 4, 4}, {4, 4}).p, 1.0);  // all tied
  EXPECT_TRUE(std::isnan(mannWhitneyU({}, {1.0}).p));
}

TEST(Statistics, HolmByHand) {
  // Ascending 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> running max 0.06.
  const std::vector<double> adj = holmAdjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_NEAR(adj[0], 0.03, 1e-15);
  EXPECT_NEAR(adj[1], 0.06, 1e-15);
  EXPECT_NEAR(adj[2], 0.06, 1e-15);
  EXPECT_NEAR(adj[3], 0.02, 1e-15);
  // Capped at 1; NaN stays NaN and does not count in m (so 0.3 x 2 = 0.6).
  const std::vector<double> capped = holmAdjust({0.6, std::nan(""), 0.3});
  EXPECT_DOUBLE_EQ(capped[0], 0.6);
  EXPECT_TRUE(std::isnan(capped[1]));
  EXPECT_DOUBLE_EQ(capped[2], 0.6);
}

TEST(Statistics, BootstrapIsSeededAndBracketsTheMedian) {
  const std::vector<double> x{3.1, 0.4, 8.8, 1.7, 5.5, 2.2, 9.9, 4.6, 7.3, 6.0, 0.9};
  const Interval a = bootstrapMedianInterval(x, 7), b = bootstrapMedianInterval(x, 7);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 4.6);  // the sample median
  EXPECT_GT(a.hi, 4.6);
  EXPECT_GE(a.lo, 0.4);
  EXPECT_LE(a.hi, 9.9);
  // One value, or equal values: the interval is that value.
  const Interval one = bootstrapMedianInterval({2.5, std::nan("")}, 1);
  EXPECT_DOUBLE_EQ(one.lo, 2.5);
  EXPECT_DOUBLE_EQ(one.hi, 2.5);
  EXPECT_TRUE(std::isnan(bootstrapMedianInterval({}, 1).lo));
}

}  // namespace
}  // namespace swarmform::benchmark
