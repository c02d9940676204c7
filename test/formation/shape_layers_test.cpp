// Eq. 1 (gray iteration) and its distance-transform form, eq. 3, padding, the cell lookup of docs/controllers.md.
#include "formation/shape_layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.h"

namespace sf = swarmform::formation;
using swarmform::core::Vec2;

namespace {

sf::ShapeRaster raster(int w, int h, std::vector<std::uint8_t> black) {
  sf::ShapeRaster r;
  r.width = w;
  r.height = h;
  r.black = std::move(black);
  return r;
}

}  // namespace

TEST(Eq1, RowByHandK3) {
  // 7 x 1, black at column 0, K = 3 -> K-1 = 2 sweeps of +1/3:
  // sweep 1: col 1 = 0 + 1/3, others clip(1 + 1/3) = 1; sweep 2: col 2 = 1/3 + 1/3 = 2/3.
  // Column 3 would need a third sweep: it stays at 1 (= clip(3/3)).
  const auto d = sf::grayIterationEq1(raster(7, 1, {1, 0, 0, 0, 0, 0, 0}), 3);
  const std::vector<float> want = {0.0f, 1.0f / 3, 2.0f / 3, 1, 1, 1, 1};
  ASSERT_EQ(d.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(d[i], want[i], 1e-6) << i;
}

TEST(Eq1, SquareRingsByHandK3) {
  // 5 x 5, centre black, K = 3: the 3x3 mask makes chessboard rings: ring 1 (incl. diagonals) 1/3,
  // ring 2 (the border, incl. corners) 2/3.
  std::vector<std::uint8_t> b(25, 0);
  b[12] = 1;
  const auto d = sf::grayIterationEq1(raster(5, 5, b), 3);
  EXPECT_FLOAT_EQ(d[12], 0.0f);
  EXPECT_NEAR(d[6], 1.0 / 3, 1e-6);   // (1,1) diagonal neighbour
  EXPECT_NEAR(d[7], 1.0 / 3, 1e-6);   // (2,1)
  EXPECT_NEAR(d[0], 2.0 / 3, 1e-6);   // corner (0,0)
  EXPECT_NEAR(d[14], 2.0 / 3, 1e-6);  // (4,2)
}

TEST(Eq1, EqualsDistanceTransformOnRandomRasters) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 13), h = 1 + static_cast<int>(rng() % 11);
    const int K = 1 + static_cast<int>(rng() % 8);
    const double density = (rng() % 100) / 400.0;
    sf::ShapeRaster r = raster(w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h, 0));
    for (auto& c : r.black) c = std::uniform_real_distribution<double>(0, 1)(rng) < density;
    r.black[rng() % r.black.size()] = 1;  // at least one black cell
    const sf::ShapeLayers layers = sf::ShapeLayers::withCellSide(r, K, 1.0);
    const auto eq1 = sf::grayIterationEq1(layers.padded(), K);
    ASSERT_EQ(eq1.size(), layers.deltas().size());
    for (int row = 0; row < layers.height(); ++row)
      for (int col = 0; col < layers.width(); ++col)
        ASSERT_NEAR(layers.delta(col, row), eq1[static_cast<std::size_t>(row) * layers.width() + col], 1e-6)
            << "trial " << trial << " K " << K << " cell " << col << "," << row;
  }
}

TEST(Layers, PaddingAndBand) {
  // One black cell, K = 3: padded to 7 x 7 with the black cell at (3, 3); the border ring is at
  // chessboard distance 3 -> delta 1; outside the raster delta = 1.
  const sf::ShapeLayers L = sf::ShapeLayers::withCellSide(raster(1, 1, {1}), 3, 0.5);
  EXPECT_EQ(L.width(), 7);
  EXPECT_EQ(L.height(), 7);
  EXPECT_EQ(L.levels(), 3);
  EXPECT_EQ(L.blackCount(), 1u);
  EXPECT_TRUE(L.isBlack(3, 3));
  EXPECT_FLOAT_EQ(L.delta(3, 3), 0.0f);
  EXPECT_NEAR(L.delta(4, 2), 1.0 / 3, 1e-7);
  EXPECT_NEAR(L.delta(1, 3), 2.0 / 3, 1e-7);
  EXPECT_FLOAT_EQ(L.delta(0, 6), 1.0f);
  EXPECT_FLOAT_EQ(L.delta(-1, 3), 1.0f);
  EXPECT_FLOAT_EQ(L.delta(3, 7), 1.0f);
  // radius = 0.5 l sqrt(8^2 + 8^2) = 0.5 * 0.5 * 11.3137 = 2.828
  EXPECT_NEAR(L.radius(), 0.25 * std::sqrt(128.0), 1e-12);
}

TEST(Layers, NoBlackCellThrows) {
  EXPECT_THROW(sf::ShapeLayers(raster(2, 2, {0, 0, 0, 0}), 3, 10, 1.5), swarmform::core::InputError);
}

TEST(Eq3, CellSideByHand) {
  // r_avoid 1.5, N 30, |Q_T| 100: l = 0.75 sqrt(0.3 pi) = 0.75 * 0.970813 = 0.728110
  EXPECT_NEAR(sf::cellSideEq3(1.5, 30, 100), 0.75 * std::sqrt(0.3 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(sf::cellSideEq3(1.5, 30, 100), 0.7281097, 1e-6);
  // Eq. 2 holds: (pi/4) r^2 N = |Q_T| l^2
  const double l = sf::cellSideEq3(2.0, 37, 250);
  EXPECT_NEAR(std::numbers::pi / 4 * 4.0 * 37, 250 * l * l, 1e-9);
  EXPECT_THROW(sf::cellSideEq3(1.5, 30, 0), std::invalid_argument);
  // The constructor uses eq. 3 with the raster's black count.
  std::vector<std::uint8_t> b(100, 1);
  const sf::ShapeLayers L(raster(10, 10, b), 30, 30, 1.5);
  EXPECT_NEAR(L.cellSide(), 0.7281097, 1e-6);
  EXPECT_EQ(L.width(), 70);
}

TEST(CellLookup, FormulaAndHalfWayRounding) {
  // Raster 3 x 2, K = 1 -> padded W = 5, H = 4; ceil(W/2) = 3, ceil(H/2) = 2, l = 1:
  // col = round(x) + 2, row = 4 - 2 - round(y) = 2 - round(y).
  const sf::ShapeLayers L = sf::ShapeLayers::withCellSide(raster(3, 2, {1, 1, 1, 1, 1, 1}), 1, 1.0);
  const sf::Pose pose{{0, 0}, 0.0};
  auto cell = [&](double x, double y) { return L.cellOf(pose, {x, y}); };
  EXPECT_EQ(cell(0, 0).col, 2);
  EXPECT_EQ(cell(0, 0).row, 2);
  EXPECT_EQ(cell(0.5, 0).col, 3);   // half-way rounds away from zero
  EXPECT_EQ(cell(-0.5, 0).col, 1);  // round(-0.5) = -1
  EXPECT_EQ(cell(0.49, 0).col, 2);
  EXPECT_EQ(cell(-0.49, 0).col, 2);
  EXPECT_EQ(cell(0, 0.5).row, 1);  // up is a smaller row
  EXPECT_EQ(cell(0, -0.5).row, 3);
  EXPECT_EQ(cell(-2, 2).col, 0);
  EXPECT_EQ(cell(-2, 2).row, 0);
  EXPECT_TRUE(cell(-2, 2).inside);
  EXPECT_EQ(cell(2, -1).col, 4);
  EXPECT_EQ(cell(2, -1).row, 3);
  EXPECT_TRUE(cell(2, -1).inside);
  EXPECT_FALSE(cell(2.5, 0).inside);   // col 5
  EXPECT_FALSE(cell(-2.5, 0).inside);  // col -1
  EXPECT_FALSE(cell(0, 2.5).inside);   // row -1
  EXPECT_FALSE(cell(0, -1.5).inside);  // row 4
  EXPECT_FALSE(cell(1e300, 0).inside);
  EXPECT_FALSE(cell(std::nan(""), 0).inside);
  EXPECT_FLOAT_EQ(L.deltaAt(pose, {0, 0}), 0.0f);
  EXPECT_FLOAT_EQ(L.deltaAt(pose, {100, 0}), 1.0f);
}

TEST(CellLookup, HeadingAndCentre) {
  const sf::ShapeLayers L = sf::ShapeLayers::withCellSide(raster(3, 2, {1, 1, 1, 1, 1, 1}), 1, 2.0);
  // Heading pi/2 at c = (10, 20): world p = c + R(pi/2)(2, 0) = (10, 22) has local (2, 0): with l = 2,
  // col = round(1) + 2 = 3, row = 2 - 0 = 2.
  const sf::Pose pose{{10, 20}, std::numbers::pi / 2};
  sf::CellIndex c = L.cellOf(pose, {10, 22});
  EXPECT_EQ(c.col, 3);
  EXPECT_EQ(c.row, 2);
  // local (0, 2) <- world c + R(pi/2)(0, 2) = (8, 20): row = 2 - 1 = 1.
  c = L.cellOf(pose, {8, 20});
  EXPECT_EQ(c.col, 2);
  EXPECT_EQ(c.row, 1);
  // cellCenter inverts cellOf.
  for (int row = 0; row < L.height(); ++row)
    for (int col = 0; col < L.width(); ++col) {
      const Vec2 q = L.cellCenter(pose, col, row);
      const sf::CellIndex back = L.cellOf(pose, q);
      EXPECT_EQ(back.col, col);
      EXPECT_EQ(back.row, row);
    }
  const Vec2 q = L.cellCenter(pose, 3, 2);
  EXPECT_NEAR(q.x, 10.0, 1e-12);
  EXPECT_NEAR(q.y, 22.0, 1e-12);
  // The frame form gives the same answer.
  const sf::LayerFrame f(pose);
  EXPECT_EQ(L.cellOf(f, {8.3, 19.1}).col, L.cellOf(pose, {8.3, 19.1}).col);
  EXPECT_EQ(L.cellOf(f, {8.3, 19.1}).row, L.cellOf(pose, {8.3, 19.1}).row);
}

TEST(CellLookup, PaddingKeepsTheCentreOnTheSameBlackCells) {
  // An asymmetric 4 x 3 pattern (even width, odd height) and a 3 x 4 one: for every point of a
  // fine grid the black/white answer is the same with K = 1 and K = 6.
  for (const auto& r :
       {raster(4, 3, {1, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 0}), raster(3, 4, {0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1})}) {
    const auto a = sf::ShapeLayers::withCellSide(r, 1, 0.7);
    const auto b = sf::ShapeLayers::withCellSide(r, 6, 0.7);
    const sf::Pose pose{{3, -1}, 0.3};
    int black = 0;
    for (double x = -4; x <= 4; x += 0.05)
      for (double y = -4; y <= 4; y += 0.05) {
        const Vec2 p = pose.center + swarmform::core::rotate({x, y}, pose.heading);
        const auto ca = a.cellOf(pose, p), cb = b.cellOf(pose, p);
        EXPECT_EQ(cb.col, ca.col + 5);
        EXPECT_EQ(cb.row, ca.row + 5);
        EXPECT_EQ(a.isBlack(ca.col, ca.row), b.isBlack(cb.col, cb.row));
        black += a.isBlack(ca.col, ca.row);
      }
    EXPECT_GT(black, 100);
  }
}
