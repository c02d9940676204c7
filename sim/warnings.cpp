#include "sim/warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "formation/shape_layers.h"

namespace swarmform::sim {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The black cells whose square is not inside the map when the layer sits at the goal with the
// scenario's heading (where it ends in both placement modes), by the cell lookup of
// docs/controllers.md read backwards: cell (col, row) has its centre at
// ((col - (ceil(W/2) - 1)) l, (H - ceil(H/2) - row) l) in the layer frame.
std::string outsideWarning(const Scenario& s, double l) {
  const formation::ShapeRaster& r = s.shape.raster;
  const int c0 = (r.width + 1) / 2 - 1, r0 = r.height - (r.height + 1) / 2;
  const double ch = std::cos(s.shape.heading), sh = std::sin(s.shape.heading);
  std::size_t outside = 0;
  double worst = 0.0;  // how far the farthest corner is outside, m
  for (int row = 0; row < r.height; ++row) {
    for (int col = 0; col < r.width; ++col) {
      if (!r.isBlack(col, row)) continue;
      const double x = (col - c0) * l, y = (r0 - row) * l;
      bool out = false;
      for (const double dx : {-0.5 * l, 0.5 * l}) {
        for (const double dy : {-0.5 * l, 0.5 * l}) {
          const double px = s.goal.x + ch * (x + dx) - sh * (y + dy);
          const double py = s.goal.y + sh * (x + dx) + ch * (y + dy);
          const double beyond = std::max({s.bounds.min_x - px, px - s.bounds.max_x, s.bounds.min_y - py,
                                          py - s.bounds.max_y});
          if (beyond > 1e-9) {
            out = true;
            worst = std::max(worst, beyond);
          }
        }
      }
      outside += out ? 1 : 0;
    }
  }
  if (outside == 0) return {};
  return "the formation placed at the goal (" + num(s.goal.x) + ", " + num(s.goal.y) + ") sticks out of the map by up to " +
         num(worst) + " m: " + std::to_string(outside) + " of " + std::to_string(r.blackCount()) +
         " black cells lie outside it and cannot be reached (move the goal inward)";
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
    } else if (const std::string w = outsideWarning(s, l); !w.empty()) {
      out.push_back(w);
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
