// The benchmark's one link to the simulator: a scenario + planner instance + seed -> runScenario ->
// one runs.csv row. Everything else in bench_* depends only on RunRow.
#include <cmath>
#include <filesystem>
#include <optional>

#include "benchmark/ompl_log.h"
#include "benchmark/run_pipeline.h"
#include "benchmark/sweep_runner.h"
#include "core/error.h"
#include "report/outputs.h"
#include "sim/metric_registry.h"
#include "sim/metric_table.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::benchmark {

using sim::loadScenario;
using sim::MetricsRow;
using sim::RunOptions;
using sim::RunResult;
using sim::runScenario;
using sim::RunSummary;
using sim::Scenario;

namespace {

using core::InputError;

// The run as the benchmark runs it: file + overrides, then seed, duration and planner instance.
sim::RunSetup benchSetup(const BenchConfig& config, const RunSpec& spec) {
  const BenchScenario& bs = config.scenarios.at(spec.scenario);
  const BenchPlanner& bp = config.planners.at(spec.planner);
  return sim::loadRunSetup(bs.file, bs.overrides, [&](Scenario& s) {
    s.seed = spec.seed;
    if (bs.time_limit_s > 0.0) s.duration = bs.time_limit_s;
    s.planner.id = bp.id;
    s.planner.type = bp.type;
    s.planner.params = bp.params;
    if (bp.time_budget_s > 0.0) s.planner.time_budget_s = bp.time_budget_s;
    if (bp.replan) s.replan.enabled = *bp.replan;
    s.success.entering = bs.success.entering;
    s.success.coverage = bs.success.coverage.value_or(0.0);
    s.success.within_s = bs.success.within_s;
  });
}

// First recorded time (<= within) at which `get` reaches `threshold`; nullopt when never.
template <typename Get>
std::optional<double> firstReach(const std::vector<MetricsRow>& rows, double threshold, double within, Get get) {
  for (const MetricsRow& m : rows) {
    if (m.t > within + 1e-9) break;
    if (get(m) >= threshold) return m.t;
  }
  return std::nullopt;
}

}  // namespace

// The adapter: RunResult -> RunRow (figures, success rule, progress samples).
void fillRow(const BenchScenario& bs, const Scenario& s, const collision::ObstacleWorld* world, const RunResult& rr,
             RunRow& row) {
  const RunSummary& sum = rr.summary;
  row.plan_status = std::string(planners::toString(rr.plan.status));
  sim::RunFigureInputs inputs(s, rr, world);
  const bool planned = inputs.planned();
  if (!planned && !rr.plan.message.empty()) row.error = rr.plan.message;

  const auto& figures = sim::runFigures();
  for (std::size_t f = 0; f < kFigureCount; ++f) row.fig[f] = figures[f].compute(inputs);
  row.plugin = sum.final_plugin;
  row.plugin.resize(sim::MetricRegistry::instance().all().size(), kNaN);

  // Success rule (exact per-step times for the 0.95 thresholds, recorded rows otherwise).
  const SuccessRule& rule = bs.success;
  const double within = rule.within_s > 0.0 ? rule.within_s : s.duration;
  auto reached = [&](double threshold, const std::optional<double>& t95, auto get) {
    if (std::abs(threshold - 0.95) < 1e-12) return t95.has_value() && *t95 <= within + 1e-9;
    return firstReach(rr.metrics, threshold, within, get).has_value();
  };
  bool ok = planned && !sum.cancelled;
  ok = ok && reached(rule.entering, sum.t_enter95_s, [](const MetricsRow& m) { return m.entering; });
  if (rule.coverage)
    ok = ok && reached(*rule.coverage, sum.t_cover95_s, [](const MetricsRow& m) { return m.coverage; });
  if (rule.max_collisions) ok = ok && static_cast<long>(sum.collisions) <= *rule.max_collisions;
  row.success = ok;

  // Progress samples for the OMPL log: about every 0.5 s of simulated time, and the last state.
  double next_t = 0.0;
  for (std::size_t k = 0; k < rr.metrics.size(); ++k) {
    const MetricsRow& m = rr.metrics[k];
    if (m.t + 1e-9 >= next_t || k + 1 == rr.metrics.size()) {
      if (row.progress.empty() || m.t > row.progress.back()[0]) {
        ProgressSample p{m.t};
        for (std::size_t j = 0; j < sim::kProgressMetrics.size(); ++j)
          p[1 + j] = m.*sim::stepMetrics()[sim::kProgressMetrics[j]].value;
        row.progress.push_back(p);
      }
      next_t = m.t + 0.5;
    }
  }
}


void validateScenarios(BenchConfig& config) {
  for (BenchScenario& bs : config.scenarios) {
    const Scenario s = loadScenario(bs.file, bs.overrides);
    if (s.dimensions == 3)
      throw InputError(config.file, bs.line, "scenario '" + bs.name + "' is 3D; the bench runs the swarm, which flies in 2D only",
                       "a 2D scenario (map.bounds with 4 numbers)");
    if (bs.time_limit_s <= 0.0) bs.time_limit_s = s.duration;
    if (bs.time_limit_s < s.dt)
      throw InputError(config.file, bs.line, "scenario '" + bs.name + "': time_limit_s is shorter than one step dt");
    if (bs.success.within_s <= 0.0) bs.success.within_s = bs.time_limit_s;
    if (bs.success.within_s > bs.time_limit_s + 1e-9)
      throw InputError(config.file, bs.line, "scenario '" + bs.name + "': success.within_s is past the time limit",
                       "within_s <= time_limit_s");
  }
}

RunRow executePipelineRun(const BenchConfig& config, const RunSpec& spec, const std::atomic<bool>& cancel) {
  return executeAndKeepRun(config, spec, cancel, std::string());
}

std::string keptRunFolder(const BenchConfig& config, const RunSpec& spec) {
  return "runs/" + safeFileName(config.scenarios.at(spec.scenario).name) + "/" +
         safeFileName(config.planners.at(spec.planner).id) + "/seed_" + std::to_string(spec.seed);
}

RunRow executeAndKeepRun(const BenchConfig& config, const RunSpec& spec, const std::atomic<bool>& cancel,
                         const std::string& keep_root) {
  RunRow row = blankRow(config, spec);
  const sim::RunSetup setup = benchSetup(config, spec);
  RunOptions options;
  options.threads = 1;  // the sweep runs one scenario per core
  options.record_trajectories = true;
  options.record_metrics = true;
  options.metrics_every_step = true;
  options.cancel = &cancel;
  const RunResult rr = runScenario(setup, options);
  fillRow(config.scenarios.at(spec.scenario), setup.scenario, setup.world.get(), rr, row);
  if (rr.summary.cancelled || rr.plan.status == planners::PlanStatus::kCancelled) {
    row.status = "timeout";
    row.success = false;
  }
  if (!keep_root.empty()) {
    report::OutputOptions out;
    out.figures = false;  // the run's page and data; figures would cost more than the run
    report::writeRunOutputs((std::filesystem::path(keep_root) / keptRunFolder(config, spec)).string(), setup.scenario,
                            rr, out);
  }
  return row;
}

}  // namespace swarmform::benchmark
