// Sweep axes (`sweep:` in the bench config, docs/bench.md "Sweep axes").
#include "benchmark/sweep_axis.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "benchmark/sweep_config.h"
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
  writeAxisReports(c, rows, dir.string(), false);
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
  writeAxisReports(loadBenchConfig((plain / "bench.yaml").string()), rows, plain.string(), false);
  EXPECT_FALSE(fs::exists(plain / "axis.md"));
  fs::remove_all(dir);
  fs::remove_all(plain);
}

}  // namespace
}  // namespace swarmform::benchmark
