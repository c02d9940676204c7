// The uncertainty models (docs/uncertainty.md).
#include "sim/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/rng.h"
#include "formation/controller.h"

namespace swarmform::sim {

const char* toString(FaultKind k) {
  switch (k) {
    case FaultKind::kHealthy: return "healthy";
    case FaultKind::kStop: return "stop";
    case FaultKind::kVanish: return "vanish";
    case FaultKind::kDrift: return "drift";
  }
  return "healthy";
}

Actuated actuate(Vec2 previous, Vec2 command, double dt, double response_time, double velocity_noise, double noise_x,
                 double noise_y, double speed_limit) {
  const double alpha = response_time > 0.0 ? std::min(1.0, dt / response_time) : 1.0;
  Actuated a;
  a.lagged = formation::saturate(alpha >= 1.0 ? command : previous + (command - previous) * alpha, speed_limit);
  a.executed = formation::saturate(a.lagged + Vec2{noise_x, noise_y} * velocity_noise, speed_limit);
  return a;
}

std::vector<double> speedLimits(std::size_t n, double v_max, double spread, std::uint64_t master_seed) {
  std::vector<double> out(n, v_max);
  if (!(spread > 0.0)) return out;
  const std::uint64_t seed = core::streamSeed(master_seed, core::Stream::kActuation);
  for (std::size_t i = 0; i < n; ++i) {
    core::KeyedDraws d(seed, ~std::uint64_t{0}, i);  // step key ~0: drawn once, before the run
    out[i] = v_max * (1.0 + spread * (2.0 * d.uniform01() - 1.0));
  }
  return out;
}

bool inFieldOfView(Vec2 offset, double heading, double fov_deg) {
  if (fov_deg >= 360.0) return true;
  const double a = std::atan2(offset.y, offset.x) - heading;
  const double wrapped = std::abs(std::remainder(a, 2.0 * std::numbers::pi));
  return wrapped <= 0.5 * fov_deg * std::numbers::pi / 180.0;
}

double viewHeading(double previous, Vec2 velocity, double dt, double scan_rate_deg_s) {
  if (velocity.squaredNorm() >= kScanBelowSpeed * kScanBelowSpeed) return std::atan2(velocity.y, velocity.x);
  return std::remainder(previous + scan_rate_deg_s * std::numbers::pi / 180.0 * dt, 2.0 * std::numbers::pi);
}

std::vector<FaultEvent> plannedFaults(const FaultSpec& spec, std::size_t n, std::uint64_t master_seed) {
  std::vector<FaultEvent> out;
  std::vector<std::uint8_t> listed(n, 0);
  std::vector<FaultEvent> events = spec.events;
  std::stable_sort(events.begin(), events.end(),
                   [](const FaultEvent& a, const FaultEvent& b) { return a.at_s < b.at_s; });
  for (const FaultEvent& e : events) {
    if (e.agent >= n || listed[e.agent]) continue;
    listed[e.agent] = 1;
    out.push_back(e);
  }
  if (spec.fraction > 0.0) {
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    std::mt19937_64 rng(core::streamSeed(master_seed, core::Stream::kFaults));
    core::shuffle(std::span<std::uint32_t>(order), rng);
    const double want = static_cast<double>(n) * spec.fraction;
    std::size_t count = static_cast<std::size_t>(std::ceil(want - 1e-9 * std::max(1.0, want)));
    count = std::min(count, n);
    for (std::size_t k = 0, taken = 0; k < n && taken < count; ++k) {
      const std::uint32_t a = order[k];
      if (listed[a]) continue;
      listed[a] = 1;
      out.push_back({a, spec.fraction_at_s, spec.kind});
      ++taken;
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const FaultEvent& a, const FaultEvent& b) {
    return a.at_s != b.at_s ? a.at_s < b.at_s : a.agent < b.agent;
  });
  return out;
}

}  // namespace swarmform::sim
