// How many agents are informed: ceil(N * fraction), exactly, at the edges (0, 1, whole products that
// floating point rounds up or down) and in between; the chosen ones are the first of the order.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "formation/negotiation.h"

namespace swarmform::formation {
namespace {

std::size_t countInformed(std::size_t n, double fraction) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  const std::vector<std::uint8_t> m = chooseInformed(n, fraction, order);
  return static_cast<std::size_t>(std::accumulate(m.begin(), m.end(), 0));
}

TEST(InformedCount, CeilOfNTimesFraction) {
  EXPECT_EQ(countInformed(10, 0.0), 0u);
  EXPECT_EQ(countInformed(10, 1.0), 10u);
  EXPECT_EQ(countInformed(10, 0.1), 1u);    // 10 * 0.1 = 1 exactly
  EXPECT_EQ(countInformed(10, 0.11), 2u);   // 1.1 -> 2
  EXPECT_EQ(countInformed(5, 0.5), 3u);     // 2.5 -> 3
  EXPECT_EQ(countInformed(3, 0.34), 2u);    // 1.02 -> 2
  EXPECT_EQ(countInformed(100, 0.07), 7u);  // 7.000000000000001 in floating point: still 7
  EXPECT_EQ(countInformed(1, 0.01), 1u);    // any positive fraction informs at least one agent
  EXPECT_EQ(countInformed(0, 0.5), 0u);
}

TEST(InformedCount, TheFirstOfTheOrderAreInformed) {
  const std::vector<std::uint32_t> order = {4, 2, 0, 1, 3};
  const std::vector<std::uint8_t> m = chooseInformed(5, 0.4, order);  // 2 agents: 4 and 2
  EXPECT_EQ(m, (std::vector<std::uint8_t>{0, 0, 1, 0, 1}));
}

}  // namespace
}  // namespace swarmform::formation
