// swarmform.run(): one run as the CLI's `run` makes it, its result kept in C++ and shown to Python
// as read-only NumPy views (no copy per element) and the summary.json text; Run.write() writes the
// CLI's run folder through the same writer.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>

#include "core/error.h"
#include "python/bindings/bindings.h"
#include "python/bindings/run_handle.h"
#include "report/output_folder.h"
#include "report/outputs.h"
#include "sim/metric_table.h"
#include "sim/run_setup.h"
#include "sim/simulation.h"
#include "sim/warnings.h"

namespace swarmform::python {

py::object readOnlyView(const double* data, std::vector<long> shape, const py::handle& owner) {
  std::vector<py::ssize_t> dims(shape.begin(), shape.end()), strides(dims.size());
  py::ssize_t stride = sizeof(double);
  for (std::size_t k = dims.size(); k-- > 0;) {
    strides[k] = stride;
    stride *= dims[k];
  }
  py::array_t<double> a(dims, strides, data, owner);
  // The data belongs to the run (or the live simulation): Python may read it, never write it.
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(a);
}

namespace {

py::object pathArray(const std::vector<core::Vec2>& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < path.size(); ++k) {
    w(k, 0) = path[k].x;
    w(k, 1) = path[k].y;
  }
  return std::move(a);
}

py::dict planDict(const planners::PlanResult& r) {
  py::dict d;
  d["status"] = std::string(planners::toString(r.status));
  d["path"] = pathArray(r.path);
  d["length"] = r.length;
  d["time_s"] = r.time_s;
  d["expansions"] = r.expansions;
  d["message"] = r.message;
  return d;
}

std::shared_ptr<RunHandle> runScenario(const ScenarioSource& source, const py::object& seed, const py::object& planner,
                                       const py::object& controller, int threads) {
  if (threads < 1 || threads > 256) throw py::value_error("threads must be from 1 to 256");
  const std::vector<std::string> extra = runOverrides(seed, planner, controller);
  auto h = std::make_shared<RunHandle>();
  py::gil_scoped_release unlocked;  // Python threads run meanwhile; Python planners take it back
  h->setup = std::make_shared<sim::RunSetup>(loadSetup(source, extra));
  h->warnings = sim::scenarioWarnings(h->setup->scenario);
  sim::RunOptions options;
  options.threads = threads;
  // The run goes on in a worker thread while this one waits with the GIL released, looking for
  // Ctrl-C every 50 ms: Python runs signal handlers in the main thread only, which would otherwise
  // sit in C++ until the run ends. An interrupt cancels the run and raises KeyboardInterrupt.
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  std::future<sim::RunResult> done =
      std::async(std::launch::async, [&] { return sim::runScenario(*h->setup, options); });
  bool interrupted = false;
  while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
    if (interrupted) continue;
    py::gil_scoped_acquire locked;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt stays pending in this thread until the worker ends
      cancel = true;
    }
  }
  if (interrupted) {
    done.wait();
    py::gil_scoped_acquire locked;
    throw py::error_already_set();
  }
  h->result = std::make_shared<sim::RunResult>(done.get());
  for (std::string& w : sim::runWarnings(h->setup->scenario, *h->result)) h->warnings.push_back(std::move(w));
  return h;
}

void writeRun(const RunHandle& h, const std::string& dir, bool force, bool figures, bool replay,
              const std::vector<std::string>& formats) {
  // As the CLI's --format: refused before the folder is touched (nothing written).
  for (const std::string& f : formats)
    if (f != "png" && f != "svg" && f != "pdf")
      throw core::InputError("formats", 0, "unknown figure format '" + f + "'", "png, svg or pdf");
  py::gil_scoped_release unlocked;
  report::OutputFolder folder = report::OutputFolder::check(dir, report::FolderKind::kRun, force);
  report::OutputOptions o;
  o.figures = figures;
  o.replay = replay;
  o.figure_formats = formats;
  folder.prepare();
  report::writeRunOutputs(dir, h.setup->scenario, *h.result, o);
  folder.commit();
}

}  // namespace

void bindRun(py::module_& m) {
  py::class_<RunHandle, std::shared_ptr<RunHandle>>(m, "RunResult")
      .def_property_readonly("summary_json",
                             [](const RunHandle& h) { return report::summaryJson(h.setup->scenario, *h.result); })
      .def_property_readonly("metric_columns",
                             [](const RunHandle& h) {
                               // metrics.csv's columns (t first), each a NumPy array.
                               py::dict cols;
                               const auto& rows = h.result->metrics;
                               py::array_t<double> t(static_cast<py::ssize_t>(rows.size()));
                               for (std::size_t k = 0; k < rows.size(); ++k) t.mutable_at(k) = rows[k].t;
                               cols["t"] = t;
                               for (const sim::StepMetricInfo& info : sim::stepMetrics()) {
                                 py::array_t<double> c(static_cast<py::ssize_t>(rows.size()));
                                 for (std::size_t k = 0; k < rows.size(); ++k) c.mutable_at(k) = rows[k].*info.value;
                                 cols[info.column] = c;
                               }
                               return cols;
                             })
      .def_property_readonly("trajectories",
                             [](const py::object& self) {
                               const RunHandle& h = self.cast<const RunHandle&>();
                               const sim::RunResult& r = *h.result;
                               return readOnlyView(reinterpret_cast<const double*>(r.record_pos.data()),
                                                   {static_cast<long>(r.record_t.size()), static_cast<long>(r.n), 2},
                                                   self);
                             })
      .def_property_readonly("velocities",
                             [](const py::object& self) {
                               const RunHandle& h = self.cast<const RunHandle&>();
                               const sim::RunResult& r = *h.result;
                               return readOnlyView(reinterpret_cast<const double*>(r.record_vel.data()),
                                                   {static_cast<long>(r.record_t.size()), static_cast<long>(r.n), 2},
                                                   self);
                             })
      .def_property_readonly("times",
                             [](const py::object& self) {
                               const sim::RunResult& r = *self.cast<const RunHandle&>().result;
                               return readOnlyView(r.record_t.data(), {static_cast<long>(r.record_t.size())}, self);
                             })
      .def_property_readonly("path", [](const RunHandle& h) { return pathArray(h.result->plan.path); })
      .def_property_readonly("plan", [](const RunHandle& h) { return planDict(h.result->plan); })
      .def_property_readonly("plans",
                             [](const RunHandle& h) {
                               py::list l;
                               for (const sim::PlanRecord& p : h.result->plans) {
                                 py::dict d = planDict(p.result);
                                 d["t_s"] = p.t_s;
                                 d["trigger"] = p.trigger;
                                 d["start"] = py::make_tuple(p.start.x, p.start.y);
                                 d["adopted"] = p.adopted;
                                 l.append(d);
                               }
                               return l;
                             })
      .def_property_readonly("dynamic", [](const RunHandle& h) { return h.result->dynamic; })
      .def_property_readonly("sim_time_s", [](const RunHandle& h) { return h.result->summary.sim_time_s; })
      .def_readonly("warnings", &RunHandle::warnings)
      .def("write", &writeRun, py::arg("out_dir"), py::arg("force") = false, py::arg("figures") = true,
           py::arg("replay") = true, py::arg("formats") = std::vector<std::string>{"png"});
  m.def("run", &runScenario, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("planner") = py::none(),
        py::arg("controller") = py::none(), py::arg("threads") = 1);
}

}  // namespace swarmform::python
