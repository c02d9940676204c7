#include "sim/warnings.h"

#include <cstdio>

#include "formation/shape_layers.h"

namespace swarmform::sim {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

std::vector<std::string> scenarioWarnings(const Scenario& s) {
  std::vector<std::string> out;
  const double step = s.agents.v_max * s.dt;
  if (step > s.agents.r_avoid / 2.0) {
    out.push_back("v_max * dt = " + num(step) + " m exceeds r_avoid / 2 = " + num(s.agents.r_avoid / 2.0) +
                  " m: an agent can cross half its avoidance radius in one step, so avoidance may react too late "
                  "(lower dt)");
  }
  const std::size_t black = s.shape.raster.blackCount();
  if (black > 0 && s.n > 0) {
    const double l = formation::cellSideEq3(s.agents.r_avoid, s.n, black);
    const double w = s.shape.raster.width * l, h = s.shape.raster.height * l;
    if (w > s.bounds.width() || h > s.bounds.height()) {
      out.push_back("the formation (" + num(w) + " x " + num(h) + " m for " + std::to_string(s.n) +
                    " agents, eq. 3) is larger than the map (" + num(s.bounds.width()) + " x " +
                    num(s.bounds.height()) + " m): part of the shape cannot be reached");
    }
  }
  return out;
}

std::vector<std::string> runWarnings(const Scenario& s, const RunResult& result) {
  std::vector<std::string> out;
  if (result.summary.initial_overlaps > 0) {
    out.push_back(std::to_string(result.summary.initial_overlaps) +
                  " contacts at t = 0: the placement lets bodies overlap (2 body_radius = " +
                  num(2.0 * s.agents.body_radius) + " m); the avoidance separates them (summary.initial_overlaps)");
  }
  return out;
}

}  // namespace swarmform::sim
