// Planners written in Python (swarmform.Planner subclasses): registered in the planner registry under
// their id, so a scenario, run(), plan() and bench() use them like any C++ planner. Each call into
// Python holds the GIL (the bench's worker threads take turns); everything else runs without it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <map>
#include <memory>
#include <mutex>

#include "collision/world.h"
#include "core/param_spec.h"
#include "planners/registry.h"
#include "python/bindings/bindings.h"
#include "sim/world_limits.h"

namespace swarmform::python {

namespace {

// What a Python planner may ask about its planning space; valid while its planner lives.
class SpaceView {
 public:
  explicit SpaceView(const planners::PlanningSpace& space) : space_(space) {}
  void close() { open_ = false; }
  const planners::PlanningSpace& space() const {
    if (!open_) throw py::value_error("this planning space belongs to a planner that no longer exists");
    return space_;
  }
  const collision::ObstacleWorld* world() const { return space().world; }

 private:
  planners::PlanningSpace space_;
  bool open_ = true;
};

// The Python classes by id, and the C++ types registered for them (once per id: the registry keeps
// its entries for the life of the process; registering an id again replaces the class). Never
// destroyed: the registry outlives the interpreter.
std::map<std::string, py::object>& pythonPlanners() {
  static auto* classes = new std::map<std::string, py::object>();
  return *classes;
}

class PythonPlanner : public planners::Planner {
 public:
  PythonPlanner(py::object instance, std::shared_ptr<SpaceView> view)
      : instance_(std::move(instance)), view_(std::move(view)) {}
  ~PythonPlanner() override {
    py::gil_scoped_acquire locked;
    view_->close();
    instance_ = py::object();
  }

  planners::PlanResult plan(const planners::PlanRequest& req) override {
    const auto t0 = std::chrono::steady_clock::now();
    planners::PlanResult r;
    {
      py::gil_scoped_acquire locked;
      py::dict request;
      request["start"] = py::make_tuple(req.start.x, req.start.y);
      request["goal"] = py::make_tuple(req.goal.x, req.goal.y);
      request["clearance"] = req.clearance;
      request["time_budget_s"] = req.time_budget_s;
      request["seed"] = req.seed;
      const py::object request_obj = py::module_::import("swarmform.extensions").attr("PlanRequest")(**request);
      const py::object out = instance_.attr("plan")(request_obj);
      // None or an empty path: no path; otherwise a sequence of (x, y) from start to goal.
      if (!out.is_none()) {
        const py::array_t<double, py::array::c_style | py::array::forcecast> a(out);
        const bool empty = a.size() == 0 && a.ndim() <= 2;  // [] as well as an empty N x 2 array
        if (!empty && (a.ndim() != 2 || a.shape(1) != 2))
          throw py::value_error("a Python planner's plan() must return N x 2 points (x, y) or None");
        // As a scenario's positions: inside the map grown by its reach margin (sim/world_limits.h).
        const core::Bounds reach = sim::reachRegion(view_->space().bounds);
        for (py::ssize_t k = 0; !empty && k < a.shape(0); ++k) {
          const core::Vec2 p{a.at(k, 0), a.at(k, 1)};
          if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw py::value_error("a Python planner's plan() returned a point that is not finite");
          if (!reach.contains(p))
            throw py::value_error("a Python planner's plan() returned the point (" + core::messageNumber(p.x) + ", " +
                                  core::messageNumber(p.y) + "), far outside the map");
          r.path.push_back(p);
        }
      }
    }
    if (r.path.empty()) {
      r.status = planners::PlanStatus::kNoPath;
      r.message = "the Python planner returned no path";
    } else {
      r.status = planners::PlanStatus::kExact;
      r.length = planners::pathLength(r.path);
    }
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  void clear() override {
    py::gil_scoped_acquire locked;
    if (py::hasattr(instance_, "clear")) instance_.attr("clear")();
  }

 private:
  py::object instance_;
  std::shared_ptr<SpaceView> view_;
};

void registerPlanner(const std::string& id, const py::object& cls, const std::string& description, bool deterministic) {
  if (id.empty()) throw py::value_error("a Python planner needs an id");
  planners::PlannerRegistry& reg = planners::PlannerRegistry::instance();
  auto& classes = pythonPlanners();
  if (reg.find(id) != nullptr && classes.count(id) == 0)
    throw py::value_error("planner id '" + id + "' is taken by a C++ planner");
  // Every scenario's built-in instance `astar` (grid A*) wins over a type of that name: a Python
  // planner called astar would never be used.
  if (id == "astar") throw py::value_error("planner id 'astar' is taken by the built-in grid A* instance");
  const bool known = classes.count(id) != 0;
  classes[id] = cls;
  if (known) return;
  planners::PlannerType t;
  t.type = id;
  t.description = description.empty() ? "a planner written in Python" : description;
  t.capabilities.deterministic = deterministic;
  t.factory = [id](const planners::PlanningSpace& space, const planners::Params&) -> std::unique_ptr<planners::Planner> {
    py::gil_scoped_acquire locked;
    auto view = std::make_shared<SpaceView>(space);
    py::object instance = pythonPlanners().at(id)(py::cast(view));
    return std::make_unique<PythonPlanner>(std::move(instance), std::move(view));
  };
  reg.add(std::move(t));
}

}  // namespace

void bindPythonPlanner(py::module_& m) {
  py::class_<SpaceView, std::shared_ptr<SpaceView>>(m, "PlanningSpace")
      .def_property_readonly("bounds",
                             [](const SpaceView& v) {
                               const core::Bounds& b = v.space().bounds;
                               return py::make_tuple(b.min_x, b.min_y, b.max_x, b.max_y);
                             })
      .def_property_readonly("has_world", [](const SpaceView& v) { return v.world() != nullptr; })
      .def(
          "disc_free",
          [](const SpaceView& v, double x, double y, double r) {
            const collision::ObstacleWorld* w = v.world();
            if (w == nullptr) throw py::value_error("disc_free: this space is a grid (see .grid)");
            return w->discFree({x, y}, r);
          },
          py::arg("x"), py::arg("y"), py::arg("r") = 0.0)
      .def(
          "segment_free",
          [](const SpaceView& v, std::pair<double, double> a, std::pair<double, double> b, double r) {
            const collision::ObstacleWorld* w = v.world();
            if (w == nullptr) throw py::value_error("segment_free: this space is a grid (see .grid)");
            return w->segmentFree({a.first, a.second}, {b.first, b.second}, r);
          },
          py::arg("a"), py::arg("b"), py::arg("r") = 0.0)
      .def(
          "distance",
          [](const SpaceView& v, double x, double y) {
            const collision::ObstacleWorld* w = v.world();
            if (w == nullptr) throw py::value_error("distance: this space is a grid (see .grid)");
            return w->nearest({x, y}).distance;
          },
          py::arg("x"), py::arg("y"))
      .def_property_readonly("grid", [](const SpaceView& v) -> py::object {
        const collision::OccupancyGrid* g = v.space().grid;
        if (g == nullptr) return py::none();
        // Rows bottom-up (row 0 at y = origin), 1 = blocked.
        py::array_t<std::uint8_t> a({g->height, g->width});
        std::copy(g->blocked.begin(), g->blocked.end(), a.mutable_data());
        return std::move(a);
      });
  m.def("register_planner", &registerPlanner, py::arg("id"), py::arg("cls"), py::arg("description") = "",
        py::arg("deterministic") = true);
}

}  // namespace swarmform::python
