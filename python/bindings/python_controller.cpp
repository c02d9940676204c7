// Controllers written in Python: a function of one swarm snapshot (NumPy arrays) returning every
// agent's velocity command, registered in the controller registry under a name, so a scenario's
// `controller: {name: ...}`, run(controller=...) and bench use it. For prototyping a law before it
// is written in C++: each call holds the GIL and copies the snapshot (O(N) per step).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>

#include "collision/world.h"
#include "formation/controller.h"
#include "python/bindings/bindings.h"

namespace swarmform::python {

namespace {

// Name -> the Python function (replaced when a name is registered again). Never destroyed: the
// registry outlives the interpreter.
std::map<std::string, py::object>& pythonControllers() {
  static auto* functions = new std::map<std::string, py::object>();
  return *functions;
}

py::array_t<double> points(std::span<const core::Vec2> v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(core::Vec2));
  return a;
}

class PythonController : public formation::Controller {
 public:
  PythonController(std::string name, const formation::ShapeLayers& layers, const formation::AgentParams& agents)
      : name_(std::move(name)), agents_(agents), cell_side_(layers.cellSide()) {
    // The shape's black cells in the layer frame (x right, y up, metres), fixed for the run.
    for (int row = 0; row < layers.height(); ++row)
      for (int col = 0; col < layers.width(); ++col)
        if (layers.isBlack(col, row)) cells_.push_back(layers.cellCenterLocal(col, row));
  }
  ~PythonController() override {
    if (!cells_array_) return;
    py::gil_scoped_acquire locked;
    cells_array_.reset();
  }

  std::string_view name() const override { return name_; }

  void computeCommands(const formation::SwarmView& view, std::size_t begin, std::size_t end,
                       std::span<core::Vec2> out) const override {
    const std::size_t n = view.position.size();
    py::gil_scoped_acquire locked;
    if (!cells_array_) cells_array_ = std::make_unique<py::object>(points(cells_));
    py::dict s;
    s["position"] = points(view.position);
    s["velocity"] = points(view.velocity);
    s["target"] = points(view.target);
    s["reference_velocity"] = points(view.reference_velocity);
    py::array_t<double> pose({static_cast<py::ssize_t>(n), py::ssize_t{3}});
    auto pw = pose.mutable_unchecked<2>();
    for (std::size_t i = 0; i < n; ++i) {
      pw(i, 0) = view.layer_pose[i].center.x;
      pw(i, 1) = view.layer_pose[i].center.y;
      pw(i, 2) = view.layer_pose[i].heading;
    }
    s["layer_pose"] = pose;
    // Each agent's nearest obstacle point and signed distance (inf without obstacles).
    py::array_t<double> near({static_cast<py::ssize_t>(n), py::ssize_t{2}});
    py::array_t<double> dist(static_cast<py::ssize_t>(n));
    auto nw = near.mutable_unchecked<2>();
    auto dw = dist.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i) {
      collision::NearestPoint np;
      if (view.world != nullptr) np = view.world->nearest(view.position[i]);
      nw(i, 0) = np.point.x;
      nw(i, 1) = np.point.y;
      dw(i) = np.distance;
    }
    s["obstacle_point"] = near;
    s["obstacle_distance"] = dist;
    s["cells"] = *cells_array_;
    s["cell_side"] = cell_side_;
    s["body_radius"] = agents_.body_radius;
    s["r_avoid"] = agents_.r_avoid;
    s["r_sense"] = agents_.r_sense;
    s["v_max"] = agents_.v_max;
    s["dt"] = agents_.dt;
    const py::object snapshot = py::module_::import("swarmform.extensions").attr("SwarmSnapshot")(**s);
    const py::object result = pythonControllers().at(name_)(snapshot);
    const py::array_t<double, py::array::c_style | py::array::forcecast> cmd(result);
    if (cmd.ndim() != 2 || static_cast<std::size_t>(cmd.shape(0)) != n || cmd.shape(1) != 2)
      throw py::value_error("the Python controller '" + name_ + "' must return " + std::to_string(n) +
                            " x 2 velocity commands");
    for (std::size_t i = begin; i < end; ++i) {
      const core::Vec2 v{cmd.at(i, 0), cmd.at(i, 1)};
      if (!std::isfinite(v.x) || !std::isfinite(v.y))
        throw py::value_error("the Python controller '" + name_ + "' returned a command that is not finite (agent " +
                              std::to_string(i) + ")");
      out[i - begin] = formation::saturate(v, agents_.v_max);
    }
  }

 private:
  std::string name_;
  formation::AgentParams agents_;
  double cell_side_;
  std::vector<core::Vec2> cells_;
  mutable std::unique_ptr<py::object> cells_array_;  // made with the GIL on first use
};

void registerController(const std::string& name, const py::function& fn, const std::string& description,
                        const std::string& placement) {
  if (name.empty()) throw py::value_error("a Python controller needs a name");
  formation::ControllerRegistry& reg = formation::ControllerRegistry::instance();
  auto& functions = pythonControllers();
  if (reg.find(name) != nullptr && functions.count(name) == 0)
    throw py::value_error("controller name '" + name + "' is taken by a C++ controller");
  const bool known = functions.count(name) != 0;
  functions[name] = fn;
  if (known) return;
  formation::ControllerType t;
  t.name = name;
  t.description = description.empty() ? "a controller written in Python" : description;
  t.placement = placement;
  t.factory = [name](const formation::Gains&, const formation::ShapeLayers& layers,
                     const formation::AgentParams& agents) -> std::unique_ptr<formation::Controller> {
    return std::make_unique<PythonController>(name, layers, agents);
  };
  reg.add(std::move(t));
}

}  // namespace

void bindPythonController(py::module_& m) {
  m.def("register_controller", &registerController, py::arg("name"), py::arg("fn"), py::arg("description") = "",
        py::arg("placement") = "goal");
}

}  // namespace swarmform::python
