// swarmform.bench(): the sweep `swarmform bench` runs, with the same library calls in the same order
// (config, scenario validation, the folder rules, bench.json, the sweep, the reports), so runs.csv
// and the summary tables are the CLI's. The GIL is released for the whole sweep: a Python planner's
// calls take it in turn from the worker threads.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>

#include "benchmark/sweep_config.h"
#include "benchmark/sweep_runner.h"
#include "benchmark/sweep_tables.h"
#include "core/error.h"
#include "python/bindings/bindings.h"
#include "report/output_folder.h"

namespace swarmform::python {

namespace {

py::dict bench(const std::string& config_path, const std::string& out_dir, int jobs, bool force, bool plots,
               bool quiet, const py::object& seeds) {
  const std::optional<std::string> seed_list =
      seeds.is_none() ? std::nullopt : std::optional<std::string>(py::str(seeds).cast<std::string>());
  if (jobs < 0) throw core::InputError("jobs", 0, "negative job count", "N >= 1, or 0 for all cores");
  benchmark::SweepResult result;
  {
    py::gil_scoped_release unlocked;
    benchmark::BenchConfig config = benchmark::loadBenchConfig(config_path);
    if (seed_list) config.seeds = benchmark::parseSeedList(*seed_list, "seeds", 0);  // the CLI's --seeds
    benchmark::validateScenarios(config);
    report::OutputFolder folder = report::OutputFolder::check(out_dir, report::FolderKind::kBench, force, false, "out");
    benchmark::checkBenchOutputFolder(out_dir);
    benchmark::ensureWritableDir(out_dir);
    folder.prepare();
    benchmark::SweepOptions options;
    options.jobs = jobs;
    options.out_dir = out_dir;
    options.progress = quiet ? benchmark::ProgressMode::kNone : benchmark::ProgressMode::kAuto;
    benchmark::writeBenchMeta((std::filesystem::path(out_dir) / "bench.json").string(), config);
    result = benchmark::runSweep(config, options, benchmark::executePipelineRun);
    benchmark::ReportOptions ro;
    ro.plots = plots;
    benchmark::writeReports(config, result.rows, out_dir, result.rows.size(), ro);
    folder.commit();
  }
  py::dict d;
  d["runs"] = result.rows.size();
  d["executed"] = result.executed;
  d["failed"] = result.failed;
  d["wall_s"] = result.wall_s;
  return d;
}

}  // namespace

void bindBench(py::module_& m) {
  m.def("bench", &bench, py::arg("config"), py::arg("out"), py::arg("jobs") = 0, py::arg("force") = false,
        py::arg("plots") = false, py::arg("quiet") = true, py::arg("seeds") = py::none());
}

}  // namespace swarmform::python
