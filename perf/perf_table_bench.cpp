// Prints the performance table of docs/performance.md (issue 6) as Markdown: for each N, the full
// step (advance + metrics every step) on 1 and 2 threads after the warm-up, agent-steps per second,
// ns per agent-step, the ratio to N = 300, the metrics' share of the step, and whether 2 threads
// gave the same positions (bit for bit) as 1; then the paper scenario's run time.
// Each figure is the best of --reps repetitions (the machine may be shared; the best is the least
// disturbed). Not a Google Benchmark binary: it prints one table.
//   build-perf/bench/perf_table_bench                      # N = 30 300 3000 10000 30000 100000
//   build-perf/bench/perf_table_bench --n 30,300 --reps 5 --budget 2e6
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "formation/controller.h"
#include "perf/scale_case.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarmform::perf::ScaleCase;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU time of the calling thread (s): on a shared machine the 1-thread figure that waiting for a core
// does not inflate.
double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Row {
  std::string law;  // the controller
  std::size_t n = 0;
  double ns1 = 0, ns2 = 0;   // ns per agent-step (wall), 1 / 2 threads
  double cpu1 = 0;           // ns per agent-step, CPU time of the 1-thread run
  double metrics_share = 0;  // evaluate / (advance + evaluate), 1 thread
  bool identical = false;    // 2-thread positions == 1-thread positions after the same steps
  double degree = 0;         // mean neighbours within r_sense
  double entering = 0, coverage = 0;
};

// Best-of-reps ns per agent-step of `steps` full steps; also the share of evaluate() in them.
double timeSteps(ScaleCase& c, std::size_t steps, int reps, double* metrics_share, double* cpu_ns) {
  const double n = static_cast<double>(c.sim->size());
  double best = 1e300, best_share = 0.0, best_cpu = 1e300;
  for (int r = 0; r < reps; ++r) {
    double adv = 0.0, eval = 0.0;
    const double cpu0 = threadCpu();
    for (std::size_t k = 0; k < steps; ++k) {
      const auto t0 = Clock::now();
      c.sim->advance();
      const auto t1 = Clock::now();
      c.last = c.sim->evaluate();
      adv += std::chrono::duration<double>(t1 - t0).count();
      eval += since(t1);
    }
    best_cpu = std::min(best_cpu, threadCpu() - cpu0);
    const double total = adv + eval;
    if (total < best) best = total, best_share = eval / total;
  }
  if (metrics_share) *metrics_share = best_share;
  if (cpu_ns) *cpu_ns = best_cpu * 1e9 / (n * static_cast<double>(steps));
  return best * 1e9 / (n * static_cast<double>(steps));
}

std::vector<std::string> parseNames(const char* s) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* p = s;; ++p) {
    if (*p == ',' || *p == '\0') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (*p == '\0') break;
    } else {
      cur += *p;
    }
  }
  return out;
}

std::vector<std::size_t> parseList(const char* s) {
  std::vector<std::size_t> out;
  std::string cur;
  for (const char* p = s;; ++p) {
    if (*p == ',' || *p == '\0') {
      if (!cur.empty()) out.push_back(static_cast<std::size_t>(std::stoull(cur)));
      cur.clear();
      if (*p == '\0') break;
    } else {
      cur += *p;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> ns{30, 300, 3000, 10000, 30000, 100000};
  int reps = 3;
  double budget = 1e6;  // agent-steps per repetition (at least 10 steps)
  int paper_reps = 10;
  // The default law first, then the literal paper law on the same agents (its own rows).
  std::vector<std::string> laws{swarmform::formation::defaultControllerName(), "paper"};
  for (int k = 1; k < argc; ++k) {
    const bool more = k + 1 < argc;
    if (!std::strcmp(argv[k], "--n") && more) {
      ns = parseList(argv[++k]);
    } else if (!std::strcmp(argv[k], "--reps") && more) {
      reps = std::max(1, std::atoi(argv[++k]));
    } else if (!std::strcmp(argv[k], "--budget") && more) {
      budget = std::max(1.0, std::atof(argv[++k]));
    } else if (!std::strcmp(argv[k], "--controllers") && more) {
      laws = parseNames(argv[++k]);
    } else if (!std::strcmp(argv[k], "--paper-reps") && more) {
      paper_reps = std::max(0, std::atoi(argv[++k]));
    } else {
      std::fprintf(stderr,
                   "usage: %s [--n 30,300,...] [--reps R] [--budget AGENT_STEPS] [--controllers guided,paper] [--paper-reps R]\n"
                   "prints the Markdown performance table (docs/performance.md)\n",
                   argv[0]);
      return 2;
    }
  }
  try {
    std::vector<Row> rows;
    for (const std::string& law : laws)
    for (const std::size_t n : ns) {
      const std::size_t steps = std::max<std::size_t>(10, static_cast<std::size_t>(budget / static_cast<double>(n)));
      Row row;
      row.law = law;
      row.n = n;
      auto one = swarmform::perf::makeScaleCase(n, 1, swarmform::perf::kWarmupSteps, law);
      row.ns1 = timeSteps(*one, steps, reps, &row.metrics_share, &row.cpu1);
      auto two = swarmform::perf::makeScaleCase(n, 2, swarmform::perf::kWarmupSteps, law);
      row.ns2 = timeSteps(*two, steps, reps, nullptr, nullptr);
      row.identical =
          one->sim->positions() == two->sim->positions() && one->sim->velocities() == two->sim->velocities();
      row.degree = static_cast<double>(one->sim->neighbours().index.size()) / static_cast<double>(n);
      row.entering = one->last.entering;
      row.coverage = one->last.coverage;
      rows.push_back(row);
      std::fprintf(stderr, "%s, N = %zu done (%zu steps x %d reps, 1 and 2 threads)\n", law.c_str(), n, steps, reps);
    }
    std::printf(
        "| law | N | agent-steps/s, 1 thread | agent-steps/s, 2 threads | 2-thread speed-up | ns/agent-step (1 thr) "
        "| ratio to N=300 | ns/agent-step (1 thr, CPU time) | ratio to N=300 (CPU) | metrics share "
        "| 2 thr == 1 thr | mean degree | entering |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|---:|---:|\n");
    for (const Row& r : rows) {
      // The ratios are to N = 300 under the same law.
      double ref = 0.0, ref_cpu = 0.0;
      for (const Row& o : rows)
        if (o.n == 300 && o.law == r.law) ref = o.ns1, ref_cpu = o.cpu1;
      char ratio[32] = "-", ratio_cpu[32] = "-";
      if (ref > 0) std::snprintf(ratio, sizeof ratio, "%.2f", r.ns1 / ref);
      if (ref_cpu > 0) std::snprintf(ratio_cpu, sizeof ratio_cpu, "%.2f", r.cpu1 / ref_cpu);
      std::printf("| %s | %zu | %.3g M | %.3g M | %.2fx | %.0f | %s | %.0f | %s | %.1f%% | %s | %.1f | %.2f |\n",
                  r.law.c_str(), r.n,
                  1e3 / r.ns1, 1e3 / r.ns2, r.ns1 / r.ns2, r.ns1, ratio, r.cpu1, ratio_cpu, 100.0 * r.metrics_share,
                  r.identical ? "yes" : "NO", r.degree, r.entering);
    }

    if (paper_reps > 0) {
      const swarmform::sim::Scenario s = swarmform::sim::loadScenario(swarmform::perf::scaleScenarioPath(30));
      for (int threads : {1, 2}) {
        swarmform::sim::RunOptions opt;
        opt.threads = threads;
        double best_sim = 1e300, best_wall = 1e300, best_cpu = 1e300;
        for (int r = 0; r < paper_reps; ++r) {
          const double cpu0 = threadCpu();
          const swarmform::sim::RunResult res = swarmform::sim::runScenario(s, opt);
          best_cpu = std::min(best_cpu, threadCpu() - cpu0);
          best_sim = std::min(best_sim, res.summary.sim_time_s);
          best_wall = std::min(best_wall, res.summary.wall_time_s);
        }
        std::printf(
            "\npaper scenario (30 agents, %zu steps, A*), %d thread%s: simulation %.2f ms, "
            "runScenario (world + plan + simulation) %.2f ms wall, %.2f ms CPU of the main thread "
            "(best of %d)\n",
            s.steps(), threads, threads > 1 ? "s" : "", 1e3 * best_sim, 1e3 * best_wall, 1e3 * best_cpu, paper_reps);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perf_table_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
