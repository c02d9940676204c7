// swarmform run: load a scenario, plan, fly the swarm, write the run's files.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "formation/controller.h"
#include "report/output_folder.h"
#include "report/outputs.h"
#include "report/video.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/warnings.h"

namespace swarmform::apps {

namespace {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
  std::string planner;
  std::string controller;
  long long seed = -1;
  int threads = 1;
  bool quiet = false;
  bool no_figures = false;
  bool no_replay = false;
  std::string video;
  bool force = false;
  std::vector<std::string> formats = {"png"};
};

std::string seconds(const std::optional<double>& t) {
  if (!t) return "never";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", *t);
  return buf;
}

int runCommand(const RunArgs& a) {
  std::vector<std::string> overrides = a.sets;
  // Explicit flags win over --set (applied after it); their errors name the flag as typed.
  std::vector<std::pair<std::string, std::string>> flags;  // {the --set it became, the flag}
  if (a.seed >= 0) flags.push_back({"seed=" + std::to_string(a.seed), "--seed " + std::to_string(a.seed)});
  if (!a.planner.empty()) flags.push_back({"planner.id=" + a.planner, "--planner " + a.planner});
  if (!a.controller.empty()) flags.push_back({"controller.name=" + a.controller, "--controller " + a.controller});
  for (const auto& f : flags) overrides.push_back(f.first);
  const sim::RunSetup setup = [&] {
    try {
      return sim::loadRunSetup(a.scenario, overrides);
    } catch (const core::InputError& e) {
      for (const auto& [set, flag] : flags)
        if (e.file() == "--set " + set) throw core::InputError(flag, 0, e.problem(), e.expected());
      throw;
    }
  }();
  const sim::Scenario& scenario = setup.scenario;
  sim::requirePlanarRun(scenario);
  const std::string dir = a.out.empty() ? "out/" + scenario.name : a.out;
  // Every option is checked before the run: a refused folder or video name costs nothing.
  report::OutputFolder folder = report::OutputFolder::check(dir, report::FolderKind::kRun, a.force);
  if (!a.video.empty()) report::checkVideoTarget(a.video, a.force);
  sim::RunOptions options;
  options.threads = a.threads;
  for (const std::string& w : sim::scenarioWarnings(scenario)) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const sim::RunResult result = sim::runScenario(setup, options);
  for (const std::string& w : sim::runWarnings(scenario, result)) std::fprintf(stderr, "warning: %s\n", w.c_str());
  report::OutputOptions out_options;
  out_options.figures = !a.no_figures;
  out_options.replay = !a.no_replay;
  out_options.figure_formats = a.formats;
  out_options.threads = a.threads;
  folder.prepare();  // the earlier run's files go, the user's stay
  report::writeRunOutputs(dir, scenario, result, out_options);
  if (!a.video.empty()) report::writeVideo(a.video, scenario, result);
  folder.commit();

  const sim::RunSummary& s = result.summary;
  const bool planned = planners::solved(result.plan.status);
  if (!a.quiet) {
    std::printf("%s: %zu agents, seed %llu, planner %s (%s): %s", scenario.name.c_str(), result.n,
                static_cast<unsigned long long>(result.seed), result.planner_id.c_str(), result.planner_type.c_str(),
                std::string(planners::toString(result.plan.status)).c_str());
    if (planned) {
      std::printf(", %.2f m in %.3f s\n", result.plan.length, result.plan.time_s);
    } else {
      std::printf("\n");
    }
    if (planned) {
      std::printf("controller %s, layer %s: final entering %.3f, coverage %.3f, uniformity %.3f at t = %.2f s\n",
                  result.controller.c_str(), s.placement_mode.c_str(), s.final_entering, s.final_coverage,
                  s.final_uniformity, static_cast<double>(s.steps) * scenario.dt);
      std::printf(
          "t_enter95 %s, t_cover95 %s; collisions %zu; min separation %.3f m; min obstacle clearance %.3f m; "
          "path tracking %.3f m (mean)\n",
          seconds(s.t_enter95_s).c_str(), seconds(s.t_cover95_s).c_str(), s.collisions, s.min_separation_m,
          s.min_obstacle_clearance_m, s.path_tracking_error_m);
    }
    if (result.dynamic) {
      // One line per later plan: when, why, and whether the swarm took it (docs/dynamic.md).
      std::printf("dynamic: %zu replans, %zu obstacles discovered, %zu collisions with moving obstacles\n", s.replans,
                  result.discoveries.size(), s.moving_obstacle_collisions);
      for (std::size_t k = 1; k < result.plans.size(); ++k) {
        const sim::PlanRecord& p = result.plans[k];
        std::printf("  replan at %.2f s (%s): %s, %.2f m%s\n", p.t_s, p.trigger.c_str(),
                    std::string(planners::toString(p.result.status)).c_str(), p.result.length,
                    p.adopted ? "" : ", kept the old path");
      }
    }
    std::printf("wall %.3f s; outputs in %s\n", s.wall_time_s, dir.c_str());
  }
  // Why a run failed, for every kind of failure, on stderr (also with --quiet): one line.
  if (!planned) {
    std::fprintf(stderr, "failed: plan %s%s%s (exit 1; outputs in %s)\n",
                 std::string(planners::toString(result.plan.status)).c_str(), result.plan.message.empty() ? "" : ": ",
                 result.plan.message.c_str(), dir.c_str());
  } else if (!s.success) {
    std::fprintf(stderr, "failed: the swarm missed the scenario's success criterion (exit 1; outputs in %s)\n",
                 dir.c_str());
  }
  // 1 for a failed run: no path, or the swarm missed the scenario's success criterion.
  return planned && s.success ? 0 : 1;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd =
      app.add_subcommand("run",
                         "Run a scenario: plan the global path, fly the swarm along it and let it form the shape.\n"
                         "Writes DIR/summary.json, metrics.csv, trajectories.csv, path.csv, three figures and replay.html.\n"
                         "Exit code: 0 success, 1 a failed run: no path or the success criterion missed (outputs still\n"
                         "written; plan.status and success in summary.json say which), 2 bad input (also an --out\n"
                         "folder that may not be overwritten).");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file (see docs/scenario.md)")->required();
  cmd->add_option("--seed", args->seed,
                  "Master seed (overrides the scenario's `seed`); every random stream derives from it")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--planner", args->planner,
                  "Planner instance id from planner.instances, or a planner type id with its defaults "
                  "(`swarmform list` shows them)");
  std::string controllers;  // from the registry: "paper (default) or shape_assembly"
  for (const auto& t : formation::controllerTypes())
    controllers += (controllers.empty() ? "" : " or ") + t.name +
                   (t.name == formation::defaultControllerName() ? " (default)" : "");
  cmd->add_option("--controller", args->controller, "Formation controller: " + controllers);
  cmd->add_option("--out", args->out,
                  "Output folder (default out/<scenario name>); created if missing. A folder holding an earlier "
                  "run is overwritten only with --force; any other non-empty folder never");
  cmd->add_flag("--force", args->force, "Overwrite the --out folder of an earlier run");
  cmd->add_option("--set", args->sets,
                  "Override a scenario key before validation, dotted path = YAML value; repeatable. "
                  "E.g. --set swarm.n=50 --set controller.gains.c1=3 --set start=[5,5]")
      ->type_name("KEY=VALUE");
  cmd->add_option("--threads", args->threads, "Threads for the controller step and the figures (results are identical for any count)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
  cmd->add_flag("--no-figures", args->no_figures, "Skip the three figures (faster for sweeps)");
  cmd->add_option("--format", args->formats,
                  "Figure formats, comma-separated: png (default), svg, pdf (e.g. --format png,svg)")
      ->delimiter(',')
      ->check(CLI::IsMember(report::kFigureFormats))
      ->type_name("png,svg,pdf");
  cmd->add_flag("--no-replay", args->no_replay, "Skip replay.html (the run played in a browser, docs/replay.md)");
  cmd->add_option("--video", args->video,
                  "Also render the run as a video, FILE.mp4 or FILE.gif (Cairo frames encoded by ffmpeg)")
      ->type_name("FILE");
  return {cmd, [args](const GlobalOptions&) { return runCommand(*args); }};
}

}  // namespace swarmform::apps
