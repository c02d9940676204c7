// The negotiation's message channel (docs/uncertainty.md).
#include "formation/channel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "formation/negotiation.h"

namespace swarmform::formation {

std::size_t Inbox::maxDegree() const {
  std::size_t d = 0;
  for (std::size_t i = 0; i + 1 < offset.size(); ++i) d = std::max<std::size_t>(d, offset[i + 1] - offset[i]);
  return d;
}

MessageChannel::MessageChannel(std::size_t agents, int delay, int period) : n_(agents), delay_(delay), period_(period) {
  if (delay < 0) throw std::invalid_argument("MessageChannel: delay must be >= 0 steps");
  if (period < 1) throw std::invalid_argument("MessageChannel: period must be >= 1 step");
  slots_.resize(static_cast<std::size_t>(delay) + 1);
  empty_.offset.assign(n_ + 1, 0);
}

const Inbox& MessageChannel::exchange(std::size_t k, const Neighbours& graph, std::span<const Vec2> x,
                                      std::span<const Vec2> y, std::span<const double> heading,
                                      const std::function<bool(std::size_t, std::size_t)>& delivered) {
  if (graph.agents() != n_ || x.size() != n_ || y.size() != n_ || (!heading.empty() && heading.size() != n_))
    throw std::invalid_argument("MessageChannel::exchange: sizes differ from the agent count " + std::to_string(n_));
  const std::size_t slots = slots_.size();
  Inbox& out = slots_[k % slots];
  out.offset.assign(1, 0);
  out.messages.clear();
  const bool sends = k % static_cast<std::size_t>(period_) == 0;
  for (std::size_t i = 0; i < n_; ++i) {
    if (sends) {
      for (std::uint32_t j : graph.of(i)) {
        if (!delivered(i, j)) continue;
        out.messages.push_back({j, x[j], y[j], heading.empty() ? 0.0 : heading[j]});
      }
    }
    out.offset.push_back(static_cast<std::uint32_t>(out.messages.size()));
  }
  if (k < static_cast<std::size_t>(delay_)) return empty_;
  return slots_[(k - static_cast<std::size_t>(delay_)) % slots];
}

void negotiationStepInbox(std::span<const Vec2> x, std::span<const Vec2> y, const Inbox& inbox, double eps,
                          std::span<const std::uint8_t> informed, Vec2 reference_x, Vec2 reference_y, double gain,
                          std::span<Vec2> out_x, std::span<Vec2> out_y, std::size_t begin, std::size_t end) {
  const std::size_t n = x.size();
  if (y.size() != n || out_x.size() != n || out_y.size() != n || informed.size() != n || inbox.agents() != n)
    throw std::invalid_argument("negotiationStepInbox: sizes differ");
  if (!(gain >= 0.0 && gain <= 1.0)) throw std::invalid_argument("negotiationStepInbox: gain must be in [0, 1]");
  end = std::min(end, n);
  for (std::size_t i = begin; i < end; ++i) {
    Vec2 sx, sy;
    const Vec2 xi = x[i], yi = y[i];
    for (const Message& m : inbox.of(i)) {
      sx += xi - m.x;
      sy += yi - m.y;
    }
    Vec2 ox = xi - eps * sx, oy = yi - eps * sy;
    if (informed[i]) {
      ox += gain * (reference_x - ox);
      oy += gain * (reference_y - oy);
    }
    out_x[i] = ox;
    out_y[i] = oy;
  }
}

void negotiationStepAngleInbox(std::span<const double> x, const Inbox& inbox, double eps,
                               std::span<const std::uint8_t> informed, double reference, double gain,
                               std::span<double> out) {
  const std::size_t n = x.size();
  if (out.size() != n || informed.size() != n || inbox.agents() != n)
    throw std::invalid_argument("negotiationStepAngleInbox: sizes differ");
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (const Message& m : inbox.of(i)) s += wrapAngle(x[i] - m.heading);
    double o = wrapAngle(x[i] - eps * s);
    if (informed[i]) o = wrapAngle(o + gain * wrapAngle(reference - o));
    out[i] = o;
  }
}

}  // namespace swarmform::formation
