// Eqs. 10-13 (consensus), the step size, informed agents, the heading version.
#include "formation/negotiation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "formation/neighbours.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

// Path graph 0 - 1 - 2.
sf::Neighbours pathGraph3() {
  sf::Neighbours g;
  g.offset = {0, 1, 3, 4};
  g.index = {1, 0, 2, 1};
  return g;
}

}  // namespace

TEST(Neighbours, DegreeAndMaxDegree) {
  const auto g = pathGraph3();
  EXPECT_EQ(g.agents(), 3u);
  EXPECT_EQ(g.degree(1), 2u);
  EXPECT_EQ(g.maxDegree(), 2u);
  EXPECT_EQ(sf::Neighbours{}.maxDegree(), 0u);
}

TEST(Eq11, ConsensusInputByHand) {
  // x0 = (0,0), x1 = (3,0), x2 = (9,6):
  // u0 = -(x0 - x1) = (3, 0); u1 = -((x1 - x0) + (x1 - x2)) = -((3,0) + (-6,-6)) = (3, 6);
  // u2 = -(x2 - x1) = (-6, -6). Eq. 12: u = -L x with L = [[1,-1,0],[-1,2,-1],[0,-1,1]].
  const std::vector<Vec2> x = {{0, 0}, {3, 0}, {9, 6}};
  std::vector<Vec2> u(3);
  sf::consensusInput(x, pathGraph3(), u);
  EXPECT_EQ(u[0], Vec2(3, 0));
  EXPECT_EQ(u[1], Vec2(3, 6));
  EXPECT_EQ(u[2], Vec2(-6, -6));
}

TEST(Eq10And13, OneStepByHandAndStepSize) {
  const auto g = pathGraph3();
  // d_max = 2: eps = 0.9 / 3 = 0.3 < 1 / d_max = 0.5.
  const double eps = sf::consensusStepSize(g);
  EXPECT_DOUBLE_EQ(eps, 0.3);
  EXPECT_LT(eps, 1.0 / g.maxDegree());
  EXPECT_LT(sf::consensusStepSize(g, 1.0), 0.5);
  EXPECT_THROW(sf::consensusStepSize(g, 0.0), std::invalid_argument);
  // x(k+1) = x + eps u: (0.9, 0), (3.9, 1.8), (9 - 1.8, 6 - 1.8) = (7.2, 4.2); the sum is kept.
  const std::vector<Vec2> x = {{0, 0}, {3, 0}, {9, 6}};
  std::vector<Vec2> out(3);
  sf::consensusStep(x, g, eps, out);
  EXPECT_NEAR(out[0].x, 0.9, 1e-12);
  EXPECT_NEAR(out[0].y, 0.0, 1e-12);
  EXPECT_NEAR(out[1].x, 3.9, 1e-12);
  EXPECT_NEAR(out[1].y, 1.8, 1e-12);
  EXPECT_NEAR(out[2].x, 7.2, 1e-12);
  EXPECT_NEAR(out[2].y, 4.2, 1e-12);
  // Aliasing and size errors are refused.
  EXPECT_THROW(sf::consensusStep(x, g, eps, std::span<Vec2>(out.data(), 2)), std::invalid_argument);
}

TEST(Eq13, ConvergesToTheAverage) {
  // A ring of 6 plus a chord (0-3): connected, undirected; eq. 13 keeps the average (4, 2) and
  // every estimate converges to it.
  sf::Neighbours g;
  std::vector<std::vector<std::uint32_t>> adj = {{1, 5, 3}, {0, 2}, {1, 3}, {0, 2, 4}, {3, 5}, {0, 4}};
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    for (auto j : a) g.index.push_back(j);
    g.offset.push_back(static_cast<std::uint32_t>(g.index.size()));
  }
  std::vector<Vec2> x = {{0, 0}, {6, 0}, {12, 6}, {0, 6}, {3, -3}, {3, 3}};
  Vec2 mean;
  for (auto v : x) mean += v / 6.0;
  const double eps = sf::consensusStepSize(g);
  std::vector<Vec2> y(x.size());
  for (int k = 0; k < 300; ++k) {
    sf::consensusStep(x, g, eps, y);
    x.swap(y);
  }
  for (auto v : x) {
    EXPECT_NEAR(v.x, mean.x, 1e-9);
    EXPECT_NEAR(v.y, mean.y, 1e-9);
  }
  // Scalar version, same law.
  std::vector<double> s = {0, 1, 2, 3, 4, 5}, t(6);
  for (int k = 0; k < 300; ++k) {
    sf::consensusStepScalar(s, g, eps, t);
    s.swap(t);
  }
  for (double v : s) EXPECT_NEAR(v, 2.5, 1e-9);
}

TEST(Negotiation, InformedAgentsPullToTheReference) {
  const auto g = pathGraph3();
  const std::vector<Vec2> x = {{0, 0}, {3, 0}, {9, 6}};
  const std::vector<std::uint8_t> informed = {1, 0, 0};
  std::vector<Vec2> out(3);
  // Consensus first (0.9, 0), then the pull: (0.9, 0) + 0.5 ((10, 0) - (0.9, 0)) = (5.45, 0).
  sf::negotiationStep(x, g, 0.3, informed, {10, 0}, 0.5, out);
  EXPECT_NEAR(out[0].x, 5.45, 1e-12);
  EXPECT_NEAR(out[0].y, 0.0, 1e-12);
  EXPECT_NEAR(out[1].x, 3.9, 1e-12);
  EXPECT_NEAR(out[2].y, 4.2, 1e-12);
  // Iterated, everyone converges to the reference.
  std::vector<Vec2> a = x, b(3);
  for (int k = 0; k < 500; ++k) {
    sf::negotiationStep(a, g, 0.3, informed, {10, -2}, 0.2, b);
    a.swap(b);
  }
  for (auto v : a) {
    EXPECT_NEAR(v.x, 10.0, 1e-6);
    EXPECT_NEAR(v.y, -2.0, 1e-6);
  }
  EXPECT_THROW(sf::negotiationStep(x, g, 0.3, informed, {0, 0}, 1.5, out), std::invalid_argument);
}

TEST(Negotiation, HeadingWrapsTheShortWay) {
  // Two agents at 3.0 and -3.0 rad (0.283 apart across pi): wrap(3 - (-3)) = 6 - 2 pi = -0.28319;
  // eps 0.25 -> 3 + 0.0708 = 3.0708 and -3.0708: they meet at +-pi, not at 0.
  sf::Neighbours g;
  g.offset = {0, 1, 2};
  g.index = {1, 0};
  const std::vector<double> x = {3.0, -3.0};
  std::vector<double> out(2);
  sf::consensusStepAngle(x, g, 0.25, out);
  const double d = 6.0 - 2 * std::numbers::pi;
  EXPECT_NEAR(out[0], 3.0 - 0.25 * d, 1e-12);
  EXPECT_NEAR(out[1], -3.0 + 0.25 * d, 1e-12);
  EXPECT_NEAR(sf::wrapAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(sf::wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
  std::vector<double> a = x, b(2);
  const std::vector<std::uint8_t> informed = {1, 0};
  for (int k = 0; k < 400; ++k) {
    sf::negotiationStepAngle(a, g, 0.25, informed, -3.1, 0.2, b);
    a.swap(b);
  }
  EXPECT_NEAR(a[0], -3.1, 1e-6);
  EXPECT_NEAR(a[1], -3.1, 1e-6);
}

TEST(Negotiation, ChooseInformed) {
  std::vector<std::uint32_t> order(30);
  std::iota(order.rbegin(), order.rend(), 0u);        // 29, 28, ..., 0
  const auto m = sf::chooseInformed(30, 0.2, order);  // ceil(30 * 0.2) = 6: agents 29..24
  EXPECT_EQ(std::accumulate(m.begin(), m.end(), 0), 6);
  EXPECT_EQ(m[29], 1);
  EXPECT_EQ(m[24], 1);
  EXPECT_EQ(m[23], 0);
  const std::vector<std::uint32_t> o7 = {0, 1, 2, 3, 4, 5, 6};
  const auto m7 = sf::chooseInformed(7, 0.2, o7);  // ceil(1.4) = 2
  EXPECT_EQ(std::accumulate(m7.begin(), m7.end(), 0), 2);
  EXPECT_THROW(sf::chooseInformed(3, 0.2, std::vector<std::uint32_t>{0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(sf::chooseInformed(3, 1.2, std::vector<std::uint32_t>{0, 1, 2}), std::invalid_argument);
}
