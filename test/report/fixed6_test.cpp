// fixed6 (the CSV number format) must give exactly printf("%.6f")'s characters, with negative zero
// printed as "0.000000": the outputs' bytes (and the golden hashes) depend on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "report/outputs.h"

namespace swarmform::report {
using namespace swarmform::core;
using namespace swarmform::sim;
namespace {

std::string printf6(double v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

TEST(Fixed6, HandCheckedValues) {
  EXPECT_EQ(fixed6(0.0), "0.000000");
  EXPECT_EQ(fixed6(-0.0), "0.000000");
  EXPECT_EQ(fixed6(-0.0000004), "0.000000");  // rounds to -0.000000: printed without the sign
  EXPECT_EQ(fixed6(-0.0000006), "-0.000001");
  EXPECT_EQ(fixed6(1.5), "1.500000");
  EXPECT_EQ(fixed6(0.0078125), "0.007812");  // an exact tie (2^-7): round half to even, as printf
  EXPECT_EQ(fixed6(0.0234375), "0.023438");  // 3 * 2^-7: the other way
  EXPECT_EQ(fixed6(123456.0000005), "123456.000001");
  EXPECT_EQ(fixed6(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(fixed6(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(fixed6(std::nan("")), "nan");
  EXPECT_EQ(fixed6(1e300).size(), 301u + 7u);  // longer than any small buffer
}

TEST(Fixed6, SameCharactersAsPrintfOnRandomValues) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp(-30, 60);
  for (int k = 0; k < 200000; ++k) {
    const double v = std::ldexp(mant(rng), exp(rng));
    std::string want = printf6(v);
    if (want.find_first_not_of("-0.") == std::string::npos && want[0] == '-') want.erase(0, 1);
    ASSERT_EQ(fixed6(v), want) << "v = " << v;
  }
}

}  // namespace
}  // namespace swarmform::report
