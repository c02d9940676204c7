// What bench merge / --resume read back (runs.csv, progress.csv, bench.json) with numbers that overflow,
// NaN or infinity written as text, and a bench.json the JSON library refuses: one InputError line each,
// naming the file; never undefined behaviour (converting inf or NaN to a run index) or a library exception.
// Also replays fuzz/regressions/fuzz_bench_config/ and fuzz_bench_results/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_tables.h"
#include "core/error.h"
#include "test/common/fuzz_regressions.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_bench_tp_" + std::to_string(getpid()) + "_" + name);
  fs::create_directories(dir);
  return dir;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A runs.csv with one row whose run and seed columns are `run` and `seed`.
std::string runsCsv(const std::string& run, const std::string& seed) {
  RunRow r;
  std::string line = toCsvLine(r);
  line = run + "," + seed + line.substr(line.find(',', line.find(',') + 1));
  return runCsvHeader() + "\n" + line + "\n";
}

template <class F>
std::string errorOf(F&& body) {
  try {
    body();
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(BenchResultsThirdPartyErrors, RunIndexOrSeedThatIsNotAWholeNumber) {
  const fs::path dir = scratch("runs");
  const std::string ok = write(dir / "ok.csv", runsCsv("3", "7"));
  ASSERT_EQ(readRunsCsv(ok).at(0).run, 3u);
  for (const char* run : {"inf", "1e999", "1.5", "1e300"}) {
    const std::string p = write(dir / "runs.csv", runsCsv(run, "7"));
    EXPECT_EQ(errorOf([&] { readRunsCsv(p); }).rfind(p + ":2: run '" + run + "' or seed '7' is not a whole number", 0),
              0u)
        << run;
  }
  const std::string p = write(dir / "seed.csv", runsCsv("1", "1e999"));
  EXPECT_NE(errorOf([&] { readRunsCsv(p); }).find("is not a whole number"), std::string::npos);
  fs::remove_all(dir);
}

TEST(BenchResultsThirdPartyErrors, ProgressRunIndexNaNOrOverflow) {
  const fs::path dir = scratch("progress");
  std::vector<RunRow> rows(1);
  for (const char* run : {"", "nan", "inf", "1e999", "-1"}) {
    const std::string p = write(dir / "progress.csv", std::string("run,t,entering,coverage\n") + run + ",0,0,0\n");
    EXPECT_EQ(errorOf([&] { readProgressCsv(p, rows); }),
              p + ":2: column 'run' = '" + run + "' is not a run index (expected an integer >= 0)")
        << run;
  }
  fs::remove_all(dir);
}

TEST(BenchResultsThirdPartyErrors, BenchJsonNumberOverflowWithoutTheLibraryPrefix) {
  const fs::path dir = scratch("meta");
  const std::string p = write(dir / "bench.json", "{\"name\": \"x\", \"wall_limit_s\": 1e999999999}");
  EXPECT_EQ(errorOf([&] { readBenchMeta(p); }), p + ": malformed bench.json: number overflow parsing '1e999999999'");
  fs::remove_all(dir);
}

TEST(BenchFuzzRegressions, BenchConfig) {
  const fs::path dir = scratch("config");
  fs::copy_file(std::string(SWARMFORM_TEST_DATA) + "/bench/tiny.yaml", dir / "tiny.yaml",
                fs::copy_options::overwrite_existing);
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_bench_config")) {
    fs::copy_file(f, dir / "bench.yaml", fs::copy_options::overwrite_existing);
    test::expectOnlyInputError(f, [&] { loadBenchConfig((dir / "bench.yaml").string()); });
  }
  fs::remove_all(dir);
}

TEST(BenchFuzzRegressions, BenchResults) {
  for (const fs::path& f : test::fuzzRegressionInputs("fuzz_bench_results")) {
    std::vector<RunRow> rows;
    test::expectOnlyInputError(f, [&] { rows = readRunsCsv(f.string()); });
    if (rows.empty()) rows.resize(2);
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i].run = i;
    test::expectOnlyInputError(f, [&] { readProgressCsv(f.string(), rows); });
    test::expectOnlyInputError(f, [&] { (void)readBenchMeta(f.string()); });
  }
}

}  // namespace
}  // namespace swarmform::benchmark
