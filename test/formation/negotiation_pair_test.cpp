// negotiationStepPair (the simulator's fused position + velocity negotiation) must give exactly the
// bits of two negotiationStep calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "formation/negotiation.h"

namespace swarmform::formation {
using namespace swarmform::core;
namespace {

TEST(NegotiationStepPair, SameBitsAsTwoSingleSteps) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t n = 1 + rng() % 60;
    // A random symmetric graph with ascending lists.
    std::vector<std::vector<std::uint32_t>> adj(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (rng() % 4 == 0) {
          adj[i].push_back(static_cast<std::uint32_t>(j));
          adj[j].push_back(static_cast<std::uint32_t>(i));
        }
    Neighbours g;
    g.offset.assign(1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::sort(adj[i].begin(), adj[i].end());
      g.index.insert(g.index.end(), adj[i].begin(), adj[i].end());
      g.offset.push_back(static_cast<std::uint32_t>(g.index.size()));
    }
    std::vector<Vec2> x(n), y(n);
    std::vector<std::uint8_t> informed(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = {u(rng), u(rng)};
      y[i] = {u(rng) / 7.0, u(rng) / 3.0};
      informed[i] = rng() % 3 == 0;
    }
    const double eps = consensusStepSize(g, 0.9);
    const Vec2 rx{u(rng), u(rng)}, ry{0.3, -1.1};
    const double gain = 0.37;
    std::vector<Vec2> ax(n), ay(n), bx(n), by(n);
    negotiationStep(x, g, eps, informed, rx, gain, ax);
    negotiationStep(y, g, eps, informed, ry, gain, ay);
    negotiationStepPair(x, y, g, eps, informed, rx, ry, gain, bx, by);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(bx[i].x, ax[i].x) << trial << " " << i;
      ASSERT_EQ(bx[i].y, ax[i].y) << trial << " " << i;
      ASSERT_EQ(by[i].x, ay[i].x) << trial << " " << i;
      ASSERT_EQ(by[i].y, ay[i].y) << trial << " " << i;
    }
    if (n > 1 && trial == 0) {
      EXPECT_NE(bx[0].x, x[0].x);  // it did move something
    }
  }
  std::vector<Vec2> x(2), y(2), o(2);
  Neighbours g;
  g.offset = {0, 1, 2};
  g.index = {1, 0};
  const std::vector<std::uint8_t> informed(2, 0);
  EXPECT_THROW(negotiationStepPair(x, y, g, 0.1, informed, {}, {}, 0.5, o, x), std::invalid_argument);
  EXPECT_THROW(negotiationStepPair(x, y, g, 0.1, std::vector<std::uint8_t>(3, 0), {}, {}, 0.5, o, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarmform::formation
