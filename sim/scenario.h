#pragma once
// A scenario: everything one run needs, read from YAML (schema and defaults: docs/scenario.md).
// loadScenario() validates everything it can before anything big is allocated, so bad input is one
// line "file:line: what is wrong (expected ...)" (core::InputError) and never a crash later.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "core/vec2.h"
#include "core/vec3.h"
#include "formation/controller.h"
#include "formation/shape_raster.h"
#include "formation/shape_source.h"
#include "planners/registry.h"
#include "sim/replan_spec.h"
#include "sim/uncertainty.h"

namespace swarmform::collision {
class ObstacleWorld;
class SolidWorld;
}

namespace swarmform::sim {

using core::Vec2;

// Initial placement of the agents around `center` (default: the scenario's start).
struct PlacementSpec {
  std::string type = "disc";  // disc | grid | random_box | file
  std::string path;           // file: the positions CSV (x,y header, one row per agent), resolved
  Vec2 center;                // filled with `start` when the key is absent
  // disc: uniform in a disc of this radius (m); <= 0 (default): chosen from N and min_distance so the
  // agents fill about a third of the disc (0.9 * min_distance * sqrt(N)).
  double radius = 0.0;
  double spacing = 1.0;  // grid: distance between grid points (m), rows of ceil(sqrt(N))
  Vec2 size{0.0, 0.0};   // random_box: width, height (m); 0: square of side 1.6 * min_distance * sqrt(N)
  // Minimum centre distance between two agents at t = 0 (m); default 2 * body_radius + 0.4. Random
  // placements resample (deterministically) until every agent keeps it and keeps
  // max(body_radius, min_distance / 2) from every obstacle and stays inside the map.
  double min_distance = 0.0;
  int line = 0;  // scenario line of swarm.placement (for late placement errors)
};

struct ShapeSpec {
  std::string file;                        // image (PGM/PNG), resolved against the scenario's folder
  std::vector<std::vector<Vec2>> polygon;  // or inline rings (outer, then holes), any unit
  double polygon_resolution = 0.0;         // cell side for the polygon, same unit; <= 0: extent / 100
  int K = 30;                              // gray levels (eq. 1)
  double heading = 0.0;                    // rad, layer orientation (reference value)
  // goal: the layer waits at the goal (end of the path); travel: it rides on each agent's reference
  // estimate (and the heading is negotiated); auto: goal for the paper law, travel for shape_assembly.
  std::string placement = "auto";
  std::string source;                     // or a shape source's name (`shape.type`, from a plugin)
  formation::ShapeParams source_params;  // its full parameter set (defaults filled in)
  formation::ShapeRaster raster;  // loaded/rasterised by loadScenario
};

// The formation reference moving along the planned path (docs/controllers.md).
struct ReferenceSpec {
  double speed = -1.0;              // m/s along the path (arc length per second); < 0: swarm.v_max
  int lookahead_steps = 100;        // m of eq. 14: the carrot is speed * dt * m metres ahead on the path
  double informed_gain = 0.1;       // per step: an informed agent's estimate x += gain * (ref - x)
  double consensus_fraction = 0.9;  // eps = fraction / (d_max + 1) (< 1 / d_max, eq. 10)
  // Each agent's heading estimate at t = 0 when the layer travels (it is then negotiated toward
  // shape.heading): "zero", "random" (uniform in [-pi, pi), its own seeded stream) or "negotiated"
  // (already shape.heading, as after a negotiation before the start).
  std::string heading_estimates = "zero";
};

struct PlannerSpec {
  std::string id = "astar";      // an instance id from `instances`, or a planner type id with defaults
  std::string type;              // resolved type
  planners::ParamValues params;  // resolved instance parameters (defaults come from the type)
  double clearance = -1.0;       // m, every path point keeps it from obstacles; < 0: planClearance()
  double time_budget_s = 5.0;
  // All instances declared by the scenario (id -> type + params), for the benchmark.
  std::vector<planners::PlannerInstance> instances;
  // id -> the validated parameters (defaults filled in) of each declared instance, kept by the loader
  // so the run does not validate them again.
  std::map<std::string, planners::Params> validated;
};

struct SuccessSpec {
  double entering = 0.95;  // thresholds both rates must reach ...
  double coverage = 0.95;
  double within_s = -1.0;  // ... by this time (s); < 0: by the end of the run
  // false (the default): a run with a collision (a contact made during the run; the placement's
  // initial overlaps and the contacts of an obstacle appearing over agents are not the swarm's) has
  // not succeeded, whatever its rates. true: the rates alone decide.
  bool allow_collisions = false;
};

struct Scenario {
  std::string file;      // the scenario file as given ("" for an in-memory scenario)
  std::string base_dir;  // relative paths resolve against this folder
  std::string name = "scenario";
  std::uint64_t seed = 1;  // master seed; every random stream derives from it (see sim/rng.h)

  core::Bounds bounds{0.0, 0.0, 50.0, 50.0};  // map: {bounds: [min_x, min_y, max_x, max_y]} (m)
  std::vector<collision::Obstacle> obstacles;
  Vec2 start{10.0, 10.0};
  Vec2 goal{40.0, 40.0};
  // 3 when map.bounds has six numbers [min_x, min_y, min_z, max_x, max_y, max_z] (docs/3d.md): then
  // the heights below are set, start and goal have three numbers, and `bounds`, `start`, `goal` hold
  // their xy parts. 2D scenarios leave them at 0.
  int dimensions = 2;
  double min_z = 0.0, max_z = 0.0;
  double start_z = 0.0, goal_z = 0.0;

  std::size_t n = 30;  // swarm.n
  PlacementSpec placement;
  formation::AgentParams agents;   // body_radius, r_avoid, r_sense, v_max; agents.dt = dt
  double informed_fraction = 0.2;  // ceil(N * fraction) informed agents

  double dt = 0.01;        // s
  double duration = 20.0;  // s
  int record_every = 10;   // steps between recorded rows (metrics.csv, trajectories.csv)

  ShapeSpec shape;
  std::string controller = formation::defaultControllerName();
  formation::Gains gains;  // only the ones given; the controller fills defaults
  ReferenceSpec reference;
  PlannerSpec planner;
  std::vector<std::string> plugins;  // resolved paths of planner plugins (loaded through setPluginLoader's hook)
  SuccessSpec success;
  // sensing, communication, actuation, faults (docs/uncertainty.md); all off by default.
  UncertaintySpec uncertainty;
  // replanning during the run and the sensing of unknown obstacles (docs/dynamic.md); off by default.
  ReplanSpec replan;

  std::size_t steps() const;  // round(duration / dt)
};

// The 3D views of a 3D scenario's map and end points (for a 2D one, at height 0).
inline core::Bounds3 bounds3(const Scenario& s) {
  return {s.bounds.min_x, s.bounds.min_y, s.min_z, s.bounds.max_x, s.bounds.max_y, s.max_z};
}
inline core::Vec3 start3(const Scenario& s) { return {s.start, s.start_z}; }
inline core::Vec3 goal3(const Scenario& s) { return {s.goal, s.goal_z}; }

// The clearance the planner must keep: planner.clearance, or 2 r_avoid (about the swarm's radius)
// when the scenario gives none. The one place that fallback is written.
inline double planClearance(const Scenario& s) {
  return s.planner.clearance >= 0.0 ? s.planner.clearance : 2.0 * s.agents.r_avoid;
}

// Refused before allocating anything (docs/reliability.md, "limits").
inline constexpr std::size_t kMaxAgents = 10'000'000;
inline constexpr std::size_t kMaxSteps = 100'000'000;
// What one scenario may list (issue 32; with the YAML node budget of core/yaml_budget.h): entries of
// `obstacles`, and vertices of `shape.polygon` over all its rings.
inline constexpr std::size_t kMaxObstacleEntries = 100'000;
inline constexpr std::size_t kMaxShapeVertices = 100'000;

// What validating a scenario builds on the way (the obstacle world for the start/goal checks, the shape
// layers and the controller to check the shape and the gains), handed out so a run does not build it
// again (sim/run_setup.h).
struct ScenarioParts {
  std::shared_ptr<const collision::ObstacleWorld> world;   // 2D scenarios
  std::shared_ptr<const collision::SolidWorld> solids;     // 3D scenarios
  std::shared_ptr<const formation::ShapeLayers> layers;
  std::shared_ptr<const formation::Controller> controller;
};

// How a scenario's `plugins:` entries are loaded. The loader itself loads no library: it resolves each
// path against the scenario's folder, records it in Scenario::plugins and hands it to this hook, in
// file order, before it reads the planner section (whose instances may name a plugin's types). The
// executables install one (apps/plugins.cpp: each library once per process); without a hook the paths
// are only recorded. What the hook throws becomes the entry's "file:line: ..." error. Install it
// before loading scenarios on several threads.
using PluginLoader = std::function<void(const std::string& path)>;
void setPluginLoader(PluginLoader loader);

// Reads and validates a scenario file. `overrides` are "dotted.key=value" strings (--set), applied to
// the YAML tree before validation; value is parsed as YAML ("[1, 2]" is a list). Throws
// core::InputError (one line, file:line) on any bad input. `parts`, when given, receives what the
// validation built.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {},
                      ScenarioParts* parts = nullptr);
// The same from YAML text (`file` is used for messages and `base_dir` for relative paths).
Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& file, const std::string& base_dir,
                                const std::vector<std::string>& overrides = {}, ScenarioParts* parts = nullptr);

// The scenario's YAML text with `overrides` (--set) applied, as one document (what a scenario written
// out with those keys would hold). Throws core::InputError as loadScenarioFromString does for a
// malformed document or override; nothing else is validated.
std::string applyOverridesToYaml(const std::string& yaml_text, const std::string& file,
                                 const std::vector<std::string>& overrides);

// Applies the (already validated) planner id: instance or type. Throws InputError listing valid ids.
void selectPlanner(Scenario& scenario, const std::string& id);

}  // namespace swarmform::sim
