// libFuzzer target: `--set KEY=VALUE` overrides (sim::loadScenarioFromString with overrides) on a
// small valid scenario, for every key family of the schema (issue 32). Input: up to four lines, one
// override each; a line's first byte picks a key path from kKeys (its value is the rest of the
// line), or, past the list, the whole rest of the line is the --set argument as typed. Only
// core::InputError may escape.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_util.h"
#include "sim/scenario.h"

namespace {

const char* const kKeys[] = {
    "name", "seed", "dt", "duration", "record_every", "start", "goal", "map", "map.bounds",
    "obstacles", "obstacles.0", "obstacles.0.type", "obstacles.0.position", "obstacles.0.name", "obstacles.0.known",
    "obstacles.0.motion", "obstacles.0.motion.velocity", "obstacles.0.motion.waypoints", "obstacles.0.motion.appear",
    "obstacles.1.center", "obstacles.1.radius",
    "swarm", "swarm.n", "swarm.body_radius", "swarm.r_avoid", "swarm.r_sense", "swarm.v_max", "swarm.informed_fraction",
    "swarm.placement", "swarm.placement.type", "swarm.placement.center", "swarm.placement.radius",
    "swarm.placement.spacing", "swarm.placement.size", "swarm.placement.min_distance",
    "shape", "shape.polygon", "shape.polygon.0", "shape.polygon.0.0", "shape.K", "shape.heading", "shape.placement",
    "shape.resolution", "shape.file",
    "controller", "controller.name", "controller.gains", "controller.gains.c1", "controller.paper.c1",
    "controller.shape_assembly",
    "reference", "reference.speed", "reference.lookahead_steps", "reference.informed_gain",
    "reference.consensus_fraction", "reference.heading_estimates",
    "planner", "planner.id", "planner.clearance", "planner.time_budget_s", "planner.instances",
    "planner.instances.g", "planner.instances.g.type", "planner.instances.g.resolution",
    "success", "success.entering", "success.coverage", "success.within_s",
    "sensing", "sensing.position_noise", "sensing.neighbour_noise", "sensing.obstacle_noise",
    "sensing.detection_probability", "sensing.fov_deg",
    "communication", "communication.r_comm", "communication.loss", "communication.delay_steps",
    "communication.period_steps", "communication.stale_steps",
    "actuation", "actuation.velocity_noise", "actuation.speed_spread", "actuation.response_time",
    "faults", "faults.events", "faults.events.0.agent", "faults.fraction", "faults.at", "faults.rate", "faults.kind",
    "faults.drift_speed",
    "replan", "replan.enabled", "replan.navigation_field", "replan.lookahead_m", "replan.check_period_s", "replan.stall_s", "replan.period_s",
    "replan.horizon_s", "replan.min_interval_s", "replan.sense_range",
};
constexpr std::size_t kKeyCount = sizeof(kKeys) / sizeof(kKeys[0]);

const std::string kBase =
    "name: set\nseed: 1\nmap: {bounds: [0, 0, 30, 30]}\nstart: [5, 5]\ngoal: [25, 25]\n"
    "obstacles:\n  - {type: point, position: [15, 12]}\n  - {type: circle, center: [10, 20], radius: 1}\n"
    "swarm: {n: 4, placement: {type: disc, radius: 2}}\ndt: 0.05\nduration: 1\n"
    "shape: {polygon: [[0, 0], [2, 0], [2, 2], [0, 2]]}\n"
    "faults: {events: [{agent: 1, at: 0.5}]}\n"
    "planner: {id: astar, instances: {g: {type: grid_astar, resolution: 1}}}\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 8192) return 0;
  std::vector<std::string> overrides;
  std::string line;
  auto flush = [&] {
    if (line.empty() || overrides.size() == 4) return;
    const auto pick = static_cast<unsigned char>(line[0]) % (kKeyCount + 1);
    overrides.push_back(pick < kKeyCount ? std::string(kKeys[pick]) + "=" + line.substr(1) : line.substr(1));
    line.clear();
  };
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') flush(); else line += static_cast<char>(data[i]);
  }
  flush();
  for (const std::string& o : overrides)
    if (o.find("plugins") != std::string::npos) return 0;  // dlopen: not something to fuzz
  swarmform::fuzz::expectOnlyInputErrors([&] {
    swarmform::sim::loadScenarioFromString(kBase, "set.yaml", swarmform::fuzz::scratchDir().string(), overrides);
  });
  return 0;
}
