// Guards the performance work (issue 6): the paper scenario (N = 30, 20 s at dt 0.01 s, grid A*) must
// give the same bytes before and after any optimisation. The golden values below were recorded from
// the code before the optimisations; a deliberate behaviour change (new defaults, a changed law) must
// regenerate them (run this test, copy the "actual" values it prints) and say so in the change.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/outputs.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::sim {
namespace {

// FNV-1a, 64 bit: small, dependency-free and good enough to detect any changed byte.
struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 0x100000001b3ull;
  }
  void value(double v) {
    const std::uint64_t b = std::bit_cast<std::uint64_t>(v);
    bytes(&b, sizeof b);
  }
};

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

struct Digest {
  std::string metrics_csv, trajectories_csv, raw_state;
  std::size_t metrics_bytes = 0, trajectories_bytes = 0;
};

// Runs the paper scenario on `threads` threads, writes its CSV files and hashes them, plus the raw
// bits of every recorded position / velocity and metric (stricter than the 6-decimal CSVs).
Digest runPaper(int threads) {
  const Scenario s = loadScenario(std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios/paper.yaml");
  RunOptions opt;
  opt.threads = threads;
  const RunResult r = runScenario(s, opt);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("swarmform_perf_equivalence_" + std::to_string(::getpid()) + "_" + std::to_string(threads));
  std::filesystem::remove_all(dir);
  OutputOptions out;
  out.figures = false;
  writeRunOutputs(dir.string(), s, r, out);
  Digest d;
  const std::string m = readFile(dir / "metrics.csv"), t = readFile(dir / "trajectories.csv");
  Fnv fm, ft, fr;
  fm.bytes(m.data(), m.size());
  ft.bytes(t.data(), t.size());
  for (const Vec2& p : r.record_pos) fr.value(p.x), fr.value(p.y);
  for (const Vec2& v : r.record_vel) fr.value(v.x), fr.value(v.y);
  for (const MetricsRow& row : r.metrics) {
    fr.value(row.t), fr.value(row.coverage), fr.value(row.entering), fr.value(row.uniformity);
    fr.value(row.polarisation), fr.value(row.min_separation);
  }
  fr.value(static_cast<double>(r.summary.collisions));
  fr.value(r.summary.t_enter95_s.value_or(-1.0));
  fr.value(r.summary.t_cover95_s.value_or(-1.0));
  d.metrics_csv = hex(fm.h);
  d.trajectories_csv = hex(ft.h);
  d.raw_state = hex(fr.h);
  d.metrics_bytes = m.size();
  d.trajectories_bytes = t.size();
  std::filesystem::remove_all(dir);
  return d;
}

// Recorded from the pre-optimisation code at 06:55 UTC 2026-12-13 (see the file comment); the CLI
// gives the same CSV hashes: swarmform run data/scenarios/paper.yaml --no-figures.
constexpr const char* kGoldenMetricsCsv = "fbcfaa475c5d15bf";
constexpr const char* kGoldenTrajectoriesCsv = "ea69f835dd98eba1";
constexpr const char* kGoldenRawState = "554fcbf474367e2d";

TEST(PerfEquivalence, PaperScenarioGivesTheRecordedBytes) {
  const Digest d = runPaper(1);
  EXPECT_EQ(d.metrics_csv, kGoldenMetricsCsv) << "metrics.csv (" << d.metrics_bytes << " bytes) changed";
  EXPECT_EQ(d.trajectories_csv, kGoldenTrajectoriesCsv)
      << "trajectories.csv (" << d.trajectories_bytes << " bytes) changed";
  EXPECT_EQ(d.raw_state, kGoldenRawState) << "raw recorded state changed";
}

TEST(PerfEquivalence, TwoThreadsGiveTheSameBytesAsOne) {
  const Digest one = runPaper(1), two = runPaper(2);
  EXPECT_EQ(two.metrics_csv, one.metrics_csv);
  EXPECT_EQ(two.trajectories_csv, one.trajectories_csv);
  EXPECT_EQ(two.raw_state, one.raw_state);
}

}  // namespace
}  // namespace swarmform::sim
