#include "benchmark/sweep_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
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

#include "core/error.h"
#include "collision/world.h"

namespace swarmform::benchmark {


namespace {

using core::InputError;
using core::Vec2;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The columns before the figures / between them, in file order.
const std::vector<std::string> kLeading = {"run",      "seed",    "planner", "planner_type", "planner_params",
                                           "scenario", "version", "status",  "plan_status"};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Splits one CSV line (RFC 4180 quotes; fields never contain newlines here).
bool splitCsv(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(std::move(cur));
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(std::move(cur));
  return !quoted;
}

double parseNumberField(const std::string& s, const std::string& path, int line, const std::string& column) {
  if (s.empty()) return kNaN;
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size())
    throw InputError(path, line, "column '" + column + "' = '" + s + "' is not a number");
  return v;
}

// A run index or seed column: a whole number that fits exactly in a double (converting anything else,
// "inf" or an empty field's NaN included, to an integer would be undefined).
bool wholeNumber(double v) { return v >= 0.0 && v <= 9007199254740992.0 && v == std::floor(v); }

std::size_t runIndexField(const std::string& s, const std::string& path, int line) {
  const double v = parseNumberField(s, path, line, "run");
  if (!wholeNumber(v)) throw InputError(path, line, "column 'run' = '" + s + "' is not a run index", "an integer >= 0");
  return static_cast<std::size_t>(v);
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return s;
}

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

// A previous row is reused only for the same scenario, planner instance (same type and parameters) and seed.
using RunKey = std::tuple<std::string, std::string, std::string, std::string, std::uint64_t>;
RunKey keyOf(const RunRow& r) { return {r.scenario, r.planner, r.planner_type, r.planner_params, r.seed}; }

}  // namespace

const std::array<FigureInfo, kFigureCount>& figureInfo() {
  static const std::array<FigureInfo, kFigureCount> info = {{
      {"plan_time_s", "plan time (s)", false, true, false},
      {"path_length_m", "path length (m)", false, false, false},
      {"path_clearance_m", "clearance (m)", true, false, false},
      {"waypoints", "waypoints", false, false, true},
      {"smoothness_rad", "turning (rad)", false, false, false},
      {"t_enter95_s", "t enter95 (s)", false, false, false},
      {"t_cover95_s", "t cover95 (s)", false, false, false},
      {"final_coverage", "coverage", true, false, false},
      {"final_entering", "entering", true, false, false},
      {"final_uniformity", "uniformity", false, false, false},
      {"collisions", "collisions", false, false, true},
      {"min_separation_m", "min sep (m)", true, false, false},
      {"transit_s", "transit (s)", false, false, false},
      {"sim_wall_s", "wall (s)", false, true, false},
  }};
  return info;
}

std::string formatNumber(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::vector<std::string> runColumns() {
  std::vector<std::string> cols = kLeading;
  const auto& info = figureInfo();
  for (std::size_t f = 0; f < kFigureCount; ++f) {
    cols.push_back(info[f].column);
    if (f == kSmoothness) cols.push_back("success");
  }
  cols.push_back("error");
  return cols;
}

std::string runCsvHeader() {
  std::string s;
  for (const auto& c : runColumns()) s += (s.empty() ? "" : ",") + c;
  return s;
}

std::string toCsvLine(const RunRow& r) {
  std::string s = std::to_string(r.run) + "," + std::to_string(r.seed) + "," + csvField(r.planner) + "," +
                  csvField(r.planner_type) + "," + csvField(r.planner_params) + "," + csvField(r.scenario) + "," +
                  csvField(r.version) + "," + csvField(r.status) + "," + csvField(r.plan_status);
  for (std::size_t f = 0; f < kFigureCount; ++f) {
    s += ',';
    s += formatNumber(r.fig[f]);
    if (f == kSmoothness) s += r.success ? ",1" : ",0";
  }
  s += ',';
  s += csvField(oneLine(r.error));
  return s;
}

std::vector<RunRow> readRunsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read runs.csv");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, "empty file", "the runs.csv header");
  std::vector<std::string> header;
  splitCsv(line, header);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < header.size(); ++i) index[header[i]] = i;
  for (const auto& c : runColumns())
    if (index.count(c) == 0) throw InputError(path, 1, "missing column '" + c + "'", runCsvHeader());
  std::vector<RunRow> rows;
  std::vector<std::string> f;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    if (!splitCsv(line, f) || f.size() != header.size())
      throw InputError(path, lineno, "malformed row (" + std::to_string(f.size()) + " fields)",
                       std::to_string(header.size()) + " fields");
    auto get = [&](const std::string& c) -> const std::string& { return f[index[c]]; };
    RunRow r;
    const double run = parseNumberField(get("run"), path, lineno, "run");
    const double seed = parseNumberField(get("seed"), path, lineno, "seed");
    if (!(run >= 0) || !(seed >= 0)) throw InputError(path, lineno, "missing run or seed");
    if (!wholeNumber(run) || !wholeNumber(seed))
      throw InputError(path, lineno, "run '" + get("run") + "' or seed '" + get("seed") + "' is not a whole number",
                       "integers >= 0");
    r.run = static_cast<std::size_t>(run);
    r.seed = std::strtoull(get("seed").c_str(), nullptr, 10);
    r.planner = get("planner");
    r.planner_type = get("planner_type");
    r.planner_params = get("planner_params");
    r.scenario = get("scenario");
    r.version = get("version");
    r.status = get("status");
    r.plan_status = get("plan_status");
    r.success = get("success") == "1" || get("success") == "true";
    const auto& info = figureInfo();
    for (std::size_t k = 0; k < kFigureCount; ++k)
      r.fig[k] = parseNumberField(get(info[k].column), path, lineno, info[k].column);
    r.error = get("error");
    rows.push_back(std::move(r));
  }
  return rows;
}

void writeRunsCsv(const std::string& path, const std::vector<RunRow>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, "cannot write runs.csv");
    out << runCsvHeader() << "\n";
    for (const auto& r : rows) out << toCsvLine(r) << "\n";
    if (!out) throw InputError(path, 0, "cannot write runs.csv");
  }
  fs::rename(tmp, path);
}

void writeProgressCsv(const std::string& path, const std::vector<RunRow>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, "cannot write progress.csv");
    out << "run,t,entering,coverage\n";
    for (const auto& r : rows)
      for (const auto& p : r.progress)
        out << r.run << "," << formatNumber(p[0]) << "," << formatNumber(p[1]) << "," << formatNumber(p[2]) << "\n";
    if (!out) throw InputError(path, 0, "cannot write progress.csv");
  }
  fs::rename(tmp, path);
}

void readProgressCsv(const std::string& path, std::vector<RunRow>& rows) {
  std::ifstream in(path);
  if (!in) return;  // optional
  std::map<std::size_t, std::size_t> by_run;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    by_run[rows[i].run] = i;
    rows[i].progress.clear();
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> f;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (!splitCsv(line, f) || f.size() != 4) throw InputError(path, lineno, "malformed row", "run,t,entering,coverage");
    const std::size_t run = runIndexField(f[0], path, lineno);
    const auto it = by_run.find(run);
    if (it == by_run.end()) continue;
    rows[it->second].progress.push_back({parseNumberField(f[1], path, lineno, "t"),
                                         parseNumberField(f[2], path, lineno, "entering"),
                                         parseNumberField(f[3], path, lineno, "coverage")});
  }
}

// ---- Path metrics ------------------------------------------------------------------------------------

PathMetrics computePathMetrics(const std::vector<Vec2>& path, const collision::ObstacleWorld* world) {
  PathMetrics m;
  m.waypoints = path.size();
  for (std::size_t i = 1; i < path.size(); ++i) m.length += distance(path[i - 1], path[i]);
  // Turning angles between consecutive non-degenerate segments.
  Vec2 prev{};
  bool have_prev = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    if (d.norm() <= 1e-12) continue;
    if (have_prev) m.smoothness += std::abs(std::atan2(prev.cross(d), prev.dot(d)));
    prev = d;
    have_prev = true;
  }
  if (world == nullptr || world->empty() || path.empty()) return m;
  double clearance = std::numeric_limits<double>::infinity();
  for (const Vec2& p : path) clearance = std::min(clearance, world->nearest(p).distance);
  for (std::size_t i = 1; i < path.size() && clearance > 0.0; ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    // The vertices bound the segment's clearance from above; bisect below the current minimum.
    if (world->segmentFree(a, b, clearance)) continue;
    if (!world->segmentFree(a, b, 0.0)) {
      // The segment crosses an obstacle: report the deepest penetration at 1 cm samples.
      const double len = distance(a, b);
      const int n = std::max(1, static_cast<int>(std::ceil(len / 0.01)));
      for (int k = 0; k <= n; ++k)
        clearance = std::min(clearance, world->nearest(a + (b - a) * (double(k) / n)).distance);
      clearance = std::min(clearance, 0.0);
      continue;
    }
    double lo = 0.0, hi = clearance;  // free at lo, not free at hi
    while (hi - lo > 1e-7) {
      const double mid = 0.5 * (lo + hi);
      (world->segmentFree(a, b, mid) ? lo : hi) = mid;
    }
    clearance = lo;
  }
  m.clearance = clearance;
  return m;
}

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

class ProgressReporter {
 public:
  ProgressReporter(ProgressMode mode, std::size_t total) : total_(total), start_(Clock::now()) {
    if (mode == ProgressMode::kAuto) mode = isatty(STDERR_FILENO) ? ProgressMode::kBar : ProgressMode::kLines;
    mode_ = mode;
  }
  void begin(std::size_t skipped) {
    if (mode_ == ProgressMode::kNone) return;
    if (mode_ == ProgressMode::kLines)
      std::fprintf(stderr, "bench: %zu runs to do%s\n", total_,
                   skipped ? (" (" + std::to_string(skipped) + " resumed)").c_str() : "");
    draw();
  }
  void done(const RunRow& row) {
    ++done_;
    if (mode_ == ProgressMode::kLines) {
      std::fprintf(stderr, "bench: [%zu/%zu] %s / %s / seed %llu: %s%s%s  (elapsed %s, ETA %s)\n", done_, total_,
                   row.scenario.c_str(), row.planner.c_str(), static_cast<unsigned long long>(row.seed),
                   row.status.c_str(), row.status == "ok" ? (row.success ? " success" : " fail") : "",
                   row.status == "ok" ? "" : (": " + row.error).c_str(), formatDuration(elapsed()).c_str(),
                   formatDuration(eta()).c_str());
      std::fflush(stderr);
    } else {
      draw();
    }
  }
  void tick() { draw(); }
  void finish() {
    if (mode_ == ProgressMode::kBar) {
      draw();
      std::fprintf(stderr, "\n");
    }
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double eta() const { return done_ == 0 ? kNaN : elapsed() / done_ * (total_ - done_); }
  void draw() {
    if (mode_ != ProgressMode::kBar) return;
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::string bar(filled, '#');
    bar += std::string(kWidth - filled, '-');
    std::fprintf(stderr, "\rbench [%s] %zu/%zu  elapsed %s  ETA %s   ", bar.c_str(), done_, total_,
                 formatDuration(elapsed()).c_str(), formatDuration(eta()).c_str());
    std::fflush(stderr);
  }

  ProgressMode mode_;
  std::size_t total_;
  std::size_t done_ = 0;
  Clock::time_point start_;
};

void appendLine(const std::string& path, const std::string& line) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << line << "\n";
}

}  // namespace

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
        row.error = "run exceeded the wall limit of " + formatNumber(config.wall_limit_s) + " s";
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
      appendLine(runs_csv, toCsvLine(row));
      {
        std::ofstream out(progress_csv, std::ios::binary | std::ios::app);
        for (const auto& p : row.progress)
          out << row.run << "," << formatNumber(p[0]) << "," << formatNumber(p[1]) << "," << formatNumber(p[2]) << "\n";
      }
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
