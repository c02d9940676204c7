#pragma once
// What a sweep prints on stderr while it runs: a redrawn bar (terminal) or one line per finished
// run, with the elapsed time and an estimate of the time left.
#include <chrono>
#include <cstddef>
#include <string>

#include "benchmark/run_row.h"

namespace swarmform::benchmark {

enum class ProgressMode { kAuto, kBar, kLines, kNone };

// "m:ss" or "h:mm:ss"; "--:--" for a negative or unknown duration.
std::string formatDuration(double seconds);

class ProgressReporter {
 public:
  // kAuto: a bar when stderr is a terminal, lines otherwise. `total`: the runs to execute.
  ProgressReporter(ProgressMode mode, std::size_t total);
  void begin(std::size_t skipped);  // `skipped`: rows kept from a previous sweep
  void done(const RunRow& row);
  void tick();  // redraws the bar (the elapsed time moves on)
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const;
  double eta() const;
  void draw();

  ProgressMode mode_;
  std::size_t total_;
  std::size_t done_ = 0;
  Clock::time_point start_;
};

}  // namespace swarmform::benchmark
