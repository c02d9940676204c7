#pragma once
// The step loop (docs/architecture.md, two phases like RVO2): from one snapshot, (1) neighbours through the
// spatial index, the negotiation step, carrots, every agent's command (optionally on T threads over
// disjoint ranges, identical results for any T); then (2) p += v dt for every agent.
// A Simulation is built from explicit parts (agents, positions, world, path, layers, controller), so a
// library user needs no scenario file; runScenario() is the scenario layer on top: it takes a validated
// setup (sim/run_setup.h), plans, places the agents, builds the parts and runs the steps with metrics,
// recording and the summary.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "formation/controller.h"
#include "formation/neighbours.h"
#include "formation/shape_layers.h"
#include "planners/planner.h"
#include "sim/metric_table.h"
#include "sim/metrics.h"
#include "sim/reference.h"
#include "sim/replanner.h"
#include "sim/scenario.h"
#include "sim/spatial_index.h"
#include "sim/uncertainty.h"

namespace swarmform::core {
class ThreadPool;
}
namespace swarmform::collision {
class ObstacleWorld;
}
namespace swarmform::formation {
class MessageChannel;
}

namespace swarmform::sim {

struct RunSetup;  // sim/run_setup.h
class NavigationField;  // sim/navigation_field.h

// Initial positions (seeded by the placement stream, docs/scenario.md "Random streams"). Every agent keeps
// placement.min_distance from the others, max(body_radius, min_distance / 2) from obstacles and stays
// inside the map; random placements resample a rejected point (deterministically), and `resamples`
// (if given) receives how many draws were rejected. Throws InputError (scenario file, swarm.placement)
// when the agents do not fit.
std::vector<Vec2> placeAgents(const Scenario& scenario, const collision::ObstacleWorld& world,
                              std::size_t* resamples = nullptr);

// "goal" or "travel": the scenario's shape.placement with "auto" resolved for its controller (the
// paper law steers by the carrot, so its layer waits at the goal; the shape-assembly law has no
// carrot input, so its layer rides on the reference).
std::string resolvedPlacement(const Scenario& scenario);

// What a Simulation needs besides its parts: the formation reference and where the layer sits.
struct SwarmOptions {
  double reference_speed = 1.0;     // m/s along the path
  int lookahead_steps = 100;        // the carrot is reference_speed * dt * lookahead_steps ahead
  double informed_gain = 0.1;       // per step: an informed agent's estimate x += gain * (ref - x)
  double consensus_fraction = 0.9;  // eps = fraction / (d_max + 1)
  // false: the layer waits at `goal` with `heading`; true: it rides on each agent's reference estimate
  // and its heading is negotiated toward `heading`.
  bool travel = false;
  Vec2 goal;
  double heading = 0.0;                // rad
  // Initial heading estimates of a travelling layer: "zero", "random" or "negotiated" (= heading);
  // see ReferenceSpec::heading_estimates.
  std::string heading_estimates = "zero";
  std::vector<std::uint8_t> informed;  // per agent (1: knows the true reference); empty: every agent
  int threads = 1;                     // >= 1; results are identical for any count
  // The uncertainty models (sim/uncertainty.h; all off: the perfect simulation) and the master seed
  // their streams derive from.
  UncertaintySpec uncertainty;
  std::uint64_t seed = 1;
};

// The scenario's options: its reference section, resolvedPlacement, goal and heading, and
// ceil(N * informed_fraction) informed agents chosen by the seed's informed stream.
SwarmOptions swarmOptions(const Scenario& scenario, int threads = 1);

class Simulation {
 public:
  // From parts (RVO2-style): agent i starts at positions[i] (at rest, its reference estimate there);
  // `controller` was made for `layers` and `agents` (formation::makeController); agents.dt is the step.
  // `world` must outlive the simulation; `path` has at least one point.
  Simulation(const formation::AgentParams& agents, std::vector<Vec2> positions, const collision::ObstacleWorld& world,
             const std::vector<Vec2>& path, std::shared_ptr<const formation::ShapeLayers> layers,
             std::shared_ptr<const formation::Controller> controller, SwarmOptions options = {});
  // From a scenario: its layers, controller, placement (placeAgents) and swarmOptions.
  // `world` and `path` (at least one point) must outlive the simulation. threads >= 1.
  Simulation(const Scenario& scenario, const collision::ObstacleWorld& world, const std::vector<Vec2>& path,
             int threads = 1);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One step: negotiation, commands, integration, then neighbours and safety for the new state.
  void advance();
  // Shape metrics of the current state (coverage, entering, uniformity, polarisation, min separation).
  StateMetrics evaluate();
  // The registered metrics (sim/metric_registry.h) of one state into m.plugin.
  void evaluatePlugins(std::span<const Vec2> pos, std::span<const Vec2> vel, const formation::Pose& pose,
                       StateMetrics& m) const;

  std::size_t stepIndex() const { return step_; }
  double time() const { return static_cast<double>(step_) * dt_; }
  std::size_t size() const { return pos_.size(); }
  const std::vector<Vec2>& positions() const { return pos_; }
  const std::vector<Vec2>& velocities() const { return vel_; }
  const std::vector<Vec2>& estimates() const { return est_; }  // reference-position estimates
  const std::vector<formation::Pose>& layerPoses() const { return pose_; }
  const std::vector<Vec2>& targets() const { return target_; }
  const std::vector<std::uint8_t>& informed() const { return informed_; }
  const formation::Neighbours& neighbours() const { return nb_; }
  const formation::ShapeLayers& layers() const { return *layers_; }
  const PathReference& path() const { return path_; }
  const SafetyMonitor& safety() const { return safety_; }
  formation::Pose formationPose() const { return meanPose(pose_); }
  // The pose the shape metrics of evaluate() use: formationPose(), or the mean over the healthy agents
  // once one has failed.
  formation::Pose metricPose() const;
  // Replanning (sim/replanner.h): from now on the reference moves along `path` from its first point,
  // which should be near the negotiated reference, at reference_speed; carrots follow the new path.
  void switchPath(const std::vector<Vec2>& path);
  // Per-agent guidance around the swarm's map (sim/navigation_field.h; issue 29): from the next step
  // on, each agent's SwarmView::guide is field->direction(its position) and guide_blocked says whether
  // the straight line from it to the field's goal is blocked on the field. Null: none (the default).
  // The field must outlive the simulation or be reset.
  void setNavigationField(const NavigationField* field);
  // An obstacle appeared over agents (a door closing on them; issue 29): every healthy agent whose body
  // overlaps one of `appeared` is put just outside it, along the way out from its nearest boundary
  // point and past any agent already there. Returns the agent-obstacle contacts that removed (the
  // obstacle's doing, counted apart from the swarm's collisions). A pushed agent is put at rest (its old
  // velocity would carry it back in). `world` is at the current time.
  std::size_t pushOutOf(const collision::ObstacleWorld& world, const std::vector<std::size_t>& appeared);
  // The true reference's arc length on the current path, and the negotiated formation reference (the
  // mean of the healthy agents' reference estimates).
  double referenceArc() const;
  Vec2 negotiatedReference() const;
  // The true reference at the current time.
  Vec2 referencePosition() const;
  Vec2 referenceVelocity() const;
  bool referenceArrived() const;
  Vec2 centroid() const;
  // The uncertainty models (docs/uncertainty.md). health()[i] is agent i's FaultKind (all healthy
  // without faults); the shape metrics of evaluate() are over the healthy agents.
  const std::vector<FaultKind>& health() const { return health_; }
  std::size_t healthyCount() const;
  // Max distance of a healthy agent's reference estimate from the true reference (m).
  double estimateSpread() const;
  // The time the last healthy informed agent failed (no agent pulls toward the reference after it).
  std::optional<double> informedLostAt() const { return informed_lost_at_; }
  const std::vector<FaultEvent>& faultsSoFar() const { return occurred_; }  // in order
  // Fails `agent` as of now (a step-by-step user's event, like a scenario's faults.events entry): it
  // takes effect at the next advance(). A perfect simulation switches to the uncertain step with every
  // model off. Throws std::out_of_range / std::invalid_argument for a bad agent or kHealthy.
  void failAgent(std::size_t agent, FaultKind kind);
  std::size_t placementResamples() const { return resamples_; }  // scenario constructor's placement; 0 from parts
  const std::string& placementMode() const { return mode_; }

 private:
  struct FromScenario;  // the parts the scenario constructor builds
  Simulation(FromScenario parts, const collision::ObstacleWorld& world, const std::vector<Vec2>& path);
  static FromScenario fromScenario(const Scenario& s, const collision::ObstacleWorld& world, int threads);
  void refreshLayerPoses();
  void rebuildNeighbours();
  void computeAll();
  // The uncertain step (options_.uncertainty.on()): faults, channel, measured views, actuation.
  void applyFaults();
  void startUncertainState();
  void advanceUncertain();
  void computeMeasured();
  void filterGraphs();

  formation::AgentParams agents_;
  SwarmOptions options_;
  const collision::ObstacleWorld* world_;
  PathReference path_;
  ReferenceMotion motion_;
  double path_t0_ = 0.0;  // the time the current path was adopted (its reference starts there)
  double dt_, lookahead_;
  bool travel_ = false;
  bool uses_path_target_ = false;  // the controller reads path_target_ (own-position carrots)
  std::string mode_;
  std::size_t step_ = 0, resamples_ = 0;
  std::shared_ptr<const formation::ShapeLayers> layers_;
  std::shared_ptr<const formation::Controller> controller_;
  std::vector<Vec2> pos_, vel_, cmd_, est_, est_next_, west_, west_next_, target_, ref_vel_, path_target_;
  std::vector<double> head_, head_next_, uniformity_scratch_;
  std::vector<formation::Pose> pose_;
  std::vector<std::uint8_t> informed_;
  formation::Neighbours nb_;
  SpatialIndex index_;
  SafetyMonitor safety_;
  std::unique_ptr<ShapeScorer> scorer_;
  std::unique_ptr<core::ThreadPool> pool_;  // the per-step loops over agents
  // Uncertainty state (unused when every model is off).
  bool uncertain_ = false, any_fault_ = false, any_vanished_ = false;
  std::vector<FaultKind> health_;
  std::vector<FaultEvent> planned_faults_, occurred_;
  std::size_t next_fault_ = 0;
  std::vector<Vec2> drift_vel_;
  std::vector<std::uint32_t> silent_;  // per agent: steps since its last received packet
  std::vector<double> speed_limit_;
  const NavigationField* field_ = nullptr;
  std::vector<Vec2> guide_;  // per agent: field_->direction (empty without a field)
  std::vector<std::uint8_t> guide_blocked_;  // per agent: the straight line to the goal is not clear
  void refreshGuide();
  std::vector<double> view_head_;  // per agent: where its field of view points (rad)
  std::vector<Vec2> lagged_;  // per agent: the actuator's noise-free lagged velocity (sim/uncertainty.h)
  std::vector<std::uint8_t> informed_now_, ignore_obstacles_;
  std::optional<double> informed_lost_at_;
  std::unique_ptr<formation::MessageChannel> channel_;
  formation::Neighbours comm_nb_, safety_nb_;
  SpatialIndex comm_index_;
  std::unique_ptr<ShapeScorer> healthy_scorer_;
  std::vector<Vec2> healthy_pos_, healthy_vel_;
  std::vector<formation::Pose> healthy_pose_;
  std::vector<double> healthy_nearest_;
};

struct RunOptions {
  int threads = 1;
  bool record_trajectories = true;
  bool record_metrics = true;
  // Shape metrics every step (exact t_enter95 / t_cover95); false: only on recorded steps.
  bool metrics_every_step = true;
  const std::atomic<bool>* cancel = nullptr;  // stops the run early (summary.cancelled)
};

// One row of metrics.csv: the step metrics (sim/metric_table.h) at time t.
struct MetricsRow : StateMetrics {
  double t = 0.0;
};

struct RunSummary {
  std::optional<double> t_enter95_s, t_cover95_s;  // first time the rate reaches 0.95
  double final_coverage = 0.0, final_entering = 0.0, final_uniformity = 0.0, final_polarisation = 0.0;
  std::vector<double> final_plugin;  // the registered metrics at the final state (registration order)
  std::size_t collisions = 0, agent_collisions = 0, obstacle_collisions = 0, max_simultaneous_contacts = 0;
  // The part of obstacle_collisions with obstacles that change (move, appear, disappear).
  std::size_t moving_obstacle_collisions = 0;
  // Agent-obstacle contacts made by an obstacle appearing over agents (a door closing on them): the
  // agents are pushed out (Simulation::pushOutOf) and these are not in `collisions`.
  std::size_t appeared_over_agents = 0;
  // Dynamic runs (RunResult::dynamic): plans after the first, the wall time of all plans, and the
  // distance the healthy agents' centroid flew.
  std::size_t replans = 0;
  double planning_time_s = 0.0, flown_path_m = 0.0;
  // Contacts (overlapping agent pairs or agent-obstacle overlaps) already present at t = 0, from a
  // placement that allows them; they are counted in `collisions` too.
  std::size_t initial_overlaps = 0;
  double min_separation_m = 0.0;          // min centre distance of two agents (capped at r_sense)
  double min_obstacle_clearance_m = 0.0;  // min centre-to-obstacle-surface distance (inf: no obstacle)
  // Mean / max distance of the swarm centroid to the path while the reference is still moving.
  double path_tracking_error_m = 0.0, path_tracking_max_m = 0.0;
  bool success = false;  // both success thresholds reached by success.within_s
  bool cancelled = false;
  std::size_t steps = 0;
  std::size_t informed = 0;
  std::size_t placement_resamples = 0;
  std::string placement_mode;  // goal | travel
  double cell_side_m = 0.0;
  double wall_time_s = 0.0, sim_time_s = 0.0;
};

struct RunResult {
  std::uint64_t seed = 0;
  std::string scenario, planner_id, planner_type, controller;
  planners::PlanResult plan;
  std::size_t n = 0;
  std::vector<MetricsRow> metrics;  // one per recorded state
  // Recorded states: record_t[k], and agent i at record_pos[k * n + i] / record_vel[k * n + i].
  std::vector<double> record_t;
  std::vector<Vec2> record_pos, record_vel;
  // Per recorded state, the formation pose the metrics used (Simulation::metricPose()): replay.html
  // counts an agent "entered" at that frame's pose, as metrics.csv does.
  std::vector<formation::Pose> record_pose;
  std::vector<Vec2> final_positions;
  formation::Pose final_pose;  // formation pose (mean of estimates) at the end
  std::vector<std::uint8_t> informed;
  RunSummary summary;
  // Only with an uncertainty model on (docs/uncertainty.md): per recorded state, and the run's figures.
  struct UncertaintyRow {
    double t = 0.0, estimate_spread_m = 0.0;
    std::size_t healthy = 0;
  };
  bool uncertain = false;
  std::vector<UncertaintyRow> uncertainty;
  std::vector<FaultEvent> faults;  // the failures that happened, in order
  double max_estimate_spread_m = 0.0;
  std::size_t healthy_agents = 0;
  std::optional<double> informed_lost_at_s;
  // Dynamic environments (docs/dynamic.md): true when an obstacle moves, appears or is unknown, or
  // replanning is on. Then `plans` holds every plan (plans[0] is `plan`, at t = 0) and `discoveries`
  // the unknown obstacles the agents sensed.
  bool dynamic = false;
  // True when the run guided its agents by a navigation field (replanning on, obstacles, and
  // replan.navigation_field not switched off).
  bool navigation_field = false;
  std::vector<PlanRecord> plans;
  std::vector<Discovery> discoveries;
};

// Plans (the setup's planner, seeded by the planner stream), places the agents and runs the steps on
// the setup's world, layers and controller. A failed plan is not an exception: plan.status says why,
// no step is run and the initial state is recorded. Throws InputError for bad input found late
// (placement).
RunResult runScenario(const RunSetup& setup, const RunOptions& options = {});
// The same for an in-memory scenario: makeRunSetup(scenario), then the run.
RunResult runScenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace swarmform::sim
