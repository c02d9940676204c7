#pragma once
// The message exchange of the negotiation (eqs. 10-13) through an imperfect channel
// (docs/uncertainty.md): every `period` steps each agent broadcasts its estimates to the agents in
// its communication graph; each link loses the packet with a probability (decided by the caller, one
// draw per link per step); a delivered packet arrives exactly `delay` steps after it was sent.
// With no loss, no delay and period 1 the negotiation over the inbox is the perfect exchange of
// negotiationStepPair over the graph (the same operations in the same order).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "formation/neighbours.h"

namespace swarmform::formation {

using core::Vec2;

// One packet: the sender's reference position / velocity estimates and heading estimate at send time.
struct Message {
  std::uint32_t from = 0;
  Vec2 x, y;
  double heading = 0.0;
};

// The packets one step delivers, per receiver (CSR like Neighbours; in the sender order of the graph).
struct Inbox {
  std::vector<std::uint32_t> offset{0};
  std::vector<Message> messages;
  std::size_t agents() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::span<const Message> of(std::size_t i) const {
    if (i + 1 >= offset.size()) return {};
    return {messages.data() + offset[i], messages.data() + offset[i + 1]};
  }
  std::size_t maxDegree() const;
};

class MessageChannel {
 public:
  // delay >= 0 steps, period >= 1 steps (std::invalid_argument otherwise).
  MessageChannel(std::size_t agents, int delay, int period);

  // Step k (call once per step, k = 0, 1, 2, ... in order): when k is a multiple of the period, every
  // receiver i hears from each j in graph.of(i) for which delivered(i, j) is true, with the payload (x[j], y[j], heading[j]); then returns the packets that
  // arrive at step k (those sent at step k - delay; none before `delay` steps have passed). `heading`
  // may be empty (0 sent). The returned inbox stays valid until the next call.
  const Inbox& exchange(std::size_t k, const Neighbours& graph, std::span<const Vec2> x, std::span<const Vec2> y,
                        std::span<const double> heading,
                        const std::function<bool(std::size_t receiver, std::size_t sender)>& delivered);

  int delay() const { return delay_; }
  int period() const { return period_; }

 private:
  std::size_t n_;
  int delay_, period_;
  std::vector<Inbox> slots_;  // delay + 1 slots: slot k % (delay + 1) holds what step k sent
  Inbox empty_;
};

// negotiationStepPair over received packets: out_x[i] = x_i - eps sum_{m in inbox(i)} (x_i - m.x),
// the same for y, then an informed agent's pull toward the reference. Agents [begin, end) only.
void negotiationStepInbox(std::span<const Vec2> x, std::span<const Vec2> y, const Inbox& inbox, double eps,
                          std::span<const std::uint8_t> informed, Vec2 reference_x, Vec2 reference_y, double gain,
                          std::span<Vec2> out_x, std::span<Vec2> out_y, std::size_t begin = 0,
                          std::size_t end = static_cast<std::size_t>(-1));
// negotiationStepAngle over received packets (wrapped differences, short-way pull).
void negotiationStepAngleInbox(std::span<const double> x, const Inbox& inbox, double eps,
                               std::span<const std::uint8_t> informed, double reference, double gain,
                               std::span<double> out);

}  // namespace swarmform::formation
