// `bench --resume` and `bench merge` on damaged folders (issue 32): every refusal happens before
// anything is written, so the folder stays byte-identical (the old resume truncated a garbage
// runs.csv to 0 bytes, dropped a complete last row, and rewrote bench.json before refusing). Seeds
// above 2^53 are refused before the sweep writes anything.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using swarmform::test::CliResult;
using swarmform::test::runSwarmform;
using swarmform::test::shellQuote;
using swarmform::test::slurp;

const std::string kTiny = std::string(SWARMFORM_TEST_DATA) + "/bench/tiny_bench.yaml";

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_damaged_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Every entry under `dir`: a file's bytes, "<dir>" for a folder (so an added or removed one shows).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    s[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : std::string("<dir>");
  return s;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary | std::ios::trunc) << text; }

std::string line(const std::string& text, int k) {  // the k-th line (0-based) with its '\n'
  std::size_t at = 0;
  for (int i = 0; i < k; ++i) at = text.find('\n', at) + 1;
  return text.substr(at, text.find('\n', at) + 1 - at);
}

class DamagedFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    // An earlier sweep of seeds 1-2: its bench.json differs from the config's (seeds 1-3), so a
    // resume that rewrote it before refusing would show.
    earlier = dir / "earlier";
    const CliResult r = runSwarmform("bench " + shellQuote(kTiny) + " --seeds 1-2 --no-plots --quiet --jobs 1 --out " +
                                         shellQuote(earlier.string()),
                                     dir);
    ASSERT_EQ(r.code, 0) << r.err;
    runs = slurp(earlier / "runs.csv");
  }
  void TearDown() override { fs::remove_all(dir); }

  // A copy of the earlier sweep damaged by `damage`, resumed: exit 2, one line, nothing changed.
  void expectRefusedUnchanged(const std::string& name, const std::function<void(const fs::path&)>& damage,
                              const std::string& message) {
    const fs::path d = dir / name;
    fs::copy(earlier, d, fs::copy_options::recursive);
    damage(d);
    const auto before = snapshot(d);
    const CliResult r = runSwarmform("bench " + shellQuote(kTiny) + " --resume --no-plots --quiet --out " + shellQuote(d.string()), dir);
    EXPECT_EQ(r.code, 2) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << name << ": " << r.err;
    EXPECT_TRUE(snapshot(d) == before) << name << ": the folder changed";
  }
  fs::path dir, earlier;
  std::string runs;
};

TEST_F(DamagedFolder, ResumeRefusalsLeaveTheFolderByteIdentical) {
  // 1. A 19-byte garbage runs.csv without a line end (it was truncated to 0 bytes, then blamed).
  expectRefusedUnchanged("garbage", [](const fs::path& d) { write(d / "runs.csv", "garbage-not-a-csv!!"); },
                         "runs.csv:1: no complete line in 19 bytes");
  // 2. A complete row, a bad row, then a complete last row without its line end (it was dropped).
  expectRefusedUnchanged("bad_later_row",
                         [&](const fs::path& d) {
                           std::string last = line(runs, 2);
                           last.pop_back();
                           write(d / "runs.csv", line(runs, 0) + line(runs, 1) + "1,2,3\n" + last);
                         },
                         "runs.csv:3: malformed row (3 fields)");
  // 3. progress.csv with a malformed row at its end.
  expectRefusedUnchanged("bad_progress",
                         [](const fs::path& d) { std::ofstream(d / "progress.csv", std::ios::app) << "0,1,2\n"; },
                         "progress.csv:");
  // 4. A bench.json that is not JSON.
  expectRefusedUnchanged("bad_meta", [](const fs::path& d) { write(d / "bench.json", "{not json"); }, "bench.json");
  // 5. A seed of inf.
  expectRefusedUnchanged("inf_seed",
                         [&](const fs::path& d) {
                           std::string row = line(runs, 1);
                           row.replace(row.find(','), 2, ",inf");  // "0,1,..." -> "0,inf,..."
                           write(d / "runs.csv", line(runs, 0) + row);
                         },
                         "is not a whole number");
  // 6. runs.csv a directory.
  expectRefusedUnchanged("dir_runs",
                         [](const fs::path& d) {
                           fs::remove(d / "runs.csv");
                           fs::create_directory(d / "runs.csv");
                         },
                         "runs.csv: is a folder where swarmform writes a file");
  // 7. Outputs that are not regular files: a FIFO blocked the resume forever (the write of
  // summary.csv, results.log, a plot), summary.md linked to /dev/zero was read back without end, and
  // a folder in a file's place failed after bench.json and the tables had been rewritten.
  for (const std::string out : {"summary.csv", "summary.md", "results.log", "ompl/tiny.log"}) {
    const std::string tag = out.substr(out.find('/') + 1);
    expectRefusedUnchanged("fifo_" + tag,
                           [&](const fs::path& d) {
                             fs::create_directories((d / out).parent_path());
                             fs::remove(d / out);
                             ASSERT_EQ(mkfifo((d / out).c_str(), 0644), 0);
                           },
                           out + ": is not a regular file (a FIFO, socket or device)");
    expectRefusedUnchanged("zero_" + tag,
                           [&](const fs::path& d) {
                             fs::create_directories((d / out).parent_path());
                             fs::remove(d / out);
                             fs::create_symlink("/dev/zero", d / out);
                           },
                           out + ": is not a regular file (a FIFO, socket or device)");
    expectRefusedUnchanged("dir_" + tag,
                           [&](const fs::path& d) {
                             fs::remove(d / out);
                             fs::create_directories(d / out / "x");
                           },
                           out + ": is a folder where swarmform writes a file");
  }
  expectRefusedUnchanged("plots_file", [](const fs::path& d) { write(d / "plots", "x"); }, "plots: is not a folder");
}

// The same folders resume fine when only an interrupted append is wrong: the half line is dropped
// and its run executed again (the repair is written only after everything was validated).
TEST_F(DamagedFolder, AHalfWrittenLastLineIsStillRepaired) {
  const fs::path d = dir / "half";
  fs::copy(earlier, d, fs::copy_options::recursive);
  write(d / "runs.csv", line(runs, 0) + line(runs, 1) + line(runs, 2).substr(0, 20));
  const CliResult r = runSwarmform("bench " + shellQuote(kTiny) + " --resume --no-plots --out " + shellQuote(d.string()), dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("(5 executed, 1 resumed, 0 failed)"), std::string::npos) << r.err;
}

// merge reads and checks every input before it writes: an --out that holds an earlier merge keeps it.
TEST_F(DamagedFolder, MergeRefusalsLeaveTheOutputByteIdentical) {
  const fs::path merged = dir / "merged";
  CliResult r = runSwarmform("bench merge " + shellQuote(earlier.string()) + " --no-plots --out " + shellQuote(merged.string()), dir);
  ASSERT_EQ(r.code, 0) << r.err;  // bench.json says seeds 1-2: every run is there
  const auto before = snapshot(merged);
  const fs::path bad = dir / "bad";
  fs::copy(earlier, bad, fs::copy_options::recursive);
  write(bad / "runs.csv", line(runs, 0) + "1,2,3\n");
  r = runSwarmform("bench merge " + shellQuote(earlier.string()) + " " + shellQuote(bad.string()) + " --no-plots --out " +
                       shellQuote(merged.string()),
                   dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("runs.csv:2: malformed row"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(merged) == before);
  fs::remove(bad / "bench.json");
  r = runSwarmform("bench merge " + shellQuote(earlier.string()) + " " + shellQuote(bad.string()) + " --no-plots --out " +
                       shellQuote(merged.string()),
                   dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(snapshot(merged) == before);
  // An --out with a FIFO where summary.csv goes: refused before a write (it blocked forever).
  fs::remove(merged / "summary.csv");
  ASSERT_EQ(mkfifo((merged / "summary.csv").c_str(), 0644), 0);
  const auto with_fifo = snapshot(merged);
  r = runSwarmform("bench merge " + shellQuote(earlier.string()) + " --no-plots --out " + shellQuote(merged.string()), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("summary.csv: is not a regular file (a FIFO, socket or device)"), std::string::npos) << r.err;
  EXPECT_TRUE(snapshot(merged) == with_fifo);
}

// The issue's `seeds: "9999999999999999999"` ran the sweep, wrote its files, then refused its own
// runs.csv. 2^53 = 9007199254740992 is the last seed; 2^53 + 1 is refused before any file exists.
TEST(BenchSeeds, SeedsAbove2To53AreRefusedUpFront) {
  const fs::path dir = tempDir("seeds");
  for (const std::string seeds : {"9999999999999999999", "9007199254740993"}) {
    const fs::path out = dir / "out";
    const CliResult r = runSwarmform("bench " + shellQuote(kTiny) + " --seeds " + seeds + " --quiet --out " + shellQuote(out.string()), dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("is above 2^53 = 9007199254740992"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  std::string cfg = slurp(kTiny);
  cfg.replace(cfg.find("seeds: \"1-3\""), 12, "seeds: \"9999999999999999999\"");
  cfg.replace(cfg.find("file: tiny.yaml"), 15, "file: " + std::string(SWARMFORM_TEST_DATA) + "/bench/tiny.yaml");
  write(dir / "big.yaml", cfg);
  const CliResult r = runSwarmform("bench " + shellQuote((dir / "big.yaml").string()) + " --quiet --out " + shellQuote((dir / "o").string()), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("big.yaml:3: seed 9999999999999999999 is above 2^53"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
  // The largest seed runs end to end (its runs.csv reads back).
  const CliResult ok = runSwarmform("bench " + shellQuote(kTiny) + " --seeds 9007199254740992 --no-plots --quiet --out " +
                                        shellQuote((dir / "max").string()) + " && true",
                                    dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(slurp(dir / "max" / "runs.csv").find(",9007199254740992,"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
