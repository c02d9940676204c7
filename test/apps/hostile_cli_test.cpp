// Hostile inputs of issue 32 through the built executable: non-regular input files (`run /dev/zero`
// read until memory ran out; a FIFO would block), a directory, and an alias bomb (it hung): each is
// one line naming the file and what is wrong, exit code 2, nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::runSwarmform;
using swarmform::test::shellQuote;

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_hostile_cli_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void expectOneLineRefusal(const CliResult& r, const std::string& message) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

TEST(HostileCli, NonRegularScenarioFilesAreRefused) {
  const fs::path dir = tempDir("nonregular");
  expectOneLineRefusal(runSwarmform("run /dev/zero --out " + shellQuote((dir / "o").string()), dir),
                       "error: /dev/zero: the scenario file is not a regular file (a FIFO, socket or device)");
  const fs::path fifo = dir / "s.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectOneLineRefusal(runSwarmform("run " + shellQuote(fifo.string()) + " --out " + shellQuote((dir / "o").string()), dir),
                       "the scenario file is not a regular file");
  expectOneLineRefusal(runSwarmform("plan " + shellQuote(dir.string()), dir), "the scenario file is a directory");
  expectOneLineRefusal(runSwarmform("score --positions /dev/zero --shape " + std::string(SWARMFORM_SOURCE_DIR) + "/data/shapes/snowflake.pgm --center 0,0", dir), "the positions file is not a regular file");
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

TEST(HostileCli, AliasBombIsOneLineNamingTheBudget) {
  const fs::path dir = tempDir("bomb");
  std::string ring = "[";
  for (int k = 0; k < 5000; ++k) ring += (k ? ", [" : "[") + std::to_string(k % 7) + ", " + std::to_string(k % 5) + "]";
  std::ofstream f(dir / "bomb.yaml");
  f << "name: b\nmap: {bounds: [0, 0, 50, 50]}\nstart: [10, 10]\ngoal: [40, 40]\nswarm: {n: 3}\nshape:\n  polygon:\n"
    << "    - &ring " << ring << "]\n";
  for (int k = 0; k < 5000; ++k) f << "    - *ring\n";
  f.close();
  expectOneLineRefusal(runSwarmform("run " + shellQuote((dir / "bomb.yaml").string()) + " --out " + shellQuote((dir / "o").string()), dir),
                       "bomb.yaml: the YAML document expands to more than 1000000 nodes after its aliases are expanded "
                       "(the budget of one YAML input)");
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

}  // namespace

// `run --force` over an earlier run whose metrics.csv is a FIFO blocked forever, and one whose
// summary.json is a folder printed the library's "basic_filebuf::underflow error reading the file";
// both are refused before a write, naming the entry.
TEST(HostileCli, RunForceRefusesNonRegularOutputs) {
  const fs::path dir = tempDir("outputs");
  const std::string scenario = std::string(SWARMFORM_TEST_DATA) + "/bench/tiny.yaml";
  const fs::path out = dir / "o";
  const CliResult first = runSwarmform("run " + shellQuote(scenario) + " --set duration=0.2 --out " + shellQuote(out.string()), dir);
  ASSERT_LE(first.code, 1) << first.err;
  fs::remove(out / "metrics.csv");
  ASSERT_EQ(mkfifo((out / "metrics.csv").c_str(), 0600), 0);
  expectOneLineRefusal(runSwarmform("run " + shellQuote(scenario) + " --set duration=0.2 --force --out " + shellQuote(out.string()), dir),
                       "metrics.csv: is not a regular file (a FIFO, socket or device)");
  EXPECT_TRUE(fs::is_fifo(out / "metrics.csv"));
  fs::remove(out / "metrics.csv");
  fs::remove(out / "summary.json");
  fs::create_directories(out / "summary.json");
  expectOneLineRefusal(runSwarmform("run " + shellQuote(scenario) + " --set duration=0.2 --force --out " + shellQuote(out.string()), dir),
                       "summary.json: is a folder where swarmform writes a file");
  EXPECT_FALSE(fs::exists(out / "metrics.csv"));
  fs::remove_all(dir);
}
