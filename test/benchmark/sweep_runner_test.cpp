// The benchmark sweep: config validation, path metrics, job-count independence, shards + merge,
// resume, a throwing run, a timed-out run.
#include "benchmark/sweep_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_tables.h"
#include "collision/world.h"
#include "core/error.h"
#include "planners/registry.h"

namespace swarmform::benchmark {
using namespace swarmform::core;
namespace {

namespace fs = std::filesystem;
using core::InputError;
using core::Vec2;

const std::string kFixtures = std::string(SWARMFORM_TEST_DATA) + "/bench";

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_bench_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// runs.csv with the wall-clock columns (plan_time_s, sim_wall_s) blanked.
std::string withoutTiming(const std::vector<RunRow>& rows) {
  std::string s;
  for (RunRow r : rows) {
    for (std::size_t f = 0; f < kFigureCount; ++f)
      if (sim::runFigures()[f].wall_clock) r.fig[f] = kNaN;
    s += toCsvLine(r) + "\n";
  }
  return s;
}

// Copies the fixture scenario next to a config written in `dir`.
fs::path writeConfig(const fs::path& dir, const std::string& yaml) {
  fs::copy_file(kFixtures + "/tiny.yaml", dir / "tiny.yaml", fs::copy_options::overwrite_existing);
  writeFile(dir / "bench.yaml", yaml);
  return dir / "bench.yaml";
}

// ---- Config ------------------------------------------------------------------------------------------

TEST(BenchConfig, SeedListsAndRanges) {
  EXPECT_EQ(parseSeedList("1-3,7"), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(parseSeedList(" 5 , 2 "), (std::vector<std::uint64_t>{5, 2}));
  // Seed 0 is a seed (issue 31: one rule with `run --seed 0`).
  EXPECT_EQ(parseSeedList("0-2"), (std::vector<std::uint64_t>{0, 1, 2}));
  for (const char* bad : {"", "a", "3-1", "1,1", "1-", "2.5", "1-3,2"})
    EXPECT_THROW(parseSeedList(bad), InputError) << bad;
  try {
    parseSeedList("3-1", "cfg.yaml", 4);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cfg.yaml:4: seed range '3-1' is reversed", 0), 0u) << e.what();
  }
}

TEST(BenchConfig, ShardSpec) {
  const ShardSpec s = parseShard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(s.contains(0));
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  for (const char* bad : {"0/2", "3/2", "x", "1/0", "1-2", "/2"}) EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(BenchConfig, LoadsTheFixture) {
  const BenchConfig c = loadBenchConfig(kFixtures + "/tiny_bench.yaml");
  EXPECT_EQ(c.name, "tiny");
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[0].id, "straight");  // document order
  EXPECT_EQ(c.planners[1].id, "astar");
  EXPECT_EQ(c.planners[1].paramsText(), "resolution=0.5");
  ASSERT_EQ(c.scenarios.size(), 1u);
  EXPECT_EQ(c.scenarios[0].name, "tiny");
  EXPECT_DOUBLE_EQ(c.scenarios[0].success.entering, 0.9);
  const auto runs = enumerateRuns(c);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[4].planner, 1u);  // scenario-major, then planner, then seed
  EXPECT_EQ(runs[4].seed, 2u);
}

// Each bad config gives InputError "file:line: ..." naming the entry.
TEST(BenchConfig, ErrorsNameFileAndLine) {
  const fs::path dir = tempDir("config_errors");
  struct Case {
    std::string yaml, needle;
    int line;
  };
  const std::vector<Case> cases = {
      {"seeds: [1]\nplanners:\n  a: {type: no_such_planner}\nscenarios: [tiny.yaml]\n",
       "unknown planner type 'no_such_planner'", 3},
      {"seeds: [1]\nplanners:\n  a: {type: straight}\nscenarios:\n  - file: missing.yaml\n",
       "scenario file 'missing.yaml' does not exist", 5},
      {"seeds: \"4-2\"\nplanners:\n  a: {type: straight}\nscenarios: [tiny.yaml]\n", "seed range '4-2' is reversed", 1},
      {"seeds: [1, x]\nplanners:\n  a: {type: straight}\nscenarios: [tiny.yaml]\n",
       "seed 'x' is not an integer >= 0", 1},
      {"seeds: [1]\nplanners:\n  a: {type: grid_astar, resolution: -1}\nscenarios: [tiny.yaml]\n", "out of range", 3},
      {"seeds: [1]\nplanners:\n  a: {type: straight}\n  a: {type: grid_astar}\nscenarios: [tiny.yaml]\n",
       "key 'a' is given twice (lines 3 and 4)", 4},
      {"seeds: [1]\nplanners:\n  a: {type: straight}\nscenarios: [tiny.yaml]\nbogus: 1\n", "unknown key 'bogus'", 5},
  };
  for (const Case& c : cases) {
    const fs::path cfg = writeConfig(dir, c.yaml);
    try {
      loadBenchConfig(cfg.string());
      ADD_FAILURE() << "no error for: " << c.yaml;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(cfg.string() + ":" + std::to_string(c.line) + ": "), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.needle), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
  fs::remove_all(dir);
}

TEST(BenchConfig, ResolvesTimeLimitAndSuccessWindow) {
  const fs::path dir = tempDir("resolve");
  const fs::path cfg = writeConfig(dir, "seeds: [1]\nplanners: {a: straight}\nscenarios:\n  - file: tiny.yaml\n");
  BenchConfig c = loadBenchConfig(cfg.string());
  validateScenarios(c);
  EXPECT_DOUBLE_EQ(c.scenarios[0].time_limit_s, 6.0);  // the file's duration
  EXPECT_DOUBLE_EQ(c.scenarios[0].success.within_s, 6.0);
  EXPECT_EQ(c.scenarios[0].success.describe(), "entering>=0.95 by 6s");
  fs::remove_all(dir);
}

// `replan: true|false` on a planner entry: the same planner with and without replanning (issue 14).
TEST(BenchConfig, ReplanFlagPerPlannerInstance) {
  const fs::path dir = tempDir("replan_flag");
  // The tiny scenario with a wall across the diagonal that is not on the map.
  std::ifstream in(kFixtures + "/tiny.yaml");
  std::string tiny((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string disc = "  - {type: circle, center: [10, 10], radius: 1.5}\n";
  tiny.replace(tiny.find(disc), disc.size(),
               "  - {type: polygon, vertices: [[6, 13], [13, 6], [13.7, 6.7], [6.7, 13.7]], known: false}\n");
  writeFile(dir / "wall.yaml", tiny);
  writeFile(dir / "bench.yaml",
            "seeds: [1]\nplanners:\n  plain: {type: grid_astar, replan: false}\n"
            "  again: {type: grid_astar, replan: true}\n  scenario_default: grid_astar\n"
            "scenarios:\n  - file: wall.yaml\n    time_limit_s: 12\n");
  BenchConfig c = loadBenchConfig((dir / "bench.yaml").string());
  ASSERT_EQ(c.planners.size(), 3u);
  EXPECT_EQ(c.planners[0].replan, std::optional<bool>(false));
  EXPECT_EQ(c.planners[1].replan, std::optional<bool>(true));
  EXPECT_FALSE(c.planners[2].replan.has_value());
  validateScenarios(c);
  const std::atomic<bool> cancel{false};
  const std::vector<RunSpec> runs = enumerateRuns(c);
  ASSERT_EQ(runs.size(), 3u);
  const RunRow plain = executePipelineRun(c, runs[0], cancel), again = executePipelineRun(c, runs[1], cancel),
               fallback = executePipelineRun(c, runs[2], cancel);
  // Without replanning the swarm stays behind the wall; with it, it goes around and forms.
  EXPECT_FALSE(plain.success);
  EXPECT_TRUE(again.success);
  EXPECT_FALSE(fallback.success);  // the scenario's own replan.enabled (false)
  // A value that is not a boolean is a one-line error naming the line.
  writeFile(dir / "bad.yaml", "seeds: [1]\nplanners:\n  a: {type: grid_astar, replan: maybe}\nscenarios: [wall.yaml]\n");
  try {
    loadBenchConfig((dir / "bad.yaml").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml:3: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("replan is not a boolean"), std::string::npos) << msg;
  }
  fs::remove_all(dir);
}

// ---- CSV -----------------------------------------------------------------------------------------

TEST(BenchCsv, RoundTripIsByteIdentical) {
  const fs::path dir = tempDir("csv");
  RunRow r;
  r.run = 3;
  r.seed = 42;
  r.scenario = "s";
  r.planner = "p";
  r.planner_type = "grid_astar";
  r.planner_params = "a=1;b=x";
  r.version = "0.1.0";
  r.plan_status = "exact";
  r.success = true;
  r.fig[kPathLength] = 1.0 / 3.0;
  r.fig[kClearance] = std::numeric_limits<double>::infinity();
  r.fig[kCollisions] = 2;
  r.error = "a, \"quoted\"\nmessage";
  const std::string path = (dir / "runs.csv").string();
  writeRunsCsv(path, {r});
  const std::string first = readFile(path);
  EXPECT_NE(first.find("0.333333333"), std::string::npos);
  EXPECT_NE(first.find(",inf,"), std::string::npos);
  const auto back = readRunsCsv(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].error, "a, \"quoted\" message");  // one line
  EXPECT_EQ(back[0].planner_params, "a=1;b=x");
  EXPECT_TRUE(std::isnan(back[0].fig[kTEnter95]));
  writeRunsCsv(path, back);
  EXPECT_EQ(readFile(path), first);
  fs::remove_all(dir);
}

// ---- The sweep with a synthetic executor ----------------------------------------------------------

// Deterministic figures from the spec, with a sleep that scrambles the completion order.
RunRow fakeRun(const BenchConfig& c, const RunSpec& spec, const std::atomic<bool>&) {
  std::this_thread::sleep_for(std::chrono::milliseconds((spec.index * 7) % 5));
  RunRow r = blankRow(c, spec);
  r.plan_status = "exact";
  r.fig[kPathLength] = 10.0 + static_cast<double>(spec.seed) + 0.5 * static_cast<double>(spec.planner);
  r.fig[kTEnter95] = 3.0 + 0.25 * static_cast<double>(spec.seed);
  r.fig[kPlanTime] = 1e-3 * static_cast<double>(spec.index);
  r.fig[kSimWall] = 0.01;
  r.success = spec.seed % 2 == 1;
  r.progress = {{0.0, 0.0, 0.0}, {1.0, 0.5 * static_cast<double>(spec.seed) / 10.0, 0.1}};
  return r;
}

BenchConfig fakeConfig(const fs::path& dir, const std::string& seeds = "1-5") {
  const fs::path cfg =
      writeConfig(dir, "seeds: \"" + seeds +
                           "\"\nplanners:\n  line: {type: straight}\n  astar: {type: grid_astar}\n"
                           "scenarios:\n  - {file: tiny.yaml, name: one}\n  - {file: tiny.yaml, name: two}\n");
  BenchConfig c = loadBenchConfig(cfg.string());
  validateScenarios(c);
  return c;
}

SweepOptions quietOptions(const fs::path& out, int jobs) {
  SweepOptions o;
  o.out_dir = out.string();
  o.jobs = jobs;
  o.progress = ProgressMode::kNone;
  return o;
}

TEST(BenchSweep, JobCountDoesNotChangeRows) {
  const fs::path dir = tempDir("jobs_fake");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult a = runSweep(c, quietOptions(dir / "j1", 1), fakeRun);
  const SweepResult b = runSweep(c, quietOptions(dir / "j4", 4), fakeRun);
  ASSERT_EQ(a.rows.size(), 20u);
  EXPECT_EQ(a.executed, 20u);
  // Here even the (fake) timing columns agree, so the files are byte-identical.
  EXPECT_EQ(readFile(dir / "j1/runs.csv"), readFile(dir / "j4/runs.csv"));
  EXPECT_EQ(readFile(dir / "j1/progress.csv"), readFile(dir / "j4/progress.csv"));
  for (std::size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.rows[i].run, i);
  EXPECT_EQ(a.rows[7].scenario, "one");
  EXPECT_EQ(a.rows[7].planner, "astar");
  EXPECT_EQ(a.rows[7].seed, 3u);
  fs::remove_all(dir);
}

TEST(BenchSweep, ShardsMergeIntoTheUnshardedRun) {
  const fs::path dir = tempDir("shards_fake");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult full = runSweep(c, quietOptions(dir / "full", 2), fakeRun);
  writeReports(c, full.rows, (dir / "full").string(), full.rows.size(), {false});
  std::vector<std::string> shard_dirs;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    SweepOptions o = quietOptions(dir / ("shard" + std::to_string(k)), 2);
    o.shard = {k, 3};
    const SweepResult part = runSweep(c, o, fakeRun);
    for (const RunRow& r : part.rows) EXPECT_EQ(static_cast<int>(r.run % 3), k - 1);
    total += part.rows.size();
    writeReports(c, part.rows, o.out_dir, part.rows.size(), {false});
    shard_dirs.push_back(o.out_dir);
  }
  EXPECT_EQ(total, 20u);
  std::size_t missing = 99;
  // Shards given in any order.
  const auto merged =
      mergeBenchDirs({shard_dirs[2], shard_dirs[0], shard_dirs[1]}, (dir / "merged").string(), missing, {false});
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(readFile(dir / "merged/runs.csv"), readFile(dir / "full/runs.csv"));
  EXPECT_EQ(readFile(dir / "merged/progress.csv"), readFile(dir / "full/progress.csv"));
  EXPECT_EQ(readFile(dir / "merged/summary.csv"), readFile(dir / "full/summary.csv"));
  EXPECT_EQ(readFile(dir / "merged/summary.md"), readFile(dir / "full/summary.md"));
  // Two shards only: the third's runs are reported missing.
  mergeBenchDirs({shard_dirs[0], shard_dirs[1]}, (dir / "partial").string(), missing, {false});
  EXPECT_EQ(missing, 6u);  // runs 2, 5, 8, 11, 14, 17
  fs::remove_all(dir);
}

TEST(BenchSweep, MergeRefusesDifferentConfigs) {
  const fs::path dir = tempDir("merge_mismatch");
  const BenchConfig a = fakeConfig(dir, "1-2");
  const BenchConfig b = fakeConfig(dir, "1-3");
  const auto ra = runSweep(a, quietOptions(dir / "a", 1), fakeRun);
  writeReports(a, ra.rows, (dir / "a").string(), ra.rows.size(), {false});
  const auto rb = runSweep(b, quietOptions(dir / "b", 1), fakeRun);
  writeReports(b, rb.rows, (dir / "b").string(), rb.rows.size(), {false});
  std::size_t missing = 0;
  EXPECT_THROW(mergeBenchDirs({(dir / "a").string(), (dir / "b").string()}, (dir / "m").string(), missing, {false}),
               InputError);
  fs::remove_all(dir);
}

TEST(BenchSweep, ResumeSkipsRunsAlreadyDone) {
  const fs::path dir = tempDir("resume");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult full = runSweep(c, quietOptions(dir / "full", 2), fakeRun);
  // A first, partial sweep (shard 1/2), then the whole sweep resumed in the same folder.
  SweepOptions o = quietOptions(dir / "out", 2);
  o.shard = {1, 2};
  runSweep(c, o, fakeRun);
  std::atomic<int> calls{0};
  std::vector<std::size_t> executed;
  std::mutex mu;
  auto counting = [&](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    ++calls;
    std::lock_guard<std::mutex> lock(mu);
    executed.push_back(spec.index);
    return fakeRun(cfg, spec, cancel);
  };
  SweepOptions r = quietOptions(dir / "out", 2);
  r.resume = true;
  const SweepResult resumed = runSweep(c, r, counting);
  EXPECT_EQ(calls.load(), 10);
  EXPECT_EQ(resumed.skipped, 10u);
  EXPECT_EQ(resumed.executed, 10u);
  for (std::size_t i : executed) EXPECT_EQ(i % 2, 1u) << i;
  EXPECT_EQ(readFile(dir / "out/runs.csv"), readFile(dir / "full/runs.csv"));
  // Resuming a complete folder runs nothing.
  calls = 0;
  runSweep(c, r, counting);
  EXPECT_EQ(calls.load(), 0);
  EXPECT_EQ(readFile(dir / "out/runs.csv"), readFile(dir / "full/runs.csv"));
  fs::remove_all(dir);
}

TEST(BenchSweep, AThrowingRunIsRecordedAndTheSweepGoesOn) {
  const fs::path dir = tempDir("throwing");
  const BenchConfig c = fakeConfig(dir, "1-2");
  auto flaky = [](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    if (spec.index == 2) throw std::runtime_error("simulated failure\nsecond line");
    if (spec.index == 5) throw 42;  // not even a std::exception
    return fakeRun(cfg, spec, cancel);
  };
  const SweepResult res = runSweep(c, quietOptions(dir / "out", 2), flaky);
  ASSERT_EQ(res.rows.size(), 8u);
  EXPECT_EQ(res.failed, 2u);
  EXPECT_EQ(res.rows[2].status, "error");
  EXPECT_EQ(res.rows[2].error, "simulated failure second line");
  EXPECT_FALSE(res.rows[2].success);
  EXPECT_EQ(res.rows[2].planner, "astar");  // identification still filled in
  EXPECT_EQ(res.rows[5].status, "error");
  EXPECT_EQ(res.rows[5].error, "unknown exception");
  for (std::size_t i : {0u, 1u, 3u, 4u, 6u, 7u}) EXPECT_EQ(res.rows[i].status, "ok") << i;
  const auto back = readRunsCsv((dir / "out/runs.csv").string());
  EXPECT_EQ(back[2].status, "error");
  fs::remove_all(dir);
}

TEST(BenchSweep, ARunPastTheWallLimitIsCancelledAndRecorded) {
  const fs::path dir = tempDir("timeout");
  BenchConfig c = fakeConfig(dir, "1");
  c.wall_limit_s = 0.2;
  auto slow = [](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    if (spec.index == 1) {
      // Waits for the sweep's cancel flag (a safety exit after 30 s keeps a broken watchdog from hanging).
      const auto t0 = std::chrono::steady_clock::now();
      while (!cancel.load() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      EXPECT_TRUE(cancel.load());
    }
    return fakeRun(cfg, spec, cancel);
  };
  const SweepResult res = runSweep(c, quietOptions(dir / "out", 2), slow);
  ASSERT_EQ(res.rows.size(), 4u);
  EXPECT_EQ(res.rows[1].status, "timeout");
  EXPECT_NE(res.rows[1].error.find("wall limit"), std::string::npos);
  EXPECT_FALSE(res.rows[1].success);
  EXPECT_EQ(res.rows[0].status, "ok");
  fs::remove_all(dir);
}

TEST(BenchSweep, UnwritableOutputFolderIsAnInputError) {
  const fs::path dir = tempDir("unwritable");
  writeFile(dir / "file", "x");
  EXPECT_THROW(ensureWritableDir((dir / "file" / "sub").string()), InputError);
  fs::remove_all(dir);
}

// ---- The real pipeline ----------------------------------------------------------------------------

TEST(BenchPipeline, JobsOneAndTwoGiveTheSameRowsApartFromTiming) {
  const fs::path dir = tempDir("jobs_real");
  BenchConfig c = loadBenchConfig(kFixtures + "/tiny_bench.yaml");
  validateScenarios(c);
  const SweepResult a = runSweep(c, quietOptions(dir / "j1", 1), executePipelineRun);
  const SweepResult b = runSweep(c, quietOptions(dir / "j2", 2), executePipelineRun);
  ASSERT_EQ(a.rows.size(), 6u);
  EXPECT_EQ(withoutTiming(readRunsCsv((dir / "j1/runs.csv").string())),
            withoutTiming(readRunsCsv((dir / "j2/runs.csv").string())));
  EXPECT_EQ(readFile(dir / "j1/progress.csv"), readFile(dir / "j2/progress.csv"));
  for (const RunRow& r : a.rows) {
    EXPECT_EQ(r.status, "ok") << r.error;
    EXPECT_EQ(r.plan_status, "exact");
    EXPECT_GT(r.fig[kPathLength], 0.0);
    EXPECT_GE(r.fig[kWaypoints], 2.0);
    EXPECT_FALSE(r.progress.empty());
  }
  // The straight planner's path is the segment start -> goal: length |(11, 11)|, 2 waypoints, no turn,
  // and it passes the disc at (10, 10) r 1.5 at distance |(10,10)-(4,4) x dir| - 1.5 = 0 - 1.5 (through it).
  // (The sweep's rows are those runs.csv holds: 9 significant digits, 15.5563492 = 15.556349186 to 1e-7.)
  EXPECT_NEAR(a.rows[0].fig[kPathLength], std::sqrt(2.0) * 11.0, 1e-7);
  EXPECT_EQ(a.rows[0].fig[kWaypoints], 2.0);
  EXPECT_EQ(a.rows[0].fig[kSmoothness], 0.0);
  EXPECT_NEAR(a.rows[0].fig[kClearance], -1.5, 0.01);
  // A* goes around the disc, keeping at least its clearance (r_avoid = 1.5 m by default).
  EXPECT_GT(a.rows[3].fig[kPathLength], std::sqrt(2.0) * 11.0);
  EXPECT_GE(a.rows[3].fig[kClearance], 1.5 - 1e-6);
  fs::remove_all(dir);
}

TEST(BenchPipeline, ShardsMergedEqualTheUnshardedRun) {
  const fs::path dir = tempDir("shards_real");
  BenchConfig c = loadBenchConfig(kFixtures + "/tiny_bench.yaml");
  validateScenarios(c);
  const SweepResult full = runSweep(c, quietOptions(dir / "full", 2), executePipelineRun);
  writeReports(c, full.rows, (dir / "full").string(), full.rows.size(), {false});
  for (int k = 1; k <= 2; ++k) {
    SweepOptions o = quietOptions(dir / ("s" + std::to_string(k)), 1);
    o.shard = {k, 2};
    const SweepResult part = runSweep(c, o, executePipelineRun);
    writeReports(c, part.rows, o.out_dir, part.rows.size(), {false});
  }
  std::size_t missing = 0;
  mergeBenchDirs({(dir / "s1").string(), (dir / "s2").string()}, (dir / "merged").string(), missing, {false});
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(withoutTiming(readRunsCsv((dir / "merged/runs.csv").string())),
            withoutTiming(readRunsCsv((dir / "full/runs.csv").string())));
  fs::remove_all(dir);
}

// A planner type whose plan() throws: the run is recorded as an error, the others go on.
class ThrowingPlanner : public planners::Planner {
 public:
  planners::PlanResult plan(const planners::PlanRequest&) override { throw std::runtime_error("planner exploded"); }
  void clear() override {}
};

TEST(BenchPipeline, APlannerThatThrowsIsRecorded) {
  auto& registry = planners::PlannerRegistry::instance();
  if (!registry.find("bench_test_throwing")) {
    planners::PlannerType t;
    t.type = "bench_test_throwing";
    t.description = "test only: plan() throws";
    t.factory = [](const planners::PlanningSpace&, const planners::Params&) {
      return std::make_unique<ThrowingPlanner>();
    };
    registry.add(std::move(t));
  }
  const fs::path dir = tempDir("throwing_real");
  const fs::path cfg = writeConfig(
      dir,
      "seeds: [1]\nplanners:\n  boom: {type: bench_test_throwing}\n  line: {type: straight}\nscenarios: [tiny.yaml]\n");
  BenchConfig c = loadBenchConfig(cfg.string());
  validateScenarios(c);
  const SweepResult res = runSweep(c, quietOptions(dir / "out", 2), executePipelineRun);
  ASSERT_EQ(res.rows.size(), 2u);
  EXPECT_EQ(res.rows[0].status, "error");
  EXPECT_EQ(res.rows[0].error, "planner exploded");
  EXPECT_EQ(res.rows[1].status, "ok");
  EXPECT_EQ(res.failed, 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmform::benchmark
