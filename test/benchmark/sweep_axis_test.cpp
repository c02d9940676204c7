// Sweep axes (`sweep:` in the bench config, docs/bench.md "Sweep axes").
#include "benchmark/sweep_axis.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_tables.h"
#include "core/error.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

fs::path setup(const std::string& name, const std::string& yaml) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_axis_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(std::string(SWARMFORM_TEST_DATA) + "/bench/tiny.yaml", dir / "tiny.yaml");
  std::ofstream(dir / "bench.yaml") << yaml;
  return dir;
}

const char* kBase = "seeds: [1]\nplanners: {a: straight}\nscenarios:\n  - file: tiny.yaml\n    set: {swarm.n: 5}\n";

TEST(SweepAxis, ExpandsEveryEntryPerValue) {
  const fs::path dir = setup("expand", std::string(kBase) +
                                           "sweep:\n  - {key: sensing.position_noise, values: [0, 0.1]}\n"
                                           "  - {key: communication.loss, values: [0.5]}\n");
  const BenchConfig c = loadBenchConfig((dir / "bench.yaml").string());
  ASSERT_EQ(c.scenarios.size(), 3u);  // 2 + 1 values
  EXPECT_EQ(c.scenarios[0].name, "tiny[sensing.position_noise=0]");
  EXPECT_EQ(c.scenarios[1].name, "tiny[sensing.position_noise=0.1]");
  EXPECT_EQ(c.scenarios[1].overrides, (std::vector<std::string>{"swarm.n=5", "sensing.position_noise=0.1"}));
  EXPECT_EQ(c.scenarios[2].base, "tiny");
  EXPECT_EQ(c.scenarios[2].axis_key, "communication.loss");
  EXPECT_EQ(c.scenarios[2].axis_value, "0.5");
  fs::remove_all(dir);
}

TEST(SweepAxis, BadAxesAreOneLineErrors) {
  for (const std::string& bad : {std::string("sweep: 3\n"), std::string("sweep:\n  - {key: a.b}\n"),
                                 std::string("sweep:\n  - {key: a.b, values: []}\n"),
                                 std::string("sweep:\n  - {key: a.b, values: [1], extra: 2}\n"),
                                 std::string("sweep:\n  - {key: a.b, values: [1, 1]}\n")}) {
    const fs::path dir = setup("bad", std::string(kBase) + bad);
    try {
      loadBenchConfig((dir / "bench.yaml").string());
      ADD_FAILURE() << "no error for " << bad;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("bench.yaml:"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
  }
}

TEST(SweepAxis, TableAgainstTheValues) {
  const fs::path dir = setup("table", std::string(kBase) + "sweep:\n  - {key: k.x, values: [0, 1]}\n");
  const BenchConfig c = loadBenchConfig((dir / "bench.yaml").string());
  std::vector<SummaryRow> rows(2);
  rows[0].scenario = "tiny[k.x=0]", rows[0].planner = "a", rows[0].runs = 4, rows[0].success_rate = 1.0;
  rows[1].scenario = "tiny[k.x=1]", rows[1].planner = "a", rows[1].runs = 4, rows[1].success_rate = 0.25;
  writeAxisReports(c, rows, dir.string(), {});
  std::ifstream in(dir / "axis.md");
  std::stringstream md;
  md << in.rdbuf();
  EXPECT_NE(md.str().find("| tiny | a | 100% | 25% |"), std::string::npos) << md.str();
  std::ifstream csv(dir / "axis.csv");
  std::stringstream cs;
  cs << csv.rdbuf();
  EXPECT_NE(cs.str().find("k.x,tiny,a,1,4,0.25,"), std::string::npos) << cs.str();
  // Without a sweep nothing is written.
  const fs::path plain = setup("plain", kBase);
  writeAxisReports(loadBenchConfig((plain / "bench.yaml").string()), rows, plain.string(), {});
  EXPECT_FALSE(fs::exists(plain / "axis.md"));
  fs::remove_all(dir);
  fs::remove_all(plain);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A robustness sweep writes one figure per axis and metric (success rate and t_enter95 against the
// swept value, every controller one line with its 95% band), not one per axis x controller x value:
// here 2 axes x 2 metrics = 4 files for 2 controllers x 5 axis values. Each names the parameter and
// its unit on x, the metric on y, n per line and the interval in the caption (the SVG's <desc> holds
// the drawn text).
TEST(SweepAxis, OneFigurePerAxisAndMetricWithUnitsNAndBands) {
  const std::string yaml =
      "seeds: [1, 2, 3]\nplanners: {a: straight}\nscenarios:\n  - {file: tiny.yaml, name: guided}\n"
      "  - {file: tiny.yaml, name: paper}\nsweep:\n"
      "  - {key: sensing.neighbour_noise, values: [0, 0.2, 0.1], unit: m}\n"
      "  - {key: communication.loss, values: [0, 0.5]}\n";
  const fs::path dir = setup("figures", yaml);
  const BenchConfig c = loadBenchConfig((dir / "bench.yaml").string());
  ASSERT_EQ(c.scenarios.size(), 10u);
  EXPECT_EQ(c.scenarios[0].axis_unit, "m");
  std::vector<RunRow> rows;
  for (const RunSpec& spec : enumerateRuns(c)) {
    RunRow r = blankRow(c, spec);
    r.plan_status = "exact";
    r.success = spec.seed != 3 || spec.scenario % 2 == 0;
    r.fig[kTEnter95] = 9.0 + 0.5 * static_cast<double>(spec.seed + spec.scenario);
    rows.push_back(r);
  }
  const fs::path out = dir / "out";
  fs::create_directories(out);
  ReportOptions options;
  options.plot_formats = {"svg"};
  writeReports(c, rows, out.string(), rows.size(), options);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out / "plots")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"axis_communication.loss_success.svg",
                                             "axis_communication.loss_t_enter95.svg",
                                             "axis_sensing.neighbour_noise_success.svg",
                                             "axis_sensing.neighbour_noise_t_enter95.svg"}));
  const std::string success = slurp(out / "plots/axis_sensing.neighbour_noise_success.svg");
  for (const char* text : {"\nsensing.neighbour_noise (m)\n", "\nsuccess rate\n", "\nguided (n=3 per value)\n",
                           "\npaper (n=3 per value)\n", "Wilson 95% interval"})
    EXPECT_NE(success.find(text), std::string::npos) << text;
  const std::string t95 = slurp(out / "plots/axis_communication.loss_t_enter95.svg");
  for (const char* text : {"\ncommunication.loss\n", "\nt enter95 (s), median\n", "bootstrap 95% interval"})
    EXPECT_NE(t95.find(text), std::string::npos) << text;
  // The summary page is the sweep's index: every figure, and the axis tables.
  const std::string html = slurp(out / "summary.html");
  for (const std::string& f : files) EXPECT_NE(html.find("<img src=\"plots/" + f + "\""), std::string::npos) << f;
  EXPECT_NE(html.find("figures against the sweep axes"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::benchmark
