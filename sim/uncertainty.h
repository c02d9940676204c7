#pragma once
// Real-world uncertainty (docs/uncertainty.md): sensing noise, an imperfect channel for the
// negotiation, actuation errors and failing agents. Every model is off by default, and a scenario with
// every model off runs exactly the perfect simulation (the same bytes). The draws are keyed by
// (model stream, step, agent) through core::KeyedDraws, so they do not depend on the thread count or
// on which other models are on.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmform::sim {

using core::Vec2;

struct SensingSpec {
  double position_noise = 0.0;   // m, std dev per axis of an agent's measurement of its own position
  double neighbour_noise = 0.0;  // m, std dev per axis of each measured neighbour offset
  double obstacle_noise = 0.0;   // m, std dev per axis of the measured obstacle points (one offset per agent-step)
  double detection = 1.0;        // probability that a neighbour within r_sense is detected in a step
  double velocity_noise = 0.0;   // m/s, std dev per axis of each measured neighbour velocity
  double fov_deg = 360.0;        // field of view, centred on the agent's view heading (viewHeading)
  double scan_rate_deg_s = 90.0;  // deg/s the view turns while the agent is (nearly) still
  bool on() const {
    return position_noise > 0.0 || neighbour_noise > 0.0 || obstacle_noise > 0.0 || velocity_noise > 0.0 ||
           detection < 1.0 || fov_deg < 360.0;
  }
};

struct CommSpec {
  double r_comm = -1.0;  // m; < 0: r_sense
  double loss = 0.0;     // probability a packet on one link in one step is lost
  int delay_steps = 0;   // a delivered packet arrives this many steps after it was sent
  int period_steps = 1;  // the agents broadcast every this many steps
  // > 0: an uninformed agent that has received no packet for this many steps stops dead-reckoning:
  // its reference-velocity estimate decays by the informed gain per step (0: never).
  int stale_steps = 0;
  bool explicit_range = false;  // r_comm was given
  bool on() const { return explicit_range || loss > 0.0 || delay_steps > 0 || period_steps > 1 || stale_steps > 0; }
};

struct ActuationSpec {
  double velocity_noise = 0.0;  // m/s, std dev per axis added to the executed velocity each step
  double speed_spread = 0.0;    // per-agent speed limit uniform in v_max * [1 - spread, 1 + spread]
  double response_time = 0.0;   // s, first-order lag tau: v += min(1, dt / tau) (command - v)
  bool on() const { return velocity_noise > 0.0 || speed_spread > 0.0 || response_time > 0.0; }
};

enum class FaultKind : std::uint8_t { kHealthy = 0, kStop = 1, kVanish = 2, kDrift = 3 };
const char* toString(FaultKind k);

struct FaultEvent {
  std::size_t agent = 0;
  double at_s = 0.0;
  FaultKind kind = FaultKind::kStop;
};

struct FaultSpec {
  std::vector<FaultEvent> events;   // explicit failures
  double fraction = 0.0;            // this fraction of the agents (ceil, drawn by the fault stream) fails ...
  double fraction_at_s = 0.0;       // ... at this time
  double rate = 0.0;                // per healthy agent per second (a step fails with probability rate * dt)
  FaultKind kind = FaultKind::kStop;  // kind of the fraction / rate failures
  double drift_speed = 0.5;         // m/s of a drifting agent (a direction drawn per agent)
  bool on() const { return !events.empty() || fraction > 0.0 || rate > 0.0; }
};

struct UncertaintySpec {
  SensingSpec sensing;
  CommSpec comm;
  ActuationSpec actuation;
  FaultSpec faults;
  bool on() const { return sensing.on() || comm.on() || actuation.on() || faults.on(); }
};

// ---- The models as plain functions (unit-tested one by one) ----------------------------------------

// Actuation of one agent in one step. The actuator's own state `lagged` follows the command through
// the first-order response (alpha = min(1, dt / tau), tau = 0: alpha = 1) and is capped at the agent's
// speed limit; the executed velocity is that state plus Gaussian noise (noise_x, noise_y are standard
// normal draws), capped again. Only `lagged` carries over to the next step: the noise is a per-step
// disturbance, not an input the lag integrates.
struct Actuated {
  Vec2 lagged;    // the next step's `previous`
  Vec2 executed;  // the velocity the agent moves with this step
};
Actuated actuate(Vec2 previous, Vec2 command, double dt, double response_time, double velocity_noise, double noise_x,
                 double noise_y, double speed_limit);

// The stale-estimate rule (communication.stale_steps): an uninformed agent silent for at least
// stale_steps steps (stale_steps > 0) decays its reference-velocity estimate: w - gain w.
inline Vec2 staleVelocity(Vec2 w, std::uint32_t silent_steps, int stale_steps, bool informed, double gain) {
  if (stale_steps <= 0 || informed || silent_steps < static_cast<std::uint32_t>(stale_steps)) return w;
  return w - w * gain;
}

// The per-agent speed limits: v_max (1 + spread (2u - 1)), u uniform from the actuation stream.
std::vector<double> speedLimits(std::size_t n, double v_max, double spread, std::uint64_t master_seed);

// Whether a neighbour at `offset` (relative position) lies in the field of view of an agent heading
// `heading` (rad): |angle(offset) - heading| <= fov / 2. fov >= 360 degrees: always.
bool inFieldOfView(Vec2 offset, double heading, double fov_deg);

// Below this speed (m/s) an agent is still: its view sweeps instead of following its motion.
inline constexpr double kScanBelowSpeed = 0.1;

// An agent's view heading after one step: along its velocity when it moves at kScanBelowSpeed or
// more, else the previous view heading turned by scan_rate_deg_s * dt (a still agent searches around
// itself instead of staring one way; the result is wrapped to (-pi, pi]).
double viewHeading(double previous, Vec2 velocity, double dt, double scan_rate_deg_s);

// The failures fixed before the run: the explicit events, then ceil(n * fraction) agents (a shuffle of
// the fault stream; agents already listed in an event are skipped) at fraction_at_s. Sorted by time,
// then agent; one entry per agent (the earliest). Rate failures are drawn during the run.
std::vector<FaultEvent> plannedFaults(const FaultSpec& spec, std::size_t n, std::uint64_t master_seed);

}  // namespace swarmform::sim
