// The fast paths of the step (issue 6) against slow, obviously correct references: the sort-free
// neighbour index against an O(N^2) scan, the incremental coverage against a recount from scratch,
// the fused uniformity (from the safety monitor's nearest distances) against uniformity(), and the
// thread pool (1, 2, 3 threads) against itself.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "collision/world.h"
#include "formation/shape_layers.h"
#include "sim/metrics.h"
#include "core/rng.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/spatial_index.h"
#include "sim_fixtures.h"

namespace swarmform::sim {
using namespace swarmform::core;
namespace {

void expectSameAsBruteForce(SpatialIndex& index, const std::vector<Vec2>& p, double r, const std::string& what) {
  formation::Neighbours nb;
  nb.index.assign(7, 99);  // stale content must not leak into the result
  index.build(p, r, nb);
  const formation::Neighbours ref = test::bruteForceNeighbours(p, r);
  ASSERT_EQ(nb.offset, ref.offset) << what;
  ASSERT_EQ(nb.index, ref.index) << what;
}

TEST(SpatialIndexFast, CoincidentAgentsAllSeeEachOther) {
  SpatialIndex index;
  std::vector<Vec2> p(40, Vec2{3.0, -2.0});  // 40 agents on one point
  p.push_back({3.0, 0.5});                   // exactly r = 2.5 above them
  p.push_back({3.0, 0.5000001});             // just beyond
  expectSameAsBruteForce(index, p, 2.5, "coincident");
  formation::Neighbours nb;
  index.build(p, 2.5, nb);
  EXPECT_EQ(nb.degree(0), 40u);   // 39 others on the point + the one at exactly r
  EXPECT_EQ(nb.degree(40), 41u);  // all 40 below it and the one 1e-7 above
  EXPECT_EQ(nb.degree(41), 1u);   // only its neighbour 1e-7 below (2.5000001 from the others)
}

TEST(SpatialIndexFast, LatticeAtExactlyTheRadius) {
  // Integer lattices: every horizontal / vertical neighbour is exactly r away (r = 1, 2.5 and 0.75
  // are exact binary fractions), diagonals sqrt(2) r away.
  SpatialIndex index;
  for (double r : {1.0, 2.5, 0.75}) {
    std::vector<Vec2> p;
    for (int y = -7; y <= 8; ++y)
      for (int x = -9; x <= 6; ++x) p.push_back({x * r, y * r});
    expectSameAsBruteForce(index, p, r, "lattice r = " + std::to_string(r));
    formation::Neighbours nb;
    index.build(p, r, nb);
    EXPECT_EQ(nb.degree(16 * 5 + 5), 4u);  // an interior point: its 4 axis neighbours
    expectSameAsBruteForce(index, p, r * std::sqrt(2.0), "lattice, diagonal radius");
    // Shifted by an offset whose subtraction rounds: distances may round to r either way.
    for (Vec2& q : p) q += Vec2{1e3 / 3.0, -1e4 / 7.0};
    expectSameAsBruteForce(index, p, r, "shifted lattice");
  }
}

TEST(SpatialIndexFast, RoundingOfTheCellIndexCannotSplitAPairAtTheRadius) {
  // With cells of side exactly r = 5 and the swarm's minimum at 0, x = 9.999999999999998 falls in
  // cell floor(x * fl(1/5)) = 1 but x + 5 = 14.999999999999998 in cell 3 (fl(1/5) > 1/5): a pair
  // exactly r apart two cells apart, which a 3 x 3 scan would miss (the agent at 40 keeps the grid
  // wide enough that no clamping to the last column hides it).
  SpatialIndex index;
  const std::vector<Vec2> p{{0.0, 0.0}, {9.999999999999998, 0.0}, {14.999999999999998, 0.0}, {40.0, 0.0}};
  ASSERT_LE((p[2] - p[1]).squaredNorm(), 25.0);
  formation::Neighbours nb;
  index.build(p, 5.0, nb);
  EXPECT_EQ(std::vector<std::uint32_t>(nb.of(1).begin(), nb.of(1).end()), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(std::vector<std::uint32_t>(nb.of(2).begin(), nb.of(2).end()), (std::vector<std::uint32_t>{1}));
  expectSameAsBruteForce(index, p, 5.0, "cell rounding");
}

TEST(SpatialIndexFast, PairsAtTheRadiusAtRandomOffsets) {
  // Two or three points exactly r (as computed) apart along an axis, at random places relative to
  // the grid's origin (the minimum of the swarm): rounding in the cell computation must not lose them.
  std::mt19937_64 rng(11);
  SpatialIndex index;
  for (int trial = 0; trial < 3000; ++trial) {
    const double r = uniform(rng, 0.1, 3.0);
    const Vec2 a{uniform(rng, -50.0, 50.0), uniform(rng, -50.0, 50.0)};
    std::vector<Vec2> p{a, a + Vec2{r, 0.0}, a + Vec2{0.0, -r}, {a.x - uniform(rng, 0.0, 3 * r), a.y}};
    expectSameAsBruteForce(index, p, r, "trial " + std::to_string(trial));
  }
}

TEST(SpatialIndexFast, LargeSpreadClustersAndReuse) {
  std::mt19937_64 rng(5);
  SpatialIndex index;  // one index across very different sizes: buffers are reused
  for (int trial = 0; trial < 12; ++trial) {
    const std::size_t n = trial % 3 == 0 ? 2000 : 1 + uniformIndex(rng, 300);
    const double r = uniform(rng, 0.2, 3.0);
    std::vector<Vec2> p(n);
    const int kind = trial % 4;
    for (std::size_t i = 0; i < n; ++i) {
      if (kind == 0) {  // dense clusters (many agents per cell)
        const double cx = static_cast<double>(i % 3) * 40.0;
        p[i] = {cx + uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0)};
      } else if (kind == 1) {  // spread over 10^6 m: the cells must grow
        p[i] = {uniform(rng, -1e6, 1e6), uniform(rng, -1e6, 1e6)};
        if (i % 2 && i > 0) p[i] = p[i - 1] + Vec2{uniform(rng, -r, r), uniform(rng, -r, r)};
      } else if (kind == 2) {  // a thin line (one row of cells)
        p[i] = {uniform(rng, 0.0, 1e4), 1.0};
      } else {  // uniform
        p[i] = {uniform(rng, -30.0, 30.0), uniform(rng, -30.0, 30.0)};
      }
    }
    expectSameAsBruteForce(index, p, r, "trial " + std::to_string(trial) + " kind " + std::to_string(kind));
    EXPECT_GE(index.cellSize(), r);
  }
  // Degenerate inputs.
  expectSameAsBruteForce(index, {{1.0, 1.0}}, 2.0, "one agent");
  formation::Neighbours nb;
  index.build(std::vector<Vec2>{{0, 0}, {1, 0}}, 0.0, nb);
  EXPECT_EQ(nb.offset, (std::vector<std::uint32_t>{0, 0, 0}));
  EXPECT_TRUE(nb.index.empty());
  // Positions so far apart that their difference overflows: still exact (nobody is a neighbour).
  expectSameAsBruteForce(index, {{-1.7e308, 0.0}, {1.7e308, 0.0}, {1.7e308, 1.0}}, 2.0, "overflowing extent");
  std::vector<Vec2> bad{{0, 0}, {0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(index.build(bad, 1.0, nb), std::invalid_argument);
  EXPECT_EQ(nb.agents(), 2u);
  EXPECT_TRUE(nb.index.empty());
}

// Coverage recounted from its definition: the black cells within +-half of an inside agent's cell.
double coverageByDefinition(const formation::ShapeLayers& layers, int half, const formation::Pose& pose,
                            const std::vector<Vec2>& p) {
  std::set<std::pair<int, int>> marked;
  for (const Vec2& q : p) {
    const formation::CellIndex c = layers.cellOf(pose, q);
    if (!c.inside) continue;
    for (int r = c.row - half; r <= c.row + half; ++r)
      for (int col = c.col - half; col <= c.col + half; ++col)
        if (layers.isBlack(col, r)) marked.insert({col, r});
  }
  return static_cast<double>(marked.size()) / static_cast<double>(layers.blackCount());
}

TEST(ShapeScorerIncremental, EqualsARecountAlongRandomMotion) {
  // 12 x 10 raster with an L-shaped black region, K = 3; agents random-walk in and out of it while
  // the pose sometimes jumps and turns.
  formation::ShapeRaster raster = test::blockRaster(12, 10, 1, 1, 11, 4);
  for (int y = 4; y < 9; ++y)
    for (int x = 1; x < 4; ++x) raster.black[static_cast<std::size_t>(y) * 12 + x] = 1;
  const formation::ShapeLayers layers = formation::ShapeLayers::withCellSide(raster, 3, 0.5);
  const double r_avoid = 1.1;  // half-width 2: 5 x 5 squares
  ShapeScorer scorer(layers, r_avoid);
  ASSERT_EQ(scorer.markHalfWidth(), 2);
  std::mt19937_64 rng(3);
  formation::Pose pose{{1.0, 2.0}, 0.0};
  std::vector<Vec2> p(25);
  for (Vec2& q : p) q = pose.center + Vec2{uniform(rng, -5.0, 5.0), uniform(rng, -5.0, 5.0)};
  int checked_partial = 0;
  for (int step = 0; step < 400; ++step) {
    for (Vec2& q : p) q += Vec2{uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3)};
    if (step % 50 == 49) p[step % p.size()] = {1e12, -1e12};  // far away (outside), then back
    if (step % 50 == 0) p[(step + 7) % p.size()] = pose.center;
    if (step % 97 == 0) pose = {pose.center + Vec2{0.7, -0.2}, pose.heading + 0.4};
    const double want = coverageByDefinition(layers, 2, pose, p);
    double cov = 0.0, ent = 0.0;
    if (step % 2) {
      scorer.score(pose, p, cov, ent);
      EXPECT_EQ(ent, scorer.entering(pose, p)) << step;
    } else {
      cov = scorer.coverage(pose, p);
    }
    ASSERT_EQ(cov, want) << "step " << step;
    ShapeScorer fresh(layers, r_avoid);
    ASSERT_EQ(fresh.coverage(pose, p), cov) << step;
    checked_partial += cov > 0.0 && cov < 1.0;
  }
  EXPECT_GT(checked_partial, 100);  // the walk really exercised partial coverage
  // A swarm of another size resets the counts.
  const std::vector<Vec2> one{pose.center};
  EXPECT_EQ(scorer.coverage(pose, one), coverageByDefinition(layers, 2, pose, one));
  EXPECT_EQ(scorer.coverage(pose, {}), 0.0);
}

TEST(FusedUniformity, EqualsUniformityOverTheSymmetricGraph) {
  std::mt19937_64 rng(9);
  SpatialIndex index;
  formation::Neighbours nb;
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + uniformIndex(rng, 200);
    std::vector<Vec2> p(n);
    for (Vec2& q : p) q = {uniform(rng, -15.0, 15.0), uniform(rng, -15.0, 15.0)};
    if (n > 4) p[3] = p[2];  // a zero distance
    const double r_sense = uniform(rng, 0.5, 3.0);
    index.build(p, r_sense, nb);
    SafetyMonitor monitor(nullptr, 0.1);
    monitor.update(p, nb, r_sense);
    std::vector<double> scratch;
    ASSERT_EQ(uniformityFromNearest(monitor.nearestSquared(), r_sense, scratch), uniformity(p, nb, r_sense)) << trial;
    double min_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) min_d = std::min(min_d, distance(p[i], p[j]));
    EXPECT_EQ(monitor.lastMinSeparation(), std::min(min_d, r_sense)) << trial;
  }
}

TEST(ThreadPool, OneTwoAndThreeThreadsGiveTheSameBits) {
  // 300 agents: above the inline threshold, so 2 and 3 threads really split the work (uneven chunks).
  const Scenario s = loadScenario(std::string(SWARMFORM_SOURCE_DIR) + "/data/scenarios/scale_300.yaml");
  RunOptions opt;
  opt.record_trajectories = false;
  Scenario shortened = s;
  shortened.duration = 0.3;
  std::vector<std::vector<Vec2>> finals;
  for (int threads : {1, 2, 3}) {
    opt.threads = threads;
    const RunResult r = runScenario(shortened, opt);
    ASSERT_EQ(r.final_positions.size(), 300u);
    finals.push_back(r.final_positions);
  }
  for (std::size_t k = 1; k < finals.size(); ++k) {
    for (std::size_t i = 0; i < finals[0].size(); ++i) {
      ASSERT_EQ(finals[k][i].x, finals[0][i].x) << "threads " << k + 1 << " agent " << i;
      ASSERT_EQ(finals[k][i].y, finals[0][i].y) << "threads " << k + 1 << " agent " << i;
    }
  }
}

}  // namespace
}  // namespace swarmform::sim
