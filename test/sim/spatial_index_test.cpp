#include "sim/spatial_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/rng.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

TEST(SpatialIndex, EqualsBruteForceOnRandomSwarms) {
  std::mt19937_64 rng(7);
  SpatialIndex index;
  formation::Neighbours nb;
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + uniformIndex(rng, 400);
    const double extent = uniform(rng, 0.5, 60.0);
    const double r = uniform(rng, 0.3, 5.0);
    std::vector<Vec2> p(n);
    for (Vec2& q : p) q = {uniform(rng, -extent, extent), uniform(rng, -extent, extent)};
    if (trial % 5 == 0) p[0] = {1e5, -1e5};    // one far outlier: the grid must grow its cells
    if (trial % 7 == 0 && n > 3) p[2] = p[1];  // coincident agents
    index.build(p, r, nb);
    const formation::Neighbours ref = test::bruteForceNeighbours(p, r);
    ASSERT_EQ(nb.offset, ref.offset) << "trial " << trial;
    ASSERT_EQ(nb.index, ref.index) << "trial " << trial;
    EXPECT_GE(index.cellSize(), r);
  }
}

TEST(SpatialIndex, BoundaryDistanceCountsAndListsAreAscending) {
  std::vector<Vec2> p{{0, 0}, {2.5, 0}, {0, 2.5000001}, {-1, -1}};
  SpatialIndex index;
  formation::Neighbours nb;
  index.build(p, 2.5, nb);
  ASSERT_EQ(nb.agents(), 4u);
  EXPECT_EQ(std::vector<std::uint32_t>(nb.of(0).begin(), nb.of(0).end()), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(nb.degree(2), 0u);  // 2.5000001 from agent 0: just outside
  index.build({}, 2.5, nb);
  EXPECT_EQ(nb.agents(), 0u);
  std::vector<Vec2> bad{{0, 0}, {std::nan(""), 0}};
  EXPECT_THROW(index.build(bad, 1.0, nb), std::invalid_argument);
}

}  // namespace
}  // namespace swarmform::sim
