// The uniformity formula from nearest squared distances, on a skewed set: a sum (not a mean) of
// squared deviations of d_i = min(sqrt(nearest_i), r_sense) from their mean.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "sim/metrics.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
namespace {

TEST(UniformityFormula, FromNearestSquaredDistances) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> scratch;
  // d = 1, 2, 2.5 (none), 2.5 (9 > r_sense^2 = 6.25): mean 2; deviations -1, 0, 0.5, 0.5.
  EXPECT_DOUBLE_EQ(uniformityFromNearest(std::vector<double>{1, 4, inf, 9}, 2.5, scratch), 1.5);
  // Exactly r_sense^2 is within range: d = 2.5 either way; a single agent has no deviation.
  EXPECT_DOUBLE_EQ(uniformityFromNearest(std::vector<double>{6.25, 1}, 2.5, scratch), 2 * 0.75 * 0.75);
  EXPECT_DOUBLE_EQ(uniformityFromNearest(std::vector<double>{4}, 2.5, scratch), 0.0);
  EXPECT_DOUBLE_EQ(uniformityFromNearest(std::vector<double>{}, 2.5, scratch), 0.0);
}

TEST(UniformityFormula, SafetyMonitorNearestGivesTheSameValue) {
  // Positions along a line: nearest distances 1, 1, 3, 3 (the last pair 3 apart, r_sense 3.5).
  const std::vector<Vec2> p{{0, 0}, {1, 0}, {4, 0}, {7, 0}};
  const formation::Neighbours nb = test::bruteForceNeighbours(p, 3.5);
  SafetyMonitor mon(nullptr, 0.1);
  mon.update(p, nb, 3.5);
  std::vector<double> scratch;
  // mean 2, deviations -1, -1, 1, 1: sum 4.
  EXPECT_DOUBLE_EQ(uniformityFromNearest(mon.nearestSquared(), 3.5, scratch), 4.0);
  EXPECT_DOUBLE_EQ(uniformity(p, nb, 3.5), 4.0);
}

}  // namespace
}  // namespace swarmform::sim
