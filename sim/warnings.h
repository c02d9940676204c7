#pragma once
// Scenario settings that are valid but likely to give a poor or surprising run: reported as
// "warning: ..." lines on stderr by `swarmform run`, and the run goes on (issue 7, item 4).
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "sim/simulation.h"

namespace swarmform::sim {

// From the scenario alone: a time step too large for the speed (v_max * dt > r_avoid / 2: an agent
// crosses half its avoidance radius in one step, so eq. 17 reacts too late), and a formation (raster
// size times the eq. 3 cell side) wider or taller than the map, or one that fits but, placed at the
// goal, sticks out of the map (black cells outside it).
std::vector<std::string> scenarioWarnings(const Scenario& scenario);

// From a finished run: agents that overlapped at t = 0 (the placement allowed it).
std::vector<std::string> runWarnings(const Scenario& scenario, const RunResult& result);

}  // namespace swarmform::sim
