#include "benchmark/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "benchmark/run_wire.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/input_file.h"

namespace swarmform::benchmark {

namespace {

using core::InputError;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A previous row is reused only for the same scenario, planner instance (same type and parameters) and seed.
using RunKey = std::tuple<std::string, std::string, std::string, std::string, std::uint64_t>;
RunKey keyOf(const RunRow& r) { return {r.scenario, r.planner, r.planner_type, r.planner_params, r.seed}; }

void appendText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
}

}  // namespace

// ---- The sweep -------------------------------------------------------------------------------------

std::vector<RunSpec> enumerateRuns(const BenchConfig& config) {
  std::vector<RunSpec> runs;
  runs.reserve(config.scenarios.size() * config.planners.size() * config.seeds.size());
  for (std::size_t s = 0; s < config.scenarios.size(); ++s)
    for (std::size_t p = 0; p < config.planners.size(); ++p)
      for (std::uint64_t seed : config.seeds) runs.push_back({runs.size(), s, p, seed});
  return runs;
}

RunRow blankRow(const BenchConfig& config, const RunSpec& spec) {
  RunRow row;
  row.run = spec.index;
  row.seed = spec.seed;
  row.scenario = config.scenarios.at(spec.scenario).name;
  const BenchPlanner& p = config.planners.at(spec.planner);
  row.planner = p.id;
  row.planner_type = p.type;
  row.planner_params = p.paramsText();
  row.version = SWARMFORM_VERSION;
  return row;
}

void ensureWritableDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir, 0, "cannot create the output folder", "a writable folder");
  const fs::path probe = fs::path(dir) / ".swarmform_write_test";
  {
    std::ofstream out(probe);
    if (!out || !(out << "x") || !out.flush()) {
      throw InputError(dir, 0, "the output folder is not writable", "a writable folder");
    }
  }
  fs::remove(probe, ec);
}

namespace {

// Runs one spec through the executor with the sweep's rules: an exception becomes status error, a
// run past the wall limit status timeout, and the identification fields always come from the spec.
RunRow executeOne(const BenchConfig& config, const RunSpec& spec, const RunExecutor& executor,
                  const std::atomic<bool>& cancel) {
  RunRow row;
  const auto t0 = Clock::now();
  try {
    row = executor(config, spec, cancel);
  } catch (const std::exception& e) {
    row = blankRow(config, spec);
    row.status = "error";
    row.error = oneLine(e.what());
  } catch (...) {
    row = blankRow(config, spec);
    row.status = "error";
    row.error = "unknown exception";
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const RunRow blank = blankRow(config, spec);
  row.run = blank.run;
  row.seed = blank.seed;
  row.scenario = blank.scenario;
  row.planner = blank.planner;
  row.planner_type = blank.planner_type;
  row.planner_params = blank.planner_params;
  row.version = blank.version;
  if (std::isnan(row.fig[kSimWall])) row.fig[kSimWall] = wall;
  if (cancel.load() || wall > config.wall_limit_s) {
    row.status = "timeout";
    row.success = false;
    row.error = "run exceeded the wall limit of " + core::formatNumber(config.wall_limit_s) + " s";
  }
  if (row.status != "ok") row.success = false;
  return row;
}

// The threads of one process: runs pushed in are executed, each on one thread with its own cancel
// flag; take() hands back the finished rows and is the wall-limit watchdog.
// Own threads, not core::ThreadPool: that pool blocks its caller in run() and chunks an index range,
// while here each worker holds one whole run with its own cancel flag and the calling thread stays
// free to report progress, talk to other ranks and watch the wall limit.
class LocalPool {
 public:
  LocalPool(const BenchConfig& config, const std::vector<RunSpec>& all, const RunExecutor& executor, int threads)
      : config_(config), all_(all), executor_(executor) {
    for (int j = 0; j < threads; ++j) slots_.push_back(std::make_unique<Slot>());
    for (int j = 0; j < threads; ++j) threads_.emplace_back([this, j] { work(*slots_[j]); });
  }
  ~LocalPool() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closing_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  int threads() const { return static_cast<int>(slots_.size()); }
  void push(std::size_t run_index) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      queue_.push_back(run_index);
    }
    cv_.notify_all();
  }
  // Waits up to `timeout` for a finished run; returns every finished row not yet taken.
  std::vector<RunRow> take(std::chrono::microseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    done_cv_.wait_for(lock, timeout, [&] { return !done_.empty(); });
    const auto now = Clock::now();
    for (auto& slot : slots_)
      if (slot->busy && std::chrono::duration<double>(now - slot->started).count() > config_.wall_limit_s)
        slot->cancel = true;
    std::vector<RunRow> out;
    out.swap(done_);
    return out;
  }

 private:
  struct Slot {
    std::atomic<bool> cancel{false};
    bool busy = false;
    Clock::time_point started;
  };
  void work(Slot& slot) {
    for (;;) {
      std::size_t index;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return;
        index = queue_.front();
        queue_.pop_front();
        slot.cancel = false;
        slot.busy = true;
        slot.started = Clock::now();
      }
      RunRow row = executeOne(config_, all_.at(index), executor_, slot.cancel);
      {
        std::lock_guard<std::mutex> lock(mu_);
        done_.push_back(std::move(row));
        slot.busy = false;
      }
      done_cv_.notify_all();
    }
  }

  const BenchConfig& config_;
  const std::vector<RunSpec>& all_;
  const RunExecutor& executor_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable cv_, done_cv_;
  std::deque<std::size_t> queue_;
  std::vector<RunRow> done_;
  bool closing_ = false;
};

int threadCount(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::size_t parseIndex(const std::string& text) {
  std::size_t pos = 0;
  const unsigned long long v = std::stoull(text, &pos);
  if (pos != text.size()) throw std::runtime_error("malformed sweep message '" + text + "'");
  return static_cast<std::size_t>(v);
}

// A worker rank: announce the threads, run what rank 0 assigns, send every row back, leave on kStop.
SweepResult runWorker(const BenchConfig& config, const SweepOptions& options, const RunExecutor& executor) {
  const auto start = Clock::now();
  SweepTransport& net = *options.transport;
  const std::vector<RunSpec> all = enumerateRuns(config);
  SweepResult result;
  LocalPool pool(config, all, executor, threadCount(options.jobs));
  net.send(0, WireTag::kHello, std::to_string(pool.threads()));
  for (bool stop = false; !stop;) {
    for (const RunRow& row : pool.take(std::chrono::microseconds(500))) {
      net.send(0, WireTag::kResult, encodeRunRow(row));
      ++result.executed;
      if (row.status != "ok") ++result.failed;
    }
    while (auto m = net.poll()) {
      if (m->tag == WireTag::kAssign) {
        const std::size_t index = parseIndex(m->payload);
        if (index >= all.size()) throw std::runtime_error("sweep message: run index out of range");
        pool.push(index);
      } else if (m->tag == WireTag::kStop) {
        stop = true;
      }
    }
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

// A file that an interrupted sweep left with half a line at its end (the process died while
// appending), without that line: the run it belonged to runs again. Only the text: the file is
// rewritten once everything has been read and validated.
std::string withoutPartialLastLine(std::string s) {
  if (s.empty() || s.back() == '\n') return s;
  return s.substr(0, s.rfind('\n') + 1);
}

}  // namespace

std::vector<RunRow> readResumableRows(const std::string& out_dir) {
  const std::string runs_csv = (fs::path(out_dir) / "runs.csv").string();
  const std::string progress_csv = (fs::path(out_dir) / "progress.csv").string();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(runs_csv, ec))) return {};
  const std::string text = core::readInputFile(runs_csv, "runs.csv", core::kMaxDataFileBytes);
  const std::string kept = withoutPartialLastLine(text);
  // Not "empty file": the file has bytes, only no complete line (issue 32 blamed a 19-byte garbage file as empty).
  if (kept.empty() && !text.empty())
    throw InputError(runs_csv, 1, "no complete line in " + std::to_string(text.size()) + " bytes (no line break)",
                     "the runs.csv header, ended by a line break");
  std::vector<RunRow> rows = parseRunsCsv(kept, runs_csv);
  if (fs::exists(fs::symlink_status(progress_csv, ec)))
    parseProgressCsv(withoutPartialLastLine(core::readInputFile(progress_csv, "progress.csv", core::kMaxDataFileBytes)),
                     progress_csv, rows);
  return rows;
}

SweepResult runSweep(const BenchConfig& config, const SweepOptions& options, const RunExecutor& executor) {
  SweepTransport* net = options.transport && options.transport->size() > 1 ? options.transport : nullptr;
  if (net && net->rank() != 0) return runWorker(config, options, executor);

  const auto start = Clock::now();
  ensureWritableDir(options.out_dir);
  const std::string runs_csv = (fs::path(options.out_dir) / "runs.csv").string();
  const std::string progress_csv = (fs::path(options.out_dir) / "progress.csv").string();

  const std::vector<RunSpec> all = enumerateRuns(config);
  std::vector<RunSpec> runs;
  for (const RunSpec& spec : all)
    if (options.shard.contains(spec.index)) runs.push_back(spec);
  std::vector<std::size_t> position(all.size(), runs.size());  // run index -> into runs
  for (std::size_t i = 0; i < runs.size(); ++i) position[runs[i].index] = i;

  // Rows kept from a previous (interrupted) sweep, keyed by scenario, planner, seed.
  std::map<RunKey, RunRow> previous;
  if (options.resume)
    for (auto& r : readResumableRows(options.out_dir)) previous[keyOf(r)] = std::move(r);

  std::vector<RunRow> rows(runs.size());
  std::vector<bool> have(runs.size(), false);
  std::deque<std::size_t> queue;  // run indices still to hand out, in run order
  SweepResult result;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunRow blank = blankRow(config, runs[i]);
    const auto it = previous.find(keyOf(blank));
    if (it != previous.end()) {
      rows[i] = std::move(it->second);
      rows[i].run = runs[i].index;  // the index in this config's sweep
      have[i] = true;
      ++result.skipped;
    } else {
      queue.push_back(runs[i].index);
    }
  }
  const std::size_t to_run = queue.size();
  // Start the files with what is already known; completed rows are appended as they finish (in
  // completion order) so an interrupted sweep can resume, and the end rewrites both in run order.
  {
    std::vector<RunRow> known;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (have[i]) known.push_back(rows[i]);
    writeRunsCsv(runs_csv, known);
    writeProgressCsv(progress_csv, known);
  }

  ProgressReporter progress(options.progress, to_run);
  progress.begin(result.skipped);

  // Rank 0's own threads; with other ranks, as many as asked for (they share the queue with the
  // workers), alone no more than there are runs.
  int jobs = threadCount(options.jobs);
  if (!net) jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, to_run)));
  LocalPool pool(config, all, executor, to_run > 0 ? jobs : 0);
  for (int j = 0; j < pool.threads() && !queue.empty(); ++j) {
    pool.push(queue.front());
    queue.pop_front();
  }

  std::size_t reported = 0;
  // A finished row, from this process or a worker: into its place, appended to the files (the
  // curve first: a row counts as done once its runs.csv line is complete).
  auto record = [&](RunRow row) {
    const std::size_t i = row.run < position.size() ? position[row.run] : runs.size();
    if (i >= runs.size() || have[i]) throw std::runtime_error("sweep: a result for a run not handed out");
    appendText(progress_csv, progressCsvLines(row));
    appendText(runs_csv, toCsvLine(row) + "\n");
    ++result.executed;
    if (row.status != "ok") ++result.failed;
    progress.done(row);
    rows[i] = std::move(row);
    have[i] = true;
    ++reported;
  };

  CoordinatorStats& stats = result.coordinator;
  stats.ranks = net ? net->size() : 1;
  int hellos = 0;
  auto send = [&](int dest, WireTag tag, const std::string& payload) {
    net->send(dest, tag, payload);
    ++stats.messages;
    stats.bytes += payload.size();
  };
  auto last_tick = Clock::now();
  while (reported < to_run || (net && hellos < net->size() - 1)) {
    for (RunRow& row : pool.take(std::chrono::microseconds(net ? 500 : 200000))) {
      record(std::move(row));
      if (!queue.empty()) {
        pool.push(queue.front());
        queue.pop_front();
      }
    }
    if (net) {
      for (;;) {
        auto t0 = Clock::now();
        auto m = net->poll();
        if (!m) break;
        ++stats.messages;
        stats.bytes += m->payload.size();
        std::size_t free_threads = 0;
        if (m->tag == WireTag::kHello) {
          ++hellos;
          free_threads = parseIndex(m->payload);
        } else if (m->tag == WireTag::kResult) {
          RunRow row = decodeRunRow(m->payload);
          stats.handling_s += std::chrono::duration<double>(Clock::now() - t0).count();
          const auto t1 = Clock::now();
          record(std::move(row));
          stats.recording_s += std::chrono::duration<double>(Clock::now() - t1).count();
          t0 = Clock::now();
          ++stats.remote_runs;
          free_threads = 1;
        }
        for (; free_threads > 0 && !queue.empty(); --free_threads) {
          send(m->source, WireTag::kAssign, std::to_string(queue.front()));
          queue.pop_front();
        }
        stats.handling_s += std::chrono::duration<double>(Clock::now() - t0).count();
      }
    }
    if (Clock::now() - last_tick > std::chrono::milliseconds(200)) {
      progress.tick();
      last_tick = Clock::now();
    }
  }
  if (net)
    for (int r = 1; r < net->size(); ++r) send(r, WireTag::kStop, "");
  progress.finish();

  writeRunsCsv(runs_csv, rows);
  writeProgressCsv(progress_csv, rows);
  // The rows as the files hold them (numbers to 9 significant digits), so the tables made from them
  // equal those that `bench merge` or a resumed sweep makes from the same files, to the last digit.
  result.rows = readRunsCsv(runs_csv);
  readProgressCsv(progress_csv, result.rows);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace swarmform::benchmark
