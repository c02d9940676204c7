// swarmform.Simulation: the step loop driven from Python (a learning agent, a visualiser, a hardware
// bridge): plan as `run` does, then step(k) with the GIL released; positions and velocities are
// read-only views of the live state; obstacles move and agents fail between steps.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "collision/world.h"
#include "core/param_spec.h"
#include "python/bindings/bindings.h"
#include "sim/metric_table.h"
#include "sim/plan_request.h"
#include "sim/replanner.h"
#include "sim/run_setup.h"
#include "sim/simulation.h"
#include "sim/world_limits.h"

namespace swarmform::python {

namespace {

class LiveSimulation {
 public:
  LiveSimulation(const ScenarioSource& source, const py::object& seed, const py::object& planner,
                 const py::object& controller, int threads) {
    if (threads < 1 || threads > 256) throw py::value_error("threads must be from 1 to 256");
    const std::vector<std::string> extra = runOverrides(seed, planner, controller);
    bool replans = false;
    {
      py::gil_scoped_release unlocked;
      setup_ = std::make_unique<sim::RunSetup>(loadSetup(source, extra));
      const sim::Scenario& s = setup_->scenario;
      sim::requirePlanarRun(s);  // as run(): the swarm flies in 2D only
      // Its own world, so obstacles can be moved without touching the setup's.
      for (const collision::Obstacle& o : s.obstacles) world_.add(o);
      // As run(): with unknown obstacles or replanning the first plan is made on the swarm's map.
      replans = sim::hasUnknownObstacles(s) || s.replan.enabled;
      collision::ObstacleWorld map;
      if (replans) sim::buildSwarmMap(s, map);
      planners::PlanningSpace space{replans ? &map : &world_, nullptr, s.bounds};
      std::unique_ptr<planners::Planner> p = sim::makePlanner(*setup_, space);
      plan_ = p->plan(sim::planRequest(s, s.seed));
      const bool planned = planners::solved(plan_.status) && !plan_.path.empty();
      path_ = planned ? plan_.path : std::vector<core::Vec2>{s.start};
      formation::AgentParams agents = s.agents;
      agents.dt = s.dt;
      sim_ = std::make_unique<sim::Simulation>(agents, sim::placeAgents(s, world_), world_, path_, setup_->layers,
                                               setup_->controller, sim::swarmOptions(s, threads));
    }
    if (replans &&
        PyErr_WarnEx(PyExc_UserWarning,
                     "this scenario replans (replan: or unknown obstacles); a Simulation plans once and never "
                     "replans, so after run()'s first replan its states differ from run()'s",
                     1) != 0)
      throw py::error_already_set();
  }

  void step(long k) {
    if (k < 0) throw py::value_error("step(k): k must be >= 0");
    py::gil_scoped_release unlocked;
    auto checked = std::chrono::steady_clock::now();
    for (long i = 0; i < k; ++i) {
      // As a run: step k moves the agents from t = (k - 1) dt and sees the world then.
      if (world_.hasMotions()) world_.setTime(sim_->time());
      sim_->advance();
      // Ctrl-C between two steps (every 50 ms): KeyboardInterrupt, the state as it is after step i.
      if (std::chrono::steady_clock::now() - checked > std::chrono::milliseconds(50)) {
        py::gil_scoped_acquire locked;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        checked = std::chrono::steady_clock::now();
      }
    }
  }

  py::dict metrics() {
    sim::StateMetrics m;
    {
      py::gil_scoped_release unlocked;
      m = sim_->evaluate();
    }
    py::dict d;
    d["t"] = sim_->time();
    for (const sim::StepMetricInfo& info : sim::stepMetrics()) d[info.column] = m.*info.value;
    return d;
  }

  void moveObstacle(std::size_t i, double dx, double dy) {
    if (i >= world_.size())
      throw py::index_error("obstacle " + std::to_string(i) + " does not exist (the scenario has " +
                            std::to_string(world_.size()) + ")");
    // As the loader caps every length: finite, and no farther than the map's reach span (issue 32:
    // coordinates near 1e154 overflow FCL).
    const double reach = sim::reachSpan(setup_->scenario.bounds);
    if (!(std::fabs(dx) <= reach) || !(std::fabs(dy) <= reach))
      throw py::value_error("move_obstacle: the offset (" + core::messageNumber(dx) + ", " + core::messageNumber(dy) +
                            ") must be finite and at most " + core::messageNumber(reach) + " m on each axis");
    collision::Pose pose = world_.pose(i);
    pose.offset = {dx, dy};
    world_.setPose(i, pose);
  }

  void failAgent(std::size_t i, const std::string& kind) {
    if (i >= sim_->size())
      throw py::index_error("agent " + std::to_string(i) + " does not exist (the swarm has " +
                            std::to_string(sim_->size()) + ")");
    sim::FaultKind k;
    if (kind == "stop") k = sim::FaultKind::kStop;
    else if (kind == "vanish") k = sim::FaultKind::kVanish;
    else if (kind == "drift") k = sim::FaultKind::kDrift;
    else throw py::value_error("unknown failure kind '" + kind + "' (expected stop, vanish or drift)");
    // An agent fails once (the simulator keeps the first failure): a second call would be ignored.
    const sim::FaultKind now = sim_->health()[i];
    if (now != sim::FaultKind::kHealthy || failed_.count(i) != 0)
      throw py::value_error("agent " + std::to_string(i) + " has already failed (" +
                            (now != sim::FaultKind::kHealthy ? sim::toString(now) : sim::toString(failed_.at(i))) +
                            "); an agent fails once");
    sim_->failAgent(i, k);
    failed_[i] = k;
  }

  const sim::Simulation& sim() const { return *sim_; }
  const planners::PlanResult& plan() const { return plan_; }
  const collision::ObstacleWorld& world() const { return world_; }

 private:
  std::unique_ptr<sim::RunSetup> setup_;
  collision::ObstacleWorld world_;
  planners::PlanResult plan_;
  std::vector<core::Vec2> path_;
  std::unique_ptr<sim::Simulation> sim_;  // last: it refers to world_ and path_
  std::map<std::size_t, sim::FaultKind> failed_;  // by fail_agent, due from the next step
};

py::object agentView(const py::object& self, const std::vector<core::Vec2>& v) {
  return readOnlyView(reinterpret_cast<const double*>(v.data()), {static_cast<long>(v.size()), 2}, self);
}

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<LiveSimulation>(m, "Simulation")
      .def(py::init<const ScenarioSource&, const py::object&, const py::object&, const py::object&, int>(),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("planner") = py::none(),
           py::arg("controller") = py::none(), py::arg("threads") = 1)
      .def("step", &LiveSimulation::step, py::arg("k") = 1)
      .def("metrics", &LiveSimulation::metrics)
      .def("move_obstacle", &LiveSimulation::moveObstacle, py::arg("index"), py::arg("dx"), py::arg("dy"))
      .def("fail_agent", &LiveSimulation::failAgent, py::arg("agent"), py::arg("kind") = "stop")
      .def_property_readonly("time", [](const LiveSimulation& s) { return s.sim().time(); })
      .def_property_readonly("step_index", [](const LiveSimulation& s) { return s.sim().stepIndex(); })
      .def_property_readonly("n", [](const LiveSimulation& s) { return s.sim().size(); })
      .def_property_readonly("positions",
                             [](const py::object& self) {
                               return agentView(self, self.cast<const LiveSimulation&>().sim().positions());
                             })
      .def_property_readonly("velocities",
                             [](const py::object& self) {
                               return agentView(self, self.cast<const LiveSimulation&>().sim().velocities());
                             })
      .def_property_readonly("health",
                             [](const LiveSimulation& s) {
                               std::vector<std::string> h;
                               for (sim::FaultKind k : s.sim().health()) h.push_back(sim::toString(k));
                               return h;
                             })
      .def_property_readonly("plan_status",
                             [](const LiveSimulation& s) { return std::string(planners::toString(s.plan().status)); })
      .def_property_readonly("obstacle_count", [](const LiveSimulation& s) { return s.world().size(); })
      .def(
          "obstacle_distance",
          [](const LiveSimulation& s, double x, double y) { return s.world().nearest({x, y}).distance; },
          py::arg("x"), py::arg("y"));
}

}  // namespace swarmform::python
