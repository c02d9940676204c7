#pragma once
// The scenario's `replan:` section (docs/dynamic.md "Replanning"): when the swarm plans again during a
// run, and how far its agents see obstacles that were not on the map. Off by default: a scenario
// without the section plans once, at t = 0, as it always did.
#include <string>

namespace swarmform::sim {

struct ReplanSpec {
  bool enabled = false;           // replan.enabled
  double lookahead_m = 10.0;      // blocked trigger: the path this far past the reference is checked
  double check_period_s = 0.1;    // triggers (and discovery) are checked this often
  double stall_s = 4.0;           // stall trigger: no progress along the path for this long (0: off)
  double stall_progress_m = 0.5;  // ... less than this many metres of progress counts as none
  double stall_lag_m = 3.0;       // ... and only while the swarm is this far behind the reference
  double period_s = 0.0;          // periodic trigger (0: off)
  // Moving obstacles are predicted this far ahead (s) by the blocked trigger (0: only where they are now).
  double horizon_s = 0.0;
  double min_interval_s = 1.0;  // at least this long between two replans
  double sense_range = -1.0;    // m: an agent this close senses an unknown obstacle; < 0: swarm.r_sense
  // Per-agent guidance around the swarm's map (sim/navigation_field.h) while replanning; false leaves
  // only the one shared path (to compare, or to save the field's build on each map change).
  bool navigation_field = true;
  int line = 0;                 // scenario line of `replan` (for messages)
};

}  // namespace swarmform::sim
