// core::parseFiniteNumber: the whole-string strtod rule shared by planner parameters, bench
// configs, MovingAI scenarios and `swarmform score` CSVs.
#include "core/parse_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace swarmform::core {
namespace {

// The parsed value, or the sentinel 12345 when the text is refused (out must stay untouched).
double parsed(const std::string& text, bool expect_ok) {
  double v = 12345.0;
  EXPECT_EQ(parseFiniteNumber(text, v), expect_ok) << "'" << text << "'";
  return v;
}

TEST(ParseFiniteNumber, AcceptedForms) {
  EXPECT_EQ(parsed("0", true), 0.0);
  EXPECT_EQ(parsed("1.5", true), 1.5);
  EXPECT_EQ(parsed("-2.25", true), -2.25);
  EXPECT_EQ(parsed("+.5", true), 0.5);
  EXPECT_EQ(parsed("3.", true), 3.0);
  EXPECT_EQ(parsed("1e3", true), 1000.0);
  EXPECT_EQ(parsed("2.5E-2", true), 0.025);
  EXPECT_EQ(parsed("0x1p3", true), 8.0);  // strtod reads hex floats
  EXPECT_EQ(parsed("1e308", true), 1e308);
  EXPECT_EQ(parsed("2.2250738585072014e-308", true), 2.2250738585072014e-308);  // smallest normal
  const double neg_zero = parsed("-0", true);
  EXPECT_EQ(neg_zero, 0.0);
  EXPECT_TRUE(std::signbit(neg_zero));
}

TEST(ParseFiniteNumber, LeadingWhiteSpaceIsAcceptedTrailingIsNot) {
  EXPECT_EQ(parsed(" 1.5", true), 1.5);
  EXPECT_EQ(parsed("\t\n2", true), 2.0);
  parsed("1.5 ", false);
  parsed("1.5\n", false);
  parsed(" ", false);
}

TEST(ParseFiniteNumber, EmptyAndTrailingGarbageAreRefused) {
  parsed("", false);
  parsed("1.5x", false);
  parsed("1,5", false);  // C locale: ',' is not a decimal point
  parsed("1e", false);
  parsed("0x", false);
  parsed(".", false);
  parsed("-", false);
  parsed("abc", false);
  parsed("1 2", false);
  parsed(std::string("1\0"
                     "2",
                     3),
         false);  // an embedded NUL stops strtod early
}

TEST(ParseFiniteNumber, InfNanOverflowAndUnderflowAreRefused) {
  for (const char* s : {"inf", "-inf", "INF", "infinity", "nan", "NaN", "nan(1)"}) parsed(s, false);
  parsed("1e309", false);  // overflow (ERANGE, inf)
  parsed("-1.8e308", false);
  parsed("1e-400", false);  // underflow to 0 (ERANGE)
  parsed("1e-310", false);  // subnormal result: glibc reports ERANGE too
}

}  // namespace
}  // namespace swarmform::core
