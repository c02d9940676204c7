// A run's CSV outputs: the same seed gives the same bytes, and metrics.csv has the documented columns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "report/outputs.h"
#include "sim/metric_table.h"
#include "sim/scenario.h"
#include "sim/sim_fixtures.h"
#include "sim/simulation.h"

namespace swarmform::report {
using namespace swarmform::sim;
namespace {

class RunOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::tempDir("run_outputs");
    base = test::minimalScenario(dir);
  }
  Scenario load() { return loadScenarioFromString(base, "mini.yaml", dir.string(), {}); }
  std::filesystem::path dir;
  std::string base;
};

TEST_F(RunOutputsTest, SameSeedSameBytes) {
  const Scenario s = load();
  const RunResult a = runScenario(s), b = runScenario(s);
  EXPECT_EQ(a.record_pos, b.record_pos);
  EXPECT_EQ(a.record_vel, b.record_vel);
  ASSERT_EQ(a.metrics.size(), 11u);  // t = 0, 0.1, ..., 1.0
  EXPECT_DOUBLE_EQ(a.metrics.back().t, 1.0);
  const std::filesystem::path da = dir / "run_a", db = dir / "run_b";
  OutputOptions no_fig;
  no_fig.figures = false;
  writeRunOutputs(da.string(), s, a, no_fig);
  writeRunOutputs(db.string(), s, b, no_fig);
  for (const char* f : {"metrics.csv", "trajectories.csv", "path.csv"}) {
    std::ifstream fa(da / f, std::ios::binary), fb(db / f, std::ios::binary);
    const std::string ta((std::istreambuf_iterator<char>(fa)), {}), tb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_FALSE(ta.empty());
    EXPECT_EQ(ta, tb) << f;
  }
  std::ifstream m(da / "metrics.csv");
  std::string header;
  std::getline(m, header);
  EXPECT_EQ(header, "t,coverage,entering,uniformity,polarisation,min_separation");
}

// The metrics figure's crossings are summary.json's t_enter95_s / t_cover95_s, the same value and the
// rounding `run` prints: a crossing between two recorded rows (every 10 steps) is not moved to the row.
TEST_F(RunOutputsTest, MetricsFigureStatesSummaryCrossingTimes) {
  const Scenario s = load();
  RunResult r = runScenario(s);
  r.summary.t_enter95_s = 0.537;  // between the rows at 0.5 and 0.6
  r.summary.t_cover95_s.reset();
  const FigureData fig = runFigureData(s, r);
  ASSERT_TRUE(fig.crossings_given);
  EXPECT_EQ(fig.crossing95[kStepEntering], std::optional<double>(0.537));
  EXPECT_FALSE(fig.crossing95[kStepCoverage].has_value());
  EXPECT_EQ(rateLegendLabel(fig, kStepEntering), "entering rate (>= 0.95 at 0.54 s)");
  EXPECT_EQ(rateLegendLabel(fig, kStepCoverage), "coverage rate (never >= 0.95)");
  const nlohmann::json j = nlohmann::json::parse(summaryJson(s, r));
  EXPECT_DOUBLE_EQ(j["t_enter95_s"].get<double>(), 0.537);
}

// metrics.csv's columns and summary.json's metric fields are the metric tables' (sim/metric_table.h).
TEST_F(RunOutputsTest, MetricColumnsAndFieldsComeFromTheTables) {
  const Scenario s = load();
  const RunResult r = runScenario(s);
  const std::filesystem::path d = dir / "run_table";
  OutputOptions no_fig;
  no_fig.figures = false;
  writeRunOutputs(d.string(), s, r, no_fig);
  std::ifstream m(d / "metrics.csv");
  std::string header, row;
  std::getline(m, header);
  std::getline(m, row);
  std::string expected = "t";
  for (const StepMetricInfo& info : stepMetrics()) expected += std::string(",") + info.column;
  EXPECT_EQ(header, expected);
  // The first row holds each metric's value of the first state, in the table's column order.
  std::string want = fixed6(r.metrics[0].t);
  for (const StepMetricInfo& info : stepMetrics()) {
    want += ',';
    want += fixed6(r.metrics[0].*info.value);
  }
  EXPECT_EQ(row, want);

  const nlohmann::json j = nlohmann::json::parse(summaryJson(s, r));
  RunFigureInputs in(s, r);
  for (const RunFigureInfo& info : runFigures()) {
    if (!info.summary_key) continue;
    const nlohmann::json::json_pointer key(info.summary_key);
    ASSERT_TRUE(j.contains(key)) << info.summary_key;
    const double v = info.compute(in);
    if (!std::isfinite(v))
      EXPECT_TRUE(j[key].is_null()) << info.summary_key;
    else if (info.kind == FigureKind::kInteger)
      EXPECT_EQ(j[key].get<std::uint64_t>(), static_cast<std::uint64_t>(v)) << info.summary_key;
    else
      EXPECT_NEAR(j[key].get<double>(), v, 1e-6) << info.summary_key;
  }
  EXPECT_EQ(j["final"].size(), 4u);  // coverage, entering, uniformity, polarisation
}

}  // namespace
}  // namespace swarmform::report
