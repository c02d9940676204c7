// `swarmform bench [CONFIG] ...` and `swarmform bench merge DIR... --out DIR` (docs/bench.md).
#include <atomic>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <stdexcept>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/parse_error.h"
#include "core/error.h"
#include "core/input_file.h"
#include "benchmark/sweep_config.h"
#include "benchmark/sweep_tables.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/ompl_log.h"
#include "benchmark/slurm_script.h"
#include "benchmark/sweep_mpi.h"
#include "report/figures.h"
#include "report/output_folder.h"

namespace swarmform::apps {

namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  std::string config;
  std::string out;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  bool force = false;
  bool keep_runs = false;
  bool quiet = false;
  bool no_plots = false;
  bool mpi = false;
  int emit_slurm = 0;                 // parsed from emit_slurm_text (parseTaskCount)
  std::string emit_slurm_text;
  bool emit_slurm_given = false;
  std::vector<std::string> formats = {"png"};
  std::string seeds;
  bool seeds_given = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = nullptr;
  CLI::App* bench = nullptr;
};

// --emit-slurm N: a whole number of array tasks, 1 to 10^6 (the tasks-versus-runs check comes with
// the config). CLI11's int conversion would leak its own wording ("Could not convert").
int parseTaskCount(const std::string& text) {
  const std::string who = "--emit-slurm " + quotedForMessage(text);
  const std::string expected = "a whole number of tasks >= 1, e.g. --emit-slurm 8";
  if (text.empty()) throw core::InputError("--emit-slurm", 0, "the task count is empty", expected);
  if (text.size() > 7 || text.find_first_not_of("0123456789") != std::string::npos)
    throw core::InputError(who, 0, text.size() > 7 && text.find_first_not_of("0123456789") == std::string::npos
                                       ? "more than 1000000 tasks"
                                       : "not a whole number of tasks",
                           expected);
  const int n = std::stoi(text);
  if (n < 1) throw core::InputError(who, 0, "at least one task is needed", expected);
  if (n > 1000000) throw core::InputError(who, 0, "more than 1000000 tasks", expected);
  return n;
}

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

// For the fault tests (test/apps/bench_mpi_test.cpp), not for users: SWARMFORM_BENCH_FAULT=throw:K
// makes run K throw (recorded as an error row), exit:K ends the process that starts run K at once
// with exit code 3, as a killed worker or a killed job would end.
benchmark::RunExecutor withInjectedFault(benchmark::RunExecutor executor) {
  const char* spec = std::getenv("SWARMFORM_BENCH_FAULT");
  if (spec == nullptr || *spec == '\0') return executor;
  const std::string text(spec);
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  std::size_t run = 0;
  try {
    run = colon == std::string::npos ? 0 : std::stoull(text.substr(colon + 1));
  } catch (const std::exception&) {
    throw core::InputError("SWARMFORM_BENCH_FAULT", 0, "not a fault: " + text, "throw:K or exit:K");
  }
  if (colon == std::string::npos || (kind != "throw" && kind != "exit"))
    throw core::InputError("SWARMFORM_BENCH_FAULT", 0, "not a fault: " + text, "throw:K or exit:K");
  return [executor, kind, run](const benchmark::BenchConfig& c, const benchmark::RunSpec& spec,
                               const std::atomic<bool>& cancel) {
    if (spec.index == run) {
      if (kind == "exit") std::_Exit(3);
      throw std::runtime_error("injected fault in run " + std::to_string(run));
    }
    return executor(c, spec, cancel);
  };
}

void writeText(const fs::path& path, const std::string& text, bool executable) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush()) throw core::InputError(path.string(), 0, "cannot write the file");
  out.close();
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
}

int emitSlurm(const BenchArgs& a, const benchmark::BenchConfig& config, const std::string& config_path,
              const std::string& out_dir) {
  benchmark::SlurmRequest req;
  std::error_code ec;
  req.executable = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw core::InputError("--emit-slurm", 0, "cannot find the swarmform executable's path");
  req.config = fs::absolute(config_path).lexically_normal().string();
  req.out_dir = fs::absolute(out_dir).lexically_normal().string();
  if (!req.out_dir.empty() && req.out_dir.back() == '/') req.out_dir.pop_back();
  req.job_name = "swarmform-" + benchmark::safeFileName(config.name);
  req.tasks = a.emit_slurm;
  if (!a.seeds.empty()) req.extra_args = {"--seeds", a.seeds};
  const benchmark::SlurmScripts scripts = benchmark::slurmScripts(req);
  const fs::path dir = fs::path(req.out_dir) / "slurm";
  core::checkOutputEntries(dir.string(), {"array.sbatch", "merge.sbatch", "submit.sh", "mpi.sbatch"});
  benchmark::ensureWritableDir((dir / "logs").string());
  writeText(dir / "array.sbatch", scripts.array, true);
  writeText(dir / "merge.sbatch", scripts.merge, true);
  writeText(dir / "submit.sh", scripts.submit, true);
  writeText(dir / "mpi.sbatch", scripts.mpi, true);
  std::printf("%s\n", (dir / "submit.sh").string().c_str());
  if (!a.quiet)
    std::fprintf(stderr,
                 "bench: Slurm scripts for %d tasks in %s: `bash %s` submits the array and the merge; "
                 "`sbatch %s` runs %d MPI ranks instead\n",
                 a.emit_slurm, dir.string().c_str(), (dir / "submit.sh").string().c_str(),
                 (dir / "mpi.sbatch").string().c_str(), a.emit_slurm);
  return 0;
}

// `validated` is called on every rank once every input has been checked, before anything is written.
int runBench(BenchArgs a, benchmark::SweepTransport* net, const std::function<void()>& validated) {
  const bool worker = net != nullptr && net->rank() != 0;
  // Parsed here, after MPI started, so only one rank reports a bad count.
  if (a.emit_slurm_given) a.emit_slurm = parseTaskCount(a.emit_slurm_text);
  // Everything that can be wrong with the input is checked before the first run.
  const std::string path = a.config.empty() ? defaultConfig() : a.config;
  benchmark::BenchConfig config = benchmark::loadBenchConfig(path);
  // `--seeds ''` is an empty list, refused, not "no override".
  if (a.seeds_given) config.seeds = benchmark::parseSeedList(a.seeds, "--seeds", 0);
  benchmark::SweepOptions options;
  if (!a.shard.empty()) options.shard = benchmark::parseShard(a.shard);
  if (a.jobs < 0) throw core::InputError("--jobs", 0, "negative job count", "N >= 1, or 0 for all cores");
  if (a.emit_slurm != 0 && (net != nullptr || !a.shard.empty()))
    throw core::InputError("--emit-slurm", 0, "writes scripts that shard or use MPI themselves",
                           "--emit-slurm N without --shard and --mpi");
  benchmark::validateScenarios(config);
  if (a.emit_slurm != 0) {
    // A task without a run would be refused by its own shard check on the cluster: say so now.
    const std::size_t runs = benchmark::enumerateRuns(config).size();
    if (static_cast<std::size_t>(a.emit_slurm) > runs)
      throw core::InputError("--emit-slurm " + a.emit_slurm_text, 0,
                             "more tasks than the sweep has runs (" + std::to_string(runs) + ")",
                             "a task count from 1 to " + std::to_string(runs));
  }
  options.out_dir = a.out.empty() ? "bench_" + benchmark::safeFileName(config.name) : a.out;
  // The folder is swarmform's whole (report/output_folder.h): an earlier sweep's only with --force
  // (or --resume), nobody else's ever. Workers leave it to rank 0, which alone writes.
  std::optional<report::OutputFolder> folder;
  if (!worker) folder = report::OutputFolder::check(options.out_dir, report::FolderKind::kBench, a.force, a.resume);
  if (!worker && a.emit_slurm == 0) benchmark::checkBenchOutputFolder(options.out_dir);
  if (!worker && a.resume) {
    // Everything a resume reads is validated before anything is written (bench.json included), so a
    // refused resume leaves the folder byte-identical (issue 32).
    const fs::path meta = fs::path(options.out_dir) / "bench.json";
    std::error_code ec;
    if (fs::exists(fs::symlink_status(meta, ec))) benchmark::readBenchMeta(meta.string());
    benchmark::readResumableRows(options.out_dir);
  }
  validated();
  if (a.emit_slurm != 0) {
    folder->prepare();
    const int code = emitSlurm(a, config, path, options.out_dir);
    folder->commit();
    return code;
  }
  if (!worker) {
    benchmark::ensureWritableDir(options.out_dir);
    folder->prepare();
  }
  // Under MPI one thread per rank unless told otherwise: a launcher starts one rank per core.
  options.jobs = a.jobs == 0 && net != nullptr && net->size() > 1 ? 1 : a.jobs;
  options.resume = a.resume;
  options.progress = a.quiet ? benchmark::ProgressMode::kNone : benchmark::ProgressMode::kAuto;
  options.transport = net;
  // --keep-runs: each run also writes its own folder (summary.json, CSVs, replay.html) under DIR/runs/.
  const std::string keep_root = a.keep_runs ? options.out_dir : std::string();
  const benchmark::RunExecutor executor = withInjectedFault(
      [keep_root](const benchmark::BenchConfig& c, const benchmark::RunSpec& spec, const std::atomic<bool>& cancel) {
        return benchmark::executeAndKeepRun(c, spec, cancel, keep_root);
      });

  if (worker) {
    benchmark::runSweep(config, options, executor);
    return 0;
  }
  // bench.json first, so even an interrupted shard folder can be merged or resumed.
  benchmark::writeBenchMeta((fs::path(options.out_dir) / "bench.json").string(), config);
  const benchmark::SweepResult result = benchmark::runSweep(config, options, executor);
  benchmark::ReportOptions ro;
  ro.plots = !a.no_plots;
  ro.plot_formats = a.formats;
  benchmark::writeReports(config, result.rows, options.out_dir, result.rows.size(), ro);
  if (!a.quiet) {
    std::fprintf(stderr, "bench: %zu runs (%zu executed, %zu resumed, %zu failed) in %.1f s\n", result.rows.size(),
                 result.executed, result.skipped, result.failed, result.wall_s);
    const benchmark::CoordinatorStats& c = result.coordinator;
    if (c.ranks > 1) {
      const double remote = c.remote_runs > 0 ? 1.0 / static_cast<double>(c.remote_runs) : 0.0;
      std::fprintf(stderr,
                   "bench: %d MPI ranks, %zu of the runs on workers; coordinator: %zu messages, %zu bytes; per "
                   "worker run %.1f us messaging + %.1f us writing its row\n",
                   c.ranks, c.remote_runs, c.messages, c.bytes, 1e6 * c.handling_s * remote,
                   1e6 * c.recording_s * remote);
    }
  }
  folder->commit();
  std::printf("%s\n", (fs::path(options.out_dir) / "summary.md").string().c_str());
  return result.failed > 0 ? 1 : 0;
}

// Thrown on the ranks that found nothing wrong when another rank found an input error.
struct AnotherRankRefused {};

// Under MPI every rank runs the command. Bad input (found before the sweep starts) is reported once,
// by the lowest rank that found it, and every rank exits 2; a rank that fails later ends the whole
// job (the others would otherwise wait for it forever), after printing its error (ranks other than 0
// name themselves).
int runBenchCommand(const BenchArgs& a) {
  std::unique_ptr<benchmark::SweepTransport> net;
  if (a.mpi || benchmark::mpiLaunched()) {
    if (!benchmark::mpiBuilt() && !a.mpi)
      throw core::InputError("bench", 0, "started by an MPI launcher, but this swarmform was built without MPI",
                             "a build with MPI (-DSWARMFORM_WITH_MPI=ON), or no mpirun");
    net = benchmark::startMpi();
  }
  if (net == nullptr || net->size() == 1) return runBench(a, net.get(), [] {});
  bool validated = false;
  const auto agree = [&] {
    validated = true;
    if (net->firstFailedRank(false) >= 0) throw AnotherRankRefused{};
  };
  try {
    return runBench(a, net.get(), agree);
  } catch (const AnotherRankRefused&) {
    return 2;
  } catch (const std::exception& e) {
    if (!validated) {
      if (net->firstFailedRank(true) == net->rank()) {
        if (net->rank() == 0)
          std::fprintf(stderr, "error: %s\n", e.what());
        else
          std::fprintf(stderr, "error: rank %d: %s\n", net->rank(), e.what());
      }
      return 2;
    }
    if (net->rank() == 0)
      std::fprintf(stderr, "error: %s\n", e.what());
    else
      std::fprintf(stderr, "error: rank %d: %s\n", net->rank(), e.what());
    std::fflush(stderr);
    net->abort(dynamic_cast<const core::InputError*>(&e) ? 2 : 1);
  }
  return 2;  // not reached: abort() ends the process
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
  bench->add_flag("--force", args->force,
                  "Replace the --out folder of an earlier sweep (only the files it lists in swarmform-files.txt)");
  bench->add_flag("--keep-runs", args->keep_runs,
                  "Keep each run's outputs (summary.json, CSVs, replay.html) in DIR/runs/<scenario>/<planner>/seed_<k>/; "
                  "summary.html links every replay");
  bench->add_flag("--quiet,-q", args->quiet, "No progress output");
  bench->add_option("--seeds", args->seeds, "Override the config's seeds, e.g. 1-5 or 1,3,7")->type_name("LIST");
  bench->add_flag("--no-plots", args->no_plots, "Skip the PNG figures");
  bench->add_flag("--mpi", args->mpi,
                  "Run over MPI (implied under mpirun): rank 0 hands out runs one at a time and writes the outputs");
  bench
      ->add_option("--emit-slurm", args->emit_slurm_text,
                   "Write Slurm scripts into DIR/slurm (an N-task array + a dependent merge, and an N-rank MPI job), "
                   "run nothing")
      ->type_name("N");
  bench->add_option("--format", args->formats, "Plot formats, comma-separated: png (default), svg, pdf")
      ->delimiter(',')
      ->check(CLI::IsMember(report::kFigureFormats))
      ->type_name("png,svg,pdf");

  args->bench = bench;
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
    args->seeds_given = args->bench->count("--seeds") > 0;
    args->emit_slurm_given = args->bench->count("--emit-slurm") > 0;
    if (args->merge->parsed()) return runMerge(*args);
    return runBenchCommand(*args);
  };
  return command;
}

}  // namespace swarmform::apps
