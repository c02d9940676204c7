// core::KeyedDraws: the counter-based draws of the uncertainty models (docs/uncertainty.md).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace swarmform::core {
namespace {

TEST(KeyedDraws, GaussianHasMeanZeroAndDeviationOne) {
  // 200000 draws over many keys: the standard error of the mean is 1 / sqrt(2e5) = 0.0022, of the
  // deviation about 1 / sqrt(4e5) = 0.0016; 0.01 is > 4 standard errors.
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n / 4; ++k) {
    KeyedDraws d(streamSeed(7, Stream::kSensing), static_cast<std::uint64_t>(k), 3);
    for (int m = 0; m < 4; ++m) {
      const double g = d.gaussian();
      sum += g, sum2 += g * g;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sd, 1.0, 0.01);
}

TEST(KeyedDraws, UniformIsInTheUnitIntervalWithMeanOneHalf) {
  double sum = 0.0;
  const int n = 100000;
  KeyedDraws d(1, 2, 3);
  for (int k = 0; k < n; ++k) {
    const double u = d.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);  // sd of the mean = sqrt(1/12 / 1e5) = 0.0009
}

TEST(KeyedDraws, SameKeysSameNumbersOtherKeysOthers) {
  KeyedDraws a(11, 5, 6), b(11, 5, 6), c(11, 5, 7), e(11, 6, 6), f(12, 5, 6);
  const std::uint64_t x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, e.next());
  EXPECT_NE(x, f.next());
  EXPECT_NE(a.next(), x);  // a sequence, not one value
}

}  // namespace
}  // namespace swarmform::core
