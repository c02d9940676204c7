// swarmform.plan() and the registries: a scenario's problem planned as `swarmform plan` plans it,
// one problem on a MovingAI map, the problems of a MovingAI .scen file; planners() / controllers()
// with the parameter descriptions `swarmform list` prints.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "collision/world.h"
#include "core/error.h"
#include "core/param_spec.h"
#include "formation/controller.h"
#include "planners/movingai.h"
#include "planners/registry.h"
#include "python/bindings/bindings.h"
#include "sim/plan_request.h"
#include "sim/replanner.h"
#include "sim/run_setup.h"
#include "sim/scenario.h"

namespace swarmform::python {

namespace {

std::string paramText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  return py::str(v).cast<std::string>();
}

planners::ParamValues paramValues(const py::dict& params) {
  planners::ParamValues values;
  for (const auto& [k, v] : params) values[py::str(k).cast<std::string>()] = paramText(v);
  return values;
}

py::dict planDict(const planners::PlanResult& r, const std::vector<core::Vec2>& path, const std::string& id,
                  const std::string& type) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < path.size(); ++k) {
    w(k, 0) = path[k].x;
    w(k, 1) = path[k].y;
  }
  py::dict d;
  d["planner"] = id;
  d["type"] = type;
  d["status"] = std::string(planners::toString(r.status));
  d["path"] = a;
  d["length"] = r.length;
  d["time_s"] = r.time_s;
  d["expansions"] = r.expansions;
  d["message"] = r.message;
  return d;
}

py::dict planScenario(const ScenarioSource& source, const py::object& planner, const py::object& seed,
                      const py::dict& params) {
  std::vector<std::string> extra = runOverrides(py::none(), planner, py::none());
  const planners::ParamValues values = paramValues(params);
  const std::optional<std::string> seed_text = seedText(seed);
  std::optional<long long> plan_seed;
  if (seed_text) {
    // The loader's seed range (a scenario's seed: is a signed 64-bit number).
    try {
      plan_seed = std::stoll(*seed_text);
    } catch (const std::out_of_range&) {
      throw core::InputError("seed", 0, "seed = " + *seed_text + " is too large", "a whole number below 9.2e18");
    }
  }
  planners::PlanResult r;
  planners::PlanResult3 r3;
  bool three = false;
  std::string id, type;
  auto plan = [&] {
    sim::ScenarioEdit edit;
    if (!values.empty())
      edit = [&values](sim::Scenario& s) {
        for (const auto& [k, v] : values) s.planner.params[k] = v;
      };
    const sim::RunSetup setup = sim::loadRunSetupFromString(
        source.text, source.file, source.base_dir,
        [&] {
          std::vector<std::string> o = source.overrides;
          o.insert(o.end(), extra.begin(), extra.end());
          return o;
        }(),
        edit);
    const sim::Scenario& s = setup.scenario;
    const std::uint64_t req_seed = plan_seed ? static_cast<std::uint64_t>(*plan_seed) : s.seed;
    id = s.planner.id;
    type = s.planner.type;
    if (s.dimensions == 3) {  // as `swarmform plan` on a 3D scenario (docs/3d.md)
      r3 = sim::planScenario3(setup, req_seed);
      three = true;
      return;
    }
    r = sim::planScenario(setup, req_seed);  // as `swarmform plan`: the run's first plan
  };
  {
    py::gil_scoped_release unlocked;
    plan();
  }
  if (three) {
    // The path as N x 3 points (x, y, z); the other fields as in 2D.
    planners::PlanResult flat;
    flat.status = r3.status;
    flat.length = r3.length;
    flat.time_s = r3.time_s;
    flat.expansions = r3.expansions;
    flat.message = r3.message;
    py::dict d = planDict(flat, {}, id, type);
    py::array_t<double> a({static_cast<py::ssize_t>(r3.path.size()), py::ssize_t{3}});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t k = 0; k < r3.path.size(); ++k) {
      w(k, 0) = r3.path[k].x;
      w(k, 1) = r3.path[k].y;
      w(k, 2) = r3.path[k].z;
    }
    d["path"] = a;
    return d;
  }
  return planDict(r, r.path, id, type);
}

planners::PlanningSpace gridSpace(const collision::OccupancyGrid& g) {
  return {nullptr, &g, {0.0, 0.0, static_cast<double>(g.width), static_cast<double>(g.height)}};
}

// One problem on a MovingAI map, cells as MovingAI numbers them (column, row from the top); the path
// comes back in the same coordinates, as `swarmform plan --map` prints it.
py::dict planMap(const std::string& map_path, std::pair<int, int> start, std::pair<int, int> goal,
                 const std::string& type, double clearance, double time_budget_s, long long seed,
                 const py::dict& params) {
  const planners::ParamValues values = paramValues(params);
  planners::PlanResult r;
  std::vector<core::Vec2> path;
  {
    py::gil_scoped_release unlocked;
    const collision::OccupancyGrid g = planners::loadMovingAiMap(map_path);
    auto planner = planners::PlannerRegistry::instance().create(type, values, gridSpace(g));
    for (const auto& [cell, what] : {std::pair{start, "start"}, std::pair{goal, "goal"}})
      if (cell.first < 0 || cell.second < 0 || cell.first >= g.width || cell.second >= g.height)
        throw core::InputError(what, 0,
                               "cell (" + std::to_string(cell.first) + ", " + std::to_string(cell.second) +
                                   ") is outside the " + std::to_string(g.width) + " x " + std::to_string(g.height) +
                                   " map",
                               "a column from 0 to " + std::to_string(g.width - 1) + " and a row from 0 to " +
                                   std::to_string(g.height - 1));
    planners::PlanRequest req;
    req.start = g.cellCenter(planners::fromMovingAi(g, start.first, start.second));
    req.goal = g.cellCenter(planners::fromMovingAi(g, goal.first, goal.second));
    req.clearance = clearance;
    req.time_budget_s = time_budget_s;
    req.seed = static_cast<std::uint64_t>(seed);
    r = planner->plan(req);
    for (const core::Vec2& p : r.path) path.push_back({p.x - 0.5, g.height - 0.5 - p.y});
  }
  return planDict(r, path, type, type);
}

py::list movingAiProblems(const std::string& scen) {
  std::vector<planners::MovingAiProblem> problems;
  {
    py::gil_scoped_release unlocked;
    problems = planners::loadMovingAiScenario(scen);
  }
  py::list l;
  for (const auto& p : problems) {
    py::dict d;
    d["map"] = p.map;
    d["map_width"] = p.map_width;
    d["map_height"] = p.map_height;
    d["start_x"] = p.start_x;
    d["start_y"] = p.start_y;
    d["goal_x"] = p.goal_x;
    d["goal_y"] = p.goal_y;
    d["optimal"] = p.optimal;
    d["line"] = p.line;
    l.append(d);
  }
  return l;
}

py::list paramList(const std::vector<core::ParamSpec>& specs) {
  py::list l;
  for (const core::ParamSpec& p : specs) {
    py::dict d;
    d["name"] = p.name;
    d["kind"] = core::kindName(p.kind);
    d["default"] = p.default_value;
    d["required"] = p.default_value.empty();
    d["range"] = core::rangeText(p);
    if (core::hasRange(p)) {
      d["min"] = p.min;
      d["max"] = p.max;
    }
    if (!p.choices.empty()) d["choices"] = p.choices;
    d["unit"] = p.unit;
    d["description"] = p.description;
    l.append(d);
  }
  return l;
}

}  // namespace

void bindPlanning(py::module_& m) {
  m.def("plan_scenario", &planScenario, py::arg("scenario"), py::arg("planner") = py::none(),
        py::arg("seed") = py::none(), py::arg("params") = py::dict());
  m.def("plan_map", &planMap, py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("planner") = "grid_astar",
        py::arg("clearance") = 0.0, py::arg("time_budget_s") = 1.0, py::arg("seed") = 1, py::arg("params") = py::dict());
  m.def("movingai_problems", &movingAiProblems, py::arg("scen"));
  m.def("planners", [] {
    py::list l;
    for (const auto& [id, t] : planners::PlannerRegistry::instance().all()) {
      py::dict d;
      d["id"] = id;
      d["description"] = t.description;
      d["capabilities"] = py::dict(py::arg("optimizing") = t.capabilities.optimizing,
                                   py::arg("anytime") = t.capabilities.anytime,
                                   py::arg("deterministic") = t.capabilities.deterministic);
      d["params"] = paramList(t.params);
      l.append(d);
    }
    return l;
  });
  m.def("controllers", [] {
    py::list l;
    for (const formation::ControllerType& t : formation::controllerTypes()) {
      py::dict d;
      d["id"] = t.name;
      d["description"] = t.description;
      d["placement"] = t.placement;
      d["params"] = paramList(t.params);
      l.append(d);
    }
    return l;
  });
}

}  // namespace swarmform::python
