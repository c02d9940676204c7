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
