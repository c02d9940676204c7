// Box-plot statistics on a skewed sample: the median, quartiles and whiskers must differ from what a
// mean, a midrange or mirrored quartiles would give.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "report/plot.h"

namespace swarmform::report {
namespace {

TEST(BoxStatsSkewed, QuartilesMedianAndWhiskers) {
  // Sorted 1, 2, 4, 8, 9, 30 (n = 6, h = 5p): q1 at 1.25 = 2 + 0.25 * 2 = 2.5; median at 2.5 = 6;
  // q3 at 3.75 = 8 + 0.75 = 8.75. IQR 6.25, fences [-6.875, 18.125]: 30 is an outlier, the upper
  // whisker stops at 9, the lower at 1. Mean 9: not the median.
  const BoxStats s = boxStats({30, 8, 1, 9, 2, 4});
  EXPECT_EQ(s.n, 6u);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 30.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 6.0);
  EXPECT_DOUBLE_EQ(s.q3, 8.75);
  EXPECT_DOUBLE_EQ(s.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_hi, 9.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{30}));
}

TEST(BoxStatsSkewed, FencesAreOneAndAHalfIqr) {
  // Sorted 1..8, 15 (n = 9, h = 8p): q1 = 3, q3 = 7, IQR 4, fences [-3, 13]: 15 is an outlier (it
  // would not be with fences at 3 IQR, 19), the upper whisker stops at 8.
  const BoxStats s = boxStats({15, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(s.q1, 3.0);
  EXPECT_DOUBLE_EQ(s.q3, 7.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{15}));
  EXPECT_DOUBLE_EQ(s.whisker_hi, 8.0);
  // Low side: sorted -5, 1..8 gives q1 = 2, q3 = 6, lower fence 2 - 6 = -4: -5 is an outlier.
  const BoxStats l = boxStats({-5, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(l.q1, 2.0);
  EXPECT_EQ(l.outliers, (std::vector<double>{-5}));
  EXPECT_DOUBLE_EQ(l.whisker_lo, 1.0);
}

TEST(BoxStatsSkewed, QuantileAtTheEnds) {
  const std::vector<double> v{1, 2, 10};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 6.0);  // h = 1.5: 2 + 0.5 * 8
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.5);  // h = 0.5
}

}  // namespace
}  // namespace swarmform::report
