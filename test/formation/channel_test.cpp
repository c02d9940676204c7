// The negotiation's message channel (formation/channel.h, docs/uncertainty.md).
#include "formation/channel.h"

#include <gtest/gtest.h>

#include "formation/negotiation.h"

namespace swarmform::formation {
namespace {

// 0 - 1 - 2 (a path graph).
Neighbours pathGraph() {
  Neighbours g;
  g.offset = {0, 1, 3, 4};
  g.index = {1, 0, 2, 1};
  return g;
}

TEST(MessageChannel, ALostPacketIsNotDelivered) {
  const Neighbours g = pathGraph();
  MessageChannel ch(3, 0, 1);
  const std::vector<Vec2> x{{0, 0}, {1, 0}, {2, 0}}, y(3);
  // The link 2 -> 1 loses its packet; every other link delivers.
  const Inbox& in = ch.exchange(0, g, x, y, {}, [](std::size_t i, std::size_t j) { return !(i == 1 && j == 2); });
  ASSERT_EQ(in.of(1).size(), 1u);
  EXPECT_EQ(in.of(1)[0].from, 0u);
  ASSERT_EQ(in.of(0).size(), 1u);
  EXPECT_EQ(in.of(0)[0].from, 1u);
  ASSERT_EQ(in.of(2).size(), 1u);
  EXPECT_EQ(in.of(2)[0].x, Vec2(1, 0));
}

TEST(MessageChannel, ADelayedPacketArrivesExactlyDStepsLater) {
  const Neighbours g = pathGraph();
  const int d = 3;
  MessageChannel ch(3, d, 1);
  const std::vector<Vec2> y(3);
  auto all = [](std::size_t, std::size_t) { return true; };
  for (std::size_t k = 0; k < 10; ++k) {
    // Agent 0 sends its value k at step k.
    const std::vector<Vec2> x{{static_cast<double>(k), 0}, {0, 0}, {0, 0}};
    const Inbox& in = ch.exchange(k, g, x, y, {}, all);
    if (k < static_cast<std::size_t>(d)) {
      EXPECT_TRUE(in.of(1).empty()) << k;  // nothing has arrived yet
    } else {
      ASSERT_EQ(in.of(1).size(), 2u) << k;
      EXPECT_EQ(in.of(1)[0].x.x, static_cast<double>(k - d)) << k;  // sent at k - d
    }
  }
}

TEST(MessageChannel, PeriodSendsOnlyOnMultiples) {
  const Neighbours g = pathGraph();
  MessageChannel ch(3, 0, 4);
  const std::vector<Vec2> x(3), y(3);
  for (std::size_t k = 0; k < 9; ++k) {
    const Inbox& in = ch.exchange(k, g, x, y, {}, [](std::size_t, std::size_t) { return true; });
    EXPECT_EQ(in.of(1).size(), k % 4 == 0 ? 2u : 0u) << k;
  }
}

TEST(MessageChannel, PerfectChannelEqualsTheGraphNegotiation) {
  const Neighbours g = pathGraph();
  MessageChannel ch(3, 0, 1);
  const std::vector<Vec2> x{{0, 0}, {1, 2}, {5, -1}}, y{{1, 1}, {0, 0}, {-1, 3}};
  const std::vector<std::uint8_t> informed{0, 1, 0};
  const Inbox& in = ch.exchange(0, g, x, y, {}, [](std::size_t, std::size_t) { return true; });
  std::vector<Vec2> ax(3), ay(3), bx(3), by(3);
  negotiationStepPair(x, y, g, 0.3, informed, {9, 9}, {1, 0}, 0.1, ax, ay);
  negotiationStepInbox(x, y, in, 0.3, informed, {9, 9}, {1, 0}, 0.1, bx, by);
  EXPECT_EQ(ax, bx);  // bit-identical: same operations in the same order
  EXPECT_EQ(ay, by);
}

TEST(MessageChannel, NoMessagesMeansNoConsensusTerm) {
  // Agent 1 with an empty inbox keeps its estimate (uninformed); 0.3 * 0 = 0.
  Inbox in;
  in.offset = {0, 0, 0, 0};
  const std::vector<Vec2> x{{0, 0}, {1, 2}, {5, -1}}, y(3);
  std::vector<Vec2> ox(3), oy(3);
  negotiationStepInbox(x, y, in, 0.3, std::vector<std::uint8_t>{0, 0, 1}, {7, -1}, {}, 0.5, ox, oy);
  EXPECT_EQ(ox[1], Vec2(1, 2));
  EXPECT_EQ(ox[2], Vec2(6, -1));  // informed: 5 + 0.5 (7 - 5)
}

TEST(MessageChannel, RejectsBadParameters) {
  EXPECT_THROW(MessageChannel(3, -1, 1), std::invalid_argument);
  EXPECT_THROW(MessageChannel(3, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace swarmform::formation
