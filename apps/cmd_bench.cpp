// `swarmform bench [CONFIG] ...` and `swarmform bench merge DIR... --out DIR` (docs/bench.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "core/error.h"
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_tables.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/ompl_log.h"
#include "report/figures.h"

namespace swarmform::apps {

namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  std::string config;
  std::string out;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  bool quiet = false;
  bool no_plots = false;
  std::vector<std::string> formats = {"png"};
  std::string seeds;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = nullptr;
};

// The bundled suite: ./data/bench/default.yaml, else next to the executable's source tree.
std::string defaultConfig() {
  std::vector<fs::path> candidates = {fs::path("data/bench/default.yaml")};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path dir = exe.parent_path();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path())
      candidates.push_back(dir / "data/bench/default.yaml");
  }
#ifdef SWARMFORM_SOURCE_DIR
  candidates.push_back(fs::path(SWARMFORM_SOURCE_DIR) / "data/bench/default.yaml");
#endif
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  throw core::InputError("data/bench/default.yaml", 0, "the bundled bench suite was not found",
                              "run from the repository root or pass CONFIG.yaml");
}

int runMerge(const BenchArgs& a) {
  std::size_t missing = 0;
  benchmark::ReportOptions ro;
  ro.plots = !a.no_plots;
  ro.plot_formats = a.formats;
  const auto rows = benchmark::mergeBenchDirs(a.merge_dirs, a.merge_out, missing, ro);
  std::printf("merged %zu runs from %zu folders into %s\n", rows.size(), a.merge_dirs.size(), a.merge_out.c_str());
  if (missing > 0) {
    std::fprintf(stderr, "warning: %zu runs of the sweep are in none of the folders\n", missing);
    return 1;
  }
  return 0;
}

int runBench(const BenchArgs& a) {
  // Everything that can be wrong with the input is checked before the first run.
  const std::string path = a.config.empty() ? defaultConfig() : a.config;
  benchmark::BenchConfig config = benchmark::loadBenchConfig(path);
  if (!a.seeds.empty()) config.seeds = benchmark::parseSeedList(a.seeds, "--seeds", 0);
  benchmark::SweepOptions options;
  if (!a.shard.empty()) options.shard = benchmark::parseShard(a.shard);
  if (a.jobs < 0) throw core::InputError("--jobs", 0, "negative job count", "N >= 1, or 0 for all cores");
  benchmark::validateScenarios(config);
  options.out_dir = a.out.empty() ? "bench_" + benchmark::safeFileName(config.name) : a.out;
  benchmark::ensureWritableDir(options.out_dir);
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.progress = a.quiet ? benchmark::ProgressMode::kNone : benchmark::ProgressMode::kAuto;

  // bench.json first, so even an interrupted shard folder can be merged or resumed.
  benchmark::writeBenchMeta((fs::path(options.out_dir) / "bench.json").string(), config);
  const benchmark::SweepResult result = benchmark::runSweep(config, options, benchmark::executePipelineRun);
  benchmark::ReportOptions ro;
  ro.plots = !a.no_plots;
  ro.plot_formats = a.formats;
  benchmark::writeReports(config, result.rows, options.out_dir, result.rows.size(), ro);
  if (!a.quiet)
    std::fprintf(stderr, "bench: %zu runs (%zu executed, %zu resumed, %zu failed) in %.1f s\n", result.rows.size(),
                 result.executed, result.skipped, result.failed, result.wall_s);
  std::printf("%s\n", (fs::path(options.out_dir) / "summary.md").string().c_str());
  return result.failed > 0 ? 1 : 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Benchmark planners: every planner instance x scenario x seed through the whole pipeline (plan, then the\n"
      "swarm) -> runs.csv, summary.{md,csv,json}, plots/*.png, results.log (OMPL benchmark log). See docs/bench.md.");
  bench->add_option("config", args->config, "Bench config (default: the bundled suite data/bench/default.yaml)")
      ->type_name("CONFIG.yaml");
  bench->add_option("--out", args->out, "Output folder (default: bench_<config name>)")->type_name("DIR");
  bench->add_option("--jobs,-j", args->jobs, "Runs in parallel (default 0: all cores); results do not depend on it")
      ->type_name("N");
  bench
      ->add_option("--shard", args->shard,
                   "Run only the K-th of N deterministic slices (run index % N == K-1); combine with `bench merge`")
      ->type_name("K/N");
  bench->add_flag("--resume", args->resume, "Skip runs already in DIR/runs.csv (same scenario, planner, seed)");
  bench->add_flag("--quiet,-q", args->quiet, "No progress output");
  bench->add_option("--seeds", args->seeds, "Override the config's seeds, e.g. 1-5 or 1,3,7")->type_name("LIST");
  bench->add_flag("--no-plots", args->no_plots, "Skip the PNG figures");
  bench->add_option("--format", args->formats, "Plot formats, comma-separated: png (default), svg, pdf")
      ->delimiter(',')
      ->check(CLI::IsMember(report::kFigureFormats))
      ->type_name("png,svg,pdf");

  args->merge = bench->add_subcommand(
      "merge", "Combine the output folders of shards (or resumed partial sweeps) into one set of tables");
  args->merge->add_option("dirs", args->merge_dirs, "Bench output folders")->required()->type_name("DIR...");
  args->merge->add_option("--out", args->merge_out, "Output folder of the merged tables")->required()->type_name("DIR");
  args->merge->add_flag("--no-plots", args->no_plots, "Skip the PNG figures");
  args->merge->add_option("--format", args->formats, "Plot formats, comma-separated: png (default), svg, pdf")
      ->delimiter(',')
      ->check(CLI::IsMember(report::kFigureFormats))
      ->type_name("png,svg,pdf");

  Command command;
  command.subcommand = bench;
  command.run = [args](const GlobalOptions&) {
    if (args->merge->parsed()) return runMerge(*args);
    return runBench(*args);
  };
  return command;
}

}  // namespace swarmform::apps
