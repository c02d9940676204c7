// A run's CSV outputs: the same seed gives the same bytes, and metrics.csv has the documented columns.
#include "report/outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/sim_fixtures.h"
#include "sim/scenario.h"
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

}  // namespace
}  // namespace swarmform::report
