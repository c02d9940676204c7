#pragma once
// The pieces of the swarmform._core module, one file per part of the API; module.cpp calls each
// bind function once. Only this layer includes pybind11.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmform::sim {
struct RunSetup;
}

namespace swarmform::python {

namespace py = pybind11;

// A scenario as the Python API holds it: its YAML text, the name its messages use, the folder its
// relative paths start from, and the --set overrides applied on top (in order).
struct ScenarioSource {
  std::string text;
  std::string file;
  std::string base_dir;
  std::vector<std::string> overrides;
};

// The setup the CLI would build for `source` plus `extra` overrides (`--seed` etc. as --set). Throws
// core::InputError. Call without the GIL: a Python controller's factory takes it itself.
sim::RunSetup loadSetup(const ScenarioSource& source, const std::vector<std::string>& extra = {});
// A seed argument as its decimal text (None: nullopt); TypeError for a non-integer, ValueError below 0.
std::optional<std::string> seedText(const py::object& seed);
// "seed=N", "planner.id=ID", "controller.name=NAME" for the arguments that are not None.
std::vector<std::string> runOverrides(const py::object& seed, const py::object& planner, const py::object& controller);

// Python value <-> YAML text (flow style for a --set value; block style for a whole scenario).
// `what` names the value in the InputError a too deeply nested (or self-holding) value raises.
std::string toYaml(const py::handle& value, bool flow, const std::string& what = "the value");
py::object fromYaml(const std::string& text);

// A NumPy array of `rows` x `cols` doubles over `data` (no copy), read-only, keeping `owner` alive.
py::object readOnlyView(const double* data, std::vector<long> shape, const py::handle& owner);

void bindErrors(py::module_& m);
void bindScenario(py::module_& m);
void bindRun(py::module_& m);
void bindSimulation(py::module_& m);
void bindPlanning(py::module_& m);
void bindPythonPlanner(py::module_& m);
void bindPythonController(py::module_& m);
void bindBench(py::module_& m);

}  // namespace swarmform::python
