// swarmform.Scenario: a scenario file, dict or YAML text plus --set overrides, validated by the one
// scenario loader each time it changes, so its errors are the CLI's.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>

#include "core/input_file.h"
#include "core/text_input.h"
#include "python/bindings/bindings.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"

namespace swarmform::python {

namespace {

void validate(const ScenarioSource& s) {
  py::gil_scoped_release unlocked;
  (void)loadSetup(s);
}

ScenarioSource loadFile(const std::string& path) {
  ScenarioSource s;
  {
    py::gil_scoped_release unlocked;
    core::checkInputFile(path, "the scenario file", core::kMaxYamlFileBytes);
    s.text = core::readTextInput(path, "scenario file", "a readable YAML file");
  }
  s.file = path;
  s.base_dir = std::filesystem::path(path).parent_path().string();
  validate(s);
  return s;
}

ScenarioSource fromText(const std::string& text, const std::string& file, const std::string& base_dir) {
  ScenarioSource s{text, file, base_dir, {}};
  validate(s);
  return s;
}

}  // namespace

sim::RunSetup loadSetup(const ScenarioSource& source, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = source.overrides;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return sim::loadRunSetupFromString(source.text, source.file, source.base_dir, overrides);
}

std::optional<std::string> seedText(const py::object& seed) {
  if (seed.is_none()) return std::nullopt;
  // An int (or a NumPy integer); not a bool, a float or a string, whose meaning would be a guess.
  if (py::isinstance<py::bool_>(seed) || !py::hasattr(seed, "__index__"))
    throw py::type_error("seed must be a whole number >= 0, not " +
                         py::str(py::type::of(seed).attr("__name__")).cast<std::string>());
  const py::object v = seed.attr("__index__")();
  if (v < py::int_(0)) throw py::value_error("seed must be >= 0");
  return v.attr("__str__")().cast<std::string>();
}

std::vector<std::string> runOverrides(const py::object& seed, const py::object& planner, const py::object& controller) {
  std::vector<std::string> o;
  // The seed as typed, for the loader to range-check as it does --seed (too large is its message).
  if (const std::optional<std::string> v = seedText(seed)) o.push_back("seed=" + *v);
  // As the CLI's --planner / --controller: the name as typed.
  if (!planner.is_none()) o.push_back("planner.id=" + py::str(planner).cast<std::string>());
  if (!controller.is_none()) o.push_back("controller.name=" + py::str(controller).cast<std::string>());
  return o;
}

void bindScenario(py::module_& m) {
  m.def("to_yaml", [](const py::object& v) { return toYaml(v, false); }, py::arg("value"));
  m.def("from_yaml", [](const std::string& text) { return fromYaml(text); }, py::arg("text"));
  py::class_<ScenarioSource>(m, "Scenario")
      // A str or any os.PathLike (pathlib.Path), as run() and Run.write() take.
      .def_static(
          "load", [](const std::filesystem::path& path) { return loadFile(path.string()); }, py::arg("path"))
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::filesystem::path& base_dir, const std::string& name) {
            return fromText(toYaml(d, false, name), name, base_dir.string());
          },
          py::arg("d"), py::arg("base_dir") = ".", py::arg("name") = "<dict>")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& file, const std::filesystem::path& base_dir) {
            return fromText(text, file, base_dir.string());
          },
          py::arg("text"), py::arg("file") = "<yaml>", py::arg("base_dir") = ".")
      .def("to_dict",
           [](const ScenarioSource& s) {
             const std::string text = sim::applyOverridesToYaml(s.text, s.file, s.overrides);
             return fromYaml(text);
           })
      .def("to_yaml", [](const ScenarioSource& s) { return sim::applyOverridesToYaml(s.text, s.file, s.overrides); })
      .def(
          "set",
          [](ScenarioSource& s, const std::string& key, const py::object& value) -> ScenarioSource& {
            ScenarioSource next = s;
            // A string is the --set text itself (parsed as YAML, as the CLI does); anything else is
            // written as the YAML value it is.
            const std::string text =
                py::isinstance<py::str>(value) ? value.cast<std::string>() : toYaml(value, true, "--set " + key);
            next.overrides.push_back(key + "=" + text);
            validate(next);
            s = std::move(next);
            return s;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal)
      .def("copy", [](const ScenarioSource& s) { return s; })
      .def("__copy__", [](const ScenarioSource& s) { return s; })
      .def("__deepcopy__", [](const ScenarioSource& s, const py::object&) { return s; })
      .def_readonly("file", &ScenarioSource::file)
      .def_readonly("base_dir", &ScenarioSource::base_dir)
      .def_readonly("text", &ScenarioSource::text)
      .def_readonly("overrides", &ScenarioSource::overrides)
      .def_property_readonly("name",
                             [](const ScenarioSource& s) {
                               py::gil_scoped_release unlocked;
                               return loadSetup(s).scenario.name;
                             })
      .def("__repr__", [](const ScenarioSource& s) {
        return "<swarmform.Scenario " + s.file + (s.overrides.empty() ? "" : " with " + std::to_string(s.overrides.size()) + " --set") + ">";
      });
}

}  // namespace swarmform::python
