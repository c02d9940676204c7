// The distributed sweep (rank 0 coordinates a dynamic queue, workers send rows back), run over an
// in-process transport (one thread per rank), so it is tested without MPI and under the sanitizers;
// the MPI transport itself is tested through mpirun in test/apps/bench_mpi_test.cpp. Also: the
// wire format of a row, resuming after a half-written line, and the Slurm scripts' text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "benchmark/run_wire.h"
#include "benchmark/slurm_script.h"
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_transport.h"
#include "core/error.h"

namespace swarmform::benchmark {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(SWARMFORM_TEST_DATA) + "/bench";

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmform_dist_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 2 scenarios x 2 planners x 5 seeds = 20 runs.
BenchConfig fakeConfig(const fs::path& dir) {
  fs::copy_file(kFixtures + "/tiny.yaml", dir / "tiny.yaml", fs::copy_options::overwrite_existing);
  std::ofstream(dir / "bench.yaml") << "seeds: \"1-5\"\nplanners:\n  line: {type: straight}\n  astar: {type: grid_astar}\n"
                                       "scenarios:\n  - {file: tiny.yaml, name: one}\n  - {file: tiny.yaml, name: two}\n";
  BenchConfig c = loadBenchConfig((dir / "bench.yaml").string());
  validateScenarios(c);
  return c;
}

// Deterministic figures from the spec, with values that 9 significant digits cannot hold (1/3, ...),
// so a row that crossed the wire rounded would no longer be equal.
RunRow fakeRun(const BenchConfig& c, const RunSpec& spec, const std::atomic<bool>&) {
  std::this_thread::sleep_for(std::chrono::milliseconds((spec.index * 7) % 5));
  RunRow r = blankRow(c, spec);
  r.plan_status = "exact";
  r.fig[kPathLength] = 10.0 + static_cast<double>(spec.seed) / 3.0 + 0.5 * static_cast<double>(spec.planner);
  r.fig[kTEnter95] = 3.0 + 0.25 * static_cast<double>(spec.seed);
  r.fig[kPlanTime] = 1e-3 * static_cast<double>(spec.index);
  r.fig[kSimWall] = 0.01;
  r.success = spec.seed % 2 == 1;
  r.error = spec.seed == 4 ? "a message, with \"quotes\"" : "";
  r.progress = {{0.0, 0.0, 0.0}, {0.5, static_cast<double>(spec.seed) / 7.0, 0.1}};
  return r;
}

SweepOptions quietOptions(const fs::path& out, int jobs) {
  SweepOptions o;
  o.out_dir = out.string();
  o.jobs = jobs;
  o.progress = ProgressMode::kNone;
  return o;
}

// ---- An in-process transport: one mailbox per rank ---------------------------------------------------
struct Hub {
  explicit Hub(int ranks) : boxes(static_cast<std::size_t>(ranks)) {}
  struct Box {
    std::mutex mu;
    std::deque<WireMessage> queue;
  };
  std::deque<Box> boxes;
  std::atomic<int> sent{0};
};

class LocalTransport final : public SweepTransport {
 public:
  LocalTransport(Hub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(hub_.boxes.size()); }
  void send(int dest, WireTag tag, const std::string& payload) override {
    Hub::Box& box = hub_.boxes.at(static_cast<std::size_t>(dest));
    std::lock_guard<std::mutex> lock(box.mu);
    box.queue.push_back({rank_, tag, payload});
    ++hub_.sent;
  }
  std::optional<WireMessage> poll() override {
    Hub::Box& box = hub_.boxes.at(static_cast<std::size_t>(rank_));
    std::lock_guard<std::mutex> lock(box.mu);
    if (box.queue.empty()) return std::nullopt;
    WireMessage m = std::move(box.queue.front());
    box.queue.pop_front();
    return m;
  }
  [[noreturn]] void abort(int) override { std::abort(); }

 private:
  Hub& hub_;
  int rank_;
};

// Which rank executed each run, and how often.
struct Ledger {
  std::mutex mu;
  std::map<std::size_t, std::vector<int>> by_run;  // run index -> ranks that executed it
  std::map<int, int> max_concurrent, concurrent;
};

RunExecutor onRank(int rank, Ledger& ledger, RunExecutor inner = fakeRun) {
  return [rank, &ledger, inner](const BenchConfig& c, const RunSpec& spec, const std::atomic<bool>& cancel) {
    {
      std::lock_guard<std::mutex> lock(ledger.mu);
      ledger.by_run[spec.index].push_back(rank);
      ledger.max_concurrent[rank] = std::max(ledger.max_concurrent[rank], ++ledger.concurrent[rank]);
    }
    struct Leave {
      Ledger& l;
      int r;
      ~Leave() {
        std::lock_guard<std::mutex> lock(l.mu);
        --l.concurrent[r];
      }
    } leave{ledger, rank};
    return inner(c, spec, cancel);
  };
}

// Runs the sweep on `ranks` ranks (threads): rank 0 with `jobs0` threads, each worker with
// `worker_jobs`. Returns rank 0's result.
SweepResult distributedSweep(const BenchConfig& c, SweepOptions options, int ranks, int jobs0, int worker_jobs,
                             Ledger& ledger, RunExecutor inner = fakeRun) {
  Hub hub(ranks);
  std::vector<std::unique_ptr<LocalTransport>> nets;
  for (int r = 0; r < ranks; ++r) nets.push_back(std::make_unique<LocalTransport>(hub, r));
  std::vector<std::thread> workers;
  std::vector<SweepResult> worker_results(static_cast<std::size_t>(ranks));
  for (int r = 1; r < ranks; ++r)
    workers.emplace_back([&, r] {
      SweepOptions w;  // a worker needs no folder: it never writes
      w.jobs = worker_jobs;
      w.transport = nets[static_cast<std::size_t>(r)].get();
      worker_results[static_cast<std::size_t>(r)] = runSweep(c, w, onRank(r, ledger, inner));
    });
  options.jobs = jobs0;
  options.transport = nets[0].get();
  SweepResult res = runSweep(c, options, onRank(0, ledger, inner));
  for (auto& t : workers) t.join();
  std::size_t worker_executed = 0;
  for (int r = 1; r < ranks; ++r) worker_executed += worker_results[static_cast<std::size_t>(r)].executed;
  EXPECT_EQ(worker_executed, res.coordinator.remote_runs);
  for (auto& box : hub.boxes) EXPECT_TRUE(box.queue.empty()) << "a message nobody read";
  return res;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameRows(const std::vector<RunRow>& a, const std::vector<RunRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(toCsvLine(a[i]), toCsvLine(b[i])) << i;
    for (std::size_t f = 0; f < kFigureCount; ++f) EXPECT_TRUE(sameBits(a[i].fig[f], b[i].fig[f])) << i << " " << f;
    EXPECT_EQ(a[i].progress, b[i].progress) << i;
  }
}

TEST(DistributedSweep, ThreeRanksWriteExactlyTheOneProcessOutputs) {
  const fs::path dir = tempDir("three");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult one = runSweep(c, quietOptions(dir / "one", 1), fakeRun);
  Ledger ledger;
  const SweepResult res = distributedSweep(c, quietOptions(dir / "three", 0), 3, 1, 2, ledger);
  EXPECT_EQ(res.executed, 20u);
  EXPECT_EQ(res.failed, 0u);
  expectSameRows(res.rows, one.rows);
  // Here even the (fake) timing columns agree, so the files are byte-identical.
  EXPECT_EQ(readFile(dir / "three/runs.csv"), readFile(dir / "one/runs.csv"));
  EXPECT_EQ(readFile(dir / "three/progress.csv"), readFile(dir / "one/progress.csv"));
  // Every run executed exactly once, some of them on the workers.
  ASSERT_EQ(ledger.by_run.size(), 20u);
  for (const auto& [run, ranks] : ledger.by_run) EXPECT_EQ(ranks.size(), 1u) << run;
  EXPECT_GT(res.coordinator.remote_runs, 0u);
  // Messages through rank 0: per remote run one kAssign out and one kResult in; per worker one
  // kHello in and one kStop out: 2 * remote + 2 * 2 workers.
  EXPECT_EQ(res.coordinator.ranks, 3);
  EXPECT_EQ(res.coordinator.messages, 2 * res.coordinator.remote_runs + 4);
  fs::remove_all(dir);
}

TEST(DistributedSweep, AFreeWorkerTakesTheNextRunSoALongRunDoesNotStallTheRest) {
  const fs::path dir = tempDir("dynamic");
  const BenchConfig c = fakeConfig(dir);
  // Run 0 takes 400 ms, every other run 2 ms: a static half/half split would leave 9 more runs
  // behind run 0 on its rank; with a dynamic queue the other rank runs (nearly) all of them.
  auto uneven = [](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    std::this_thread::sleep_for(std::chrono::milliseconds(spec.index == 0 ? 400 : 2));
    return fakeRun(cfg, spec, cancel);
  };
  Ledger ledger;
  const SweepResult res = distributedSweep(c, quietOptions(dir / "out", 0), 2, 1, 1, ledger, uneven);
  ASSERT_EQ(ledger.by_run.size(), 20u);
  const int slow_rank = ledger.by_run[0].at(0);
  int on_slow_rank = 0;
  for (const auto& [run, ranks] : ledger.by_run) on_slow_rank += ranks.at(0) == slow_rank;
  EXPECT_LE(on_slow_rank, 3) << "runs on the rank that had the long run";
  EXPECT_EQ(res.rows.size(), 20u);
  fs::remove_all(dir);
}

TEST(DistributedSweep, AWorkerGetsAsManyRunsAtOnceAsItHasThreads) {
  const fs::path dir = tempDir("threads");
  const BenchConfig c = fakeConfig(dir);
  auto slow = [](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    return fakeRun(cfg, spec, cancel);
  };
  Ledger ledger;
  distributedSweep(c, quietOptions(dir / "out", 0), 2, 1, 3, ledger, slow);
  EXPECT_EQ(ledger.max_concurrent[0], 1);
  EXPECT_EQ(ledger.max_concurrent[1], 3);  // the worker's three threads all busy at some point
  fs::remove_all(dir);
}

TEST(DistributedSweep, AThrowingRunOnAWorkerIsRecordedWithItsError) {
  const fs::path dir = tempDir("throw");
  const BenchConfig c = fakeConfig(dir);
  auto flaky = [](const BenchConfig& cfg, const RunSpec& spec, const std::atomic<bool>& cancel) {
    if (spec.index % 4 == 3) throw std::runtime_error("boom in run " + std::to_string(spec.index));
    return fakeRun(cfg, spec, cancel);
  };
  const SweepResult one = runSweep(c, quietOptions(dir / "one", 1), flaky);
  Ledger ledger;
  const SweepResult res = distributedSweep(c, quietOptions(dir / "out", 0), 3, 1, 1, ledger, flaky);
  EXPECT_EQ(res.failed, 5u);  // runs 3, 7, 11, 15, 19
  EXPECT_EQ(res.rows[7].status, "error");
  EXPECT_EQ(res.rows[7].error, "boom in run 7");
  // A thrown run's sim_wall_s is the measured wall time: masked, the rest must agree exactly.
  auto masked = [](std::vector<RunRow> rows) {
    for (RunRow& r : rows) r.fig[kSimWall] = kNaN;
    return rows;
  };
  expectSameRows(masked(res.rows), masked(one.rows));
  fs::remove_all(dir);
}

TEST(DistributedSweep, ResumeRunsExactlyTheMissingRuns) {
  const fs::path dir = tempDir("resume");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult full = runSweep(c, quietOptions(dir / "full", 1), fakeRun);
  SweepOptions first = quietOptions(dir / "out", 1);
  first.shard = {2, 3};  // runs 1, 4, 7, 10, 13, 16, 19 done
  runSweep(c, first, fakeRun);
  SweepOptions again = quietOptions(dir / "out", 0);
  again.resume = true;
  Ledger ledger;
  const SweepResult res = distributedSweep(c, again, 3, 1, 1, ledger);
  EXPECT_EQ(res.skipped, 7u);
  EXPECT_EQ(res.executed, 13u);
  ASSERT_EQ(ledger.by_run.size(), 13u);
  for (const auto& [run, ranks] : ledger.by_run) EXPECT_NE(run % 3, 1u) << run;
  EXPECT_EQ(readFile(dir / "out/runs.csv"), readFile(dir / "full/runs.csv"));
  EXPECT_EQ(readFile(dir / "out/progress.csv"), readFile(dir / "full/progress.csv"));
  fs::remove_all(dir);
}

// A job killed while appending leaves half a line at the end of runs.csv (and progress.csv): resume
// drops it and runs that run again, instead of refusing the file or keeping a broken row.
TEST(DistributedSweep, ResumeAfterAKillMidLineRerunsThatRun) {
  const fs::path dir = tempDir("midline");
  const BenchConfig c = fakeConfig(dir);
  const SweepResult full = runSweep(c, quietOptions(dir / "full", 1), fakeRun);
  fs::create_directories(dir / "out");
  // Runs 0..4 complete, then half of run 5's line; progress.csv likewise cut inside run 5's lines.
  const std::string runs = readFile(dir / "full/runs.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 1 + 5; ++line) cut = runs.find('\n', cut) + 1;
  std::ofstream(dir / "out/runs.csv", std::ios::binary) << runs.substr(0, cut + 7);
  const std::string prog = readFile(dir / "full/progress.csv");
  std::ofstream(dir / "out/progress.csv", std::ios::binary) << prog.substr(0, prog.find("\n5,") + 4);
  SweepOptions again = quietOptions(dir / "out", 2);
  again.resume = true;
  const SweepResult res = runSweep(c, again, fakeRun);
  EXPECT_EQ(res.skipped, 5u);  // runs 0-4
  EXPECT_EQ(res.executed, 15u);
  EXPECT_EQ(readFile(dir / "out/runs.csv"), readFile(dir / "full/runs.csv"));
  EXPECT_EQ(readFile(dir / "out/progress.csv"), readFile(dir / "full/progress.csv"));
  fs::remove_all(dir);
}

// ---- The wire format ---------------------------------------------------------------------------------
TEST(RunWire, RoundTripKeepsEveryBit) {
  RunRow r;
  r.run = 123456789012ULL;
  r.seed = 18446744073709551615ULL;  // 2^64 - 1
  r.scenario = "a,b";
  r.planner = "p\"q";
  r.planner_type = "ompl_rrtstar";
  r.planner_params = "range=5;x=1";
  r.version = "0.1.0";
  r.status = "error";
  r.plan_status = "no_path";
  r.error = std::string("line one\nline two, with a NUL: ") + '\0' + "end";
  r.success = true;
  r.fig[kPathLength] = 1.0 / 3.0;
  r.fig[kClearance] = std::numeric_limits<double>::infinity();
  r.fig[kSmoothness] = -0.0;
  r.fig[kTEnter95] = 5e-324;  // the smallest subnormal
  r.progress = {{0.0, 0.1, 0.2}, {0.5, 2.0 / 3.0, kNaN}};
  r.plugin = {12.0, kNaN};  // two registered metrics' final values
  const std::string bytes = encodeRunRow(r);
  const RunRow b = decodeRunRow(bytes);
  EXPECT_EQ(b.run, r.run);
  EXPECT_EQ(b.seed, r.seed);
  for (auto field : {&RunRow::scenario, &RunRow::planner, &RunRow::planner_type, &RunRow::planner_params,
                     &RunRow::version, &RunRow::status, &RunRow::plan_status, &RunRow::error})
    EXPECT_EQ(b.*field, r.*field);
  EXPECT_TRUE(b.success);
  for (std::size_t f = 0; f < kFigureCount; ++f) EXPECT_TRUE(sameBits(b.fig[f], r.fig[f])) << f;
  ASSERT_EQ(b.progress.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_TRUE(sameBits(b.progress[k][j], r.progress[k][j])) << k << j;
  ASSERT_EQ(b.plugin.size(), 2u);
  EXPECT_EQ(b.plugin[0], 12.0);
  EXPECT_TRUE(sameBits(b.plugin[1], kNaN));
  // The size, by hand: 3 words (version, run, seed) + 8 strings as (length word + bytes) + success
  // word + figure count word + the figures + plugin-metric count word + 2 values + sample count word
  // + 2 samples x 3 doubles.
  std::size_t text = 0;
  for (auto field : {&RunRow::scenario, &RunRow::planner, &RunRow::planner_type, &RunRow::planner_params,
                     &RunRow::version, &RunRow::status, &RunRow::plan_status, &RunRow::error})
    text += (r.*field).size();
  EXPECT_EQ(bytes.size(), 8 * (3 + 8 + 1 + 1 + kFigureCount + 1 + 2 + 1 + 6) + text);
}

TEST(RunWire, TruncatedOrPaddedMessagesAreRefused) {
  RunRow r;
  r.scenario = "s";
  r.progress = {{0.0, 0.1, 0.2}};
  const std::string bytes = encodeRunRow(r);
  EXPECT_NO_THROW(decodeRunRow(bytes));
  for (std::size_t n : {std::size_t{0}, std::size_t{7}, std::size_t{8}, std::size_t{30}, bytes.size() - 1})
    EXPECT_THROW(decodeRunRow(bytes.substr(0, n)), std::runtime_error) << n;
  EXPECT_THROW(decodeRunRow(bytes + "x"), std::runtime_error);
  std::string other = bytes;
  other[0] = 9;  // another format version
  EXPECT_THROW(decodeRunRow(other), std::runtime_error);
}

// ---- The Slurm scripts -------------------------------------------------------------------------------
TEST(SlurmScripts, ArrayMergeSubmitAndMpiScripts) {
  SlurmRequest req;
  req.executable = "/opt/sf/bin/swarmform";
  req.config = "/home/me/my suite/it's.yaml";
  req.out_dir = "/scratch/out";
  req.job_name = "swarmform-suite";
  req.tasks = 4;
  req.extra_args = {"--seeds", "1-3"};
  const SlurmScripts s = slurmScripts(req);
  auto has = [](const std::string& text, const std::string& needle) {
    return text.find(needle) != std::string::npos;
  };
  EXPECT_TRUE(has(s.array, "#SBATCH --array=1-4\n")) << s.array;
  EXPECT_TRUE(has(s.array, "'/opt/sf/bin/swarmform' bench '/home/me/my suite/it'\\''s.yaml' --shard \"$K/4\" --resume "
                           "--out '/scratch/out'/shards/\"$K\""))
      << s.array;
  EXPECT_TRUE(has(s.array, " '--seeds' '1-3'\n")) << s.array;
  EXPECT_TRUE(has(s.array, "#SBATCH --output=\"/scratch/out/slurm/logs/shard_%a.out\"\n")) << s.array;
  EXPECT_TRUE(has(s.merge, "for k in $(seq 1 4); do")) << s.merge;
  EXPECT_TRUE(has(s.merge, "bench merge \"${shards[@]}\" --out '/scratch/out'\n")) << s.merge;
  EXPECT_TRUE(has(s.submit, "array=$(sbatch --parsable array.sbatch)\n")) << s.submit;
  EXPECT_TRUE(has(s.submit, "sbatch --dependency=afterany:\"${array%%;*}\" merge.sbatch\n")) << s.submit;
  EXPECT_TRUE(has(s.mpi, "#SBATCH --ntasks=4\n")) << s.mpi;
  EXPECT_TRUE(has(s.mpi, "exec ${MPIRUN:-mpirun} '/opt/sf/bin/swarmform' bench")) << s.mpi;
  EXPECT_TRUE(has(s.mpi, " --mpi --resume --out '/scratch/out' ")) << s.mpi;
  for (const std::string* t : {&s.array, &s.merge, &s.submit, &s.mpi}) EXPECT_EQ(t->rfind("#!/bin/bash\n", 0), 0u);
  req.tasks = 0;
  EXPECT_THROW(slurmScripts(req), core::InputError);
  EXPECT_EQ(bashQuote("a'b"), "'a'\\''b'");
}

}  // namespace
}  // namespace swarmform::benchmark
