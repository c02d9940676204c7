#include "core/param_spec.h"

#include <gtest/gtest.h>

#include <limits>

namespace swarmform::core {
namespace {

TEST(ParamSpec, RangeTextAndMembership) {
  ParamSpec p{"x", ParamKind::kReal, "1", 0, 2, {}, "d", "m"};
  EXPECT_EQ(rangeText(p), "[0, 2]");
  EXPECT_TRUE(inRange(p, 0.0));
  EXPECT_TRUE(inRange(p, 2.0));
  EXPECT_FALSE(inRange(p, 2.5));
  EXPECT_FALSE(inRange(p, -0.1));
  p.min_exclusive = true;
  EXPECT_EQ(rangeText(p), "(0, 2]");
  EXPECT_FALSE(inRange(p, 0.0));
  EXPECT_TRUE(inRange(p, 1e-9));
  p.max = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rangeText(p), "(0, inf]");
  p.kind = ParamKind::kInt;
  p.min = 1;
  p.max = 1e9;
  p.min_exclusive = false;
  EXPECT_EQ(rangeText(p), "[1, 1e+09]");
}

TEST(ParamSpec, KindsWithoutARange) {
  ParamSpec e{"conn", ParamKind::kEnum, "8", 0, 0, {"4", "8"}, "d", ""};
  EXPECT_EQ(rangeText(e), "4|8");
  EXPECT_TRUE(inRange(e, 99.0));
  EXPECT_FALSE(hasRange(e));
  e.kind = ParamKind::kBool;
  EXPECT_EQ(rangeText(e), "true|false");
  for (ParamKind k : {ParamKind::kPoint, ParamKind::kPoints, ParamKind::kList, ParamKind::kText}) {
    e.kind = k;
    EXPECT_EQ(rangeText(e), "");
    EXPECT_FALSE(hasRange(e));
  }
  EXPECT_STREQ(kindName(ParamKind::kReal), "real");
  EXPECT_STREQ(kindName(ParamKind::kPoint), "point");
  EXPECT_STREQ(kindName(ParamKind::kText), "text");
}

}  // namespace
}  // namespace swarmform::core
