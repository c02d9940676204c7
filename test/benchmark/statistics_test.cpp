// Summary statistics on skewed data. Symmetric samples cannot tell a median from a mean, or the
// first quartile from a mirrored third, so every statistic here is checked on a skewed sample whose
// mean, midrange and mirrored quartiles all differ from the right answer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_tables.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

TEST(SummaryStatistics, SkewedOddSample) {
  // Sorted 1, 2, 4, 8, 100 (n = 5, h = 4p): q1 = x[1] = 2, median = x[2] = 4, q3 = x[3] = 8.
  // Mean 23, midrange 50.5: a mean, a midrange or swapped quartiles all give other numbers.
  const FigureSummary f = summariseValues({100, 4, kNaN, 1, 8, 2});
  EXPECT_EQ(f.n, 5u);
  EXPECT_DOUBLE_EQ(f.q1, 2.0);
  EXPECT_DOUBLE_EQ(f.median, 4.0);
  EXPECT_DOUBLE_EQ(f.q3, 8.0);
  EXPECT_DOUBLE_EQ(f.iqr(), 6.0);
}

TEST(SummaryStatistics, SkewedEvenSampleInterpolates) {
  // Sorted 0, 0, 1, 10 (h = 3p): q1 at h 0.75 = 0, median at 1.5 = 0.5, q3 at 2.25 = 1 + 0.25 * 9.
  const FigureSummary f = summariseValues({10, 0, 1, 0});
  EXPECT_EQ(f.n, 4u);
  EXPECT_DOUBLE_EQ(f.q1, 0.0);
  EXPECT_DOUBLE_EQ(f.median, 0.5);
  EXPECT_DOUBLE_EQ(f.q3, 3.25);
  EXPECT_DOUBLE_EQ(f.iqr(), 3.25);
  // Two values: the median is their midpoint, the quartiles a quarter of the way in from each end.
  const FigureSummary two = summariseValues({3, 1});
  EXPECT_DOUBLE_EQ(two.median, 2.0);
  EXPECT_DOUBLE_EQ(two.q1, 1.5);
  EXPECT_DOUBLE_EQ(two.q3, 2.5);
}

TEST(SummaryStatistics, SummaryRowsUseTheSkewedMedianAndRate) {
  BenchConfig c;
  c.name = "skew";
  c.file = "skew.yaml";
  c.seeds = {1, 2, 3};
  BenchScenario s;
  s.name = "only";
  s.file = "only.yaml";
  s.time_limit_s = 10;
  s.success.within_s = 10;
  c.scenarios = {s};
  BenchPlanner p;
  p.id = "astar";
  p.type = "grid_astar";
  c.planners = {p};
  std::vector<RunRow> rows;
  const double lengths[] = {10.0, 11.0, 40.0};  // median 11, mean 20.33
  for (const RunSpec& spec : enumerateRuns(c)) {
    RunRow r = blankRow(c, spec);
    r.plan_status = "exact";
    r.fig[kPathLength] = lengths[spec.index];
    r.success = spec.index == 2;  // one of three
    rows.push_back(r);
  }
  const std::vector<SummaryRow> summary = summarise(c, rows);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].runs, 3u);
  EXPECT_EQ(summary[0].successes, 1u);
  EXPECT_DOUBLE_EQ(summary[0].success_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(summary[0].fig[kPathLength].median, 11.0);
  EXPECT_DOUBLE_EQ(summary[0].fig[kPathLength].q1, 10.5);
  EXPECT_DOUBLE_EQ(summary[0].fig[kPathLength].q3, 25.5);

  // The CSV carries the same median and IQR.
  const fs::path dir = fs::temp_directory_path() / ("swarmform_stats_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path csv = dir / "summary.csv";
  writeSummaryCsv(csv.string(), summary);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  auto cell = [](const std::string& text, std::size_t k) {
    std::stringstream ss(text);
    std::string v;
    for (std::size_t i = 0; i <= k; ++i) std::getline(ss, v, ',');
    return v;
  };
  std::size_t col = 0;
  {
    std::stringstream ss(header);
    std::string name;
    for (std::size_t i = 0; std::getline(ss, name, ','); ++i)
      if (name == "path_length_m_median") col = i;
  }
  ASSERT_GT(col, 0u) << header;
  EXPECT_EQ(cell(line, col), "11");
  EXPECT_EQ(cell(line, col + 1), "15");  // IQR 25.5 - 10.5
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::benchmark
