#include "benchmark/sweep_progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace swarmform::benchmark {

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

ProgressReporter::ProgressReporter(ProgressMode mode, std::size_t total) : total_(total), start_(Clock::now()) {
  if (mode == ProgressMode::kAuto) mode = isatty(STDERR_FILENO) ? ProgressMode::kBar : ProgressMode::kLines;
  mode_ = mode;
}

void ProgressReporter::begin(std::size_t skipped) {
  if (mode_ == ProgressMode::kNone) return;
  if (mode_ == ProgressMode::kLines)
    std::fprintf(stderr, "bench: %zu runs to do%s\n", total_,
                 skipped ? (" (" + std::to_string(skipped) + " resumed)").c_str() : "");
  draw();
}

void ProgressReporter::done(const RunRow& row) {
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

void ProgressReporter::tick() { draw(); }

void ProgressReporter::finish() {
  if (mode_ == ProgressMode::kBar) {
    draw();
    std::fprintf(stderr, "\n");
  }
}

double ProgressReporter::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

double ProgressReporter::eta() const {
  return done_ == 0 ? kNaN : elapsed() / static_cast<double>(done_) * static_cast<double>(total_ - done_);
}

void ProgressReporter::draw() {
  if (mode_ != ProgressMode::kBar) return;
  constexpr int kWidth = 30;
  const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
  std::string bar(filled, '#');
  bar += std::string(kWidth - filled, '-');
  std::fprintf(stderr, "\rbench [%s] %zu/%zu  elapsed %s  ETA %s   ", bar.c_str(), done_, total_,
               formatDuration(elapsed()).c_str(), formatDuration(eta()).c_str());
  std::fflush(stderr);
}

}  // namespace swarmform::benchmark
