// The shared text forms of the CSV and table writers.
#include "core/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarmform::core {
namespace {

TEST(Csv, FieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(csvField("plain"), "plain");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}

TEST(Csv, SplitReadsBackWhatFieldWrote) {
  const std::vector<std::string> fields = {"a", "", "b,c", "q\"uote", "x;y"};
  std::vector<std::string> quoted;
  for (const auto& f : fields) quoted.push_back(csvField(f));
  std::vector<std::string> back;
  ASSERT_TRUE(splitCsvLine(joined(quoted, ","), back));
  EXPECT_EQ(back, fields);
  // A trailing '\r' (CRLF file) is dropped; an open quote is reported.
  ASSERT_TRUE(splitCsvLine("1,2\r", back));
  EXPECT_EQ(back, (std::vector<std::string>{"1", "2"}));
  EXPECT_FALSE(splitCsvLine("1,\"open", back));
  ASSERT_TRUE(splitCsvLine("", back));
  EXPECT_EQ(back, std::vector<std::string>{""});
}

TEST(Csv, Joined) {
  EXPECT_EQ(joined({}, ", "), "");
  EXPECT_EQ(joined({"a"}, ", "), "a");
  EXPECT_EQ(joined({"a", "b", "c"}, " / "), "a / b / c");
}

TEST(Csv, NumbersWithNineSignificantDigits) {
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(formatNumber(2.0), "2");
  EXPECT_EQ(formatNumber(1e-12), "1e-12");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(Csv, FixedDecimalsAsPrintf) {
  auto fixed = [](double v, int d) {
    std::string s;
    appendFixed(s, v, d);
    return s;
  };
  EXPECT_EQ(fixed(1.5, 6), "1.500000");
  EXPECT_EQ(fixed(-1e-9, 6), "0.000000");  // no "-0.000000"
  EXPECT_EQ(fixed(-0.25, 2), "-0.25");
  EXPECT_EQ(fixed(2.0, 0), "2");
  EXPECT_EQ(fixed(1e300, 1).size(), 303u);  // past the small buffer
  EXPECT_EQ(fixed(std::nan(""), 6), "nan");
  EXPECT_EQ(fixed(-std::numeric_limits<double>::infinity(), 6), "-inf");
  std::string s = "x=";
  appendFixed(s, 0.125, 3);
  EXPECT_EQ(s, "x=0.125");
}

}  // namespace
}  // namespace swarmform::core
