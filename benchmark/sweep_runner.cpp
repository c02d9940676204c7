#include "benchmark/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <tuple>

#include "core/csv.h"
#include "core/error.h"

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

SweepResult runSweep(const BenchConfig& config, const SweepOptions& options, const RunExecutor& executor) {
  const auto start = Clock::now();
  ensureWritableDir(options.out_dir);
  const std::string runs_csv = (fs::path(options.out_dir) / "runs.csv").string();
  const std::string progress_csv = (fs::path(options.out_dir) / "progress.csv").string();

  std::vector<RunSpec> runs;
  for (const RunSpec& spec : enumerateRuns(config))
    if (options.shard.contains(spec.index)) runs.push_back(spec);

  // Rows kept from a previous (interrupted) sweep, keyed by scenario, planner, seed.
  std::map<RunKey, RunRow> previous;
  if (options.resume && fs::exists(runs_csv)) {
    std::vector<RunRow> old = readRunsCsv(runs_csv);
    readProgressCsv(progress_csv, old);
    for (auto& r : old) previous[keyOf(r)] = std::move(r);
  }

  std::vector<RunRow> rows(runs.size());
  std::vector<bool> have(runs.size(), false);
  std::vector<std::size_t> pending;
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
      pending.push_back(i);
    }
  }
  // Start the files with what is already known; completed rows are appended as they finish (in
  // completion order) so an interrupted sweep can resume, and the end rewrites both in run order.
  {
    std::vector<RunRow> known;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (have[i]) known.push_back(rows[i]);
    writeRunsCsv(runs_csv, known);
    writeProgressCsv(progress_csv, known);
  }

  ProgressReporter progress(options.progress, pending.size());
  progress.begin(result.skipped);

  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, pending.size())));

  struct Slot {
    std::atomic<bool> cancel{false};
    bool busy = false;
    Clock::time_point started;
  };
  std::vector<std::unique_ptr<Slot>> slots;
  for (int j = 0; j < jobs; ++j) slots.push_back(std::make_unique<Slot>());

  std::mutex mu;
  std::condition_variable cv;
  std::size_t next = 0;
  std::vector<std::size_t> completed;  // indices into rows, not yet reported

  auto worker = [&](int j) {
    Slot& slot = *slots[j];
    for (;;) {
      std::size_t i;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (next >= pending.size()) return;
        i = pending[next++];
        slot.cancel = false;
        slot.busy = true;
        slot.started = Clock::now();
      }
      const RunSpec& spec = runs[i];
      RunRow row;
      const auto t0 = Clock::now();
      try {
        row = executor(config, spec, slot.cancel);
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
      // Identification always comes from the spec, whatever the executor filled in.
      const RunRow blank = blankRow(config, spec);
      row.run = blank.run;
      row.seed = blank.seed;
      row.scenario = blank.scenario;
      row.planner = blank.planner;
      row.planner_type = blank.planner_type;
      row.planner_params = blank.planner_params;
      row.version = blank.version;
      if (std::isnan(row.fig[kSimWall])) row.fig[kSimWall] = wall;
      if (slot.cancel.load() || wall > config.wall_limit_s) {
        row.status = "timeout";
        row.success = false;
        row.error = "run exceeded the wall limit of " + core::formatNumber(config.wall_limit_s) + " s";
      }
      if (row.status != "ok") row.success = false;
      {
        std::lock_guard<std::mutex> lock(mu);
        rows[i] = std::move(row);
        slot.busy = false;
        completed.push_back(i);
      }
      cv.notify_all();
    }
  };

  // Own threads, not core::ThreadPool: that pool blocks its caller in run() and chunks an index range,
  // while here each worker holds one whole run with its own cancel flag and this thread stays free
  // to report progress and be the wall-limit watchdog.
  std::vector<std::thread> threads;
  if (!pending.empty())
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker, j);

  std::size_t reported = 0;
  while (reported < pending.size()) {
    std::vector<std::size_t> batch;
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return !completed.empty(); });
      batch.swap(completed);
      // Watchdog: a run past the wall limit is asked to stop.
      const auto now = Clock::now();
      for (auto& slot : slots)
        if (slot->busy && std::chrono::duration<double>(now - slot->started).count() > config.wall_limit_s)
          slot->cancel = true;
    }
    for (std::size_t i : batch) {
      const RunRow& row = rows[i];
      appendText(runs_csv, toCsvLine(row) + "\n");
      appendText(progress_csv, progressCsvLines(row));
      have[i] = true;
      ++result.executed;
      if (row.status != "ok") ++result.failed;
      progress.done(row);
      ++reported;
    }
    if (batch.empty()) progress.tick();
  }
  for (auto& t : threads) t.join();
  progress.finish();

  writeRunsCsv(runs_csv, rows);
  writeProgressCsv(progress_csv, rows);
  result.rows = std::move(rows);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace swarmform::benchmark
