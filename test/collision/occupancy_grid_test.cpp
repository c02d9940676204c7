// Rasterisation: exact square-vs-obstacle tests, sizes, cellOf.
#include "collision/occupancy_grid.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "collision/builder_util.h"
#include "collision/world.h"

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

Obstacle circle(Vec2 c, double r) {
  Obstacle o;
  o.circles.push_back({c, r});
  return o;
}
Obstacle box(double x0, double y0, double x1, double y1) {
  Obstacle o;
  o.convex_pieces.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}});
  return o;
}

// The occupancy reader decodes with the occupancy gray rule (mean of RGB), as the core decoder does.
TEST(Grid, OccupancyReaderDecodesLikeTheCoreDecoder) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swarmform_occupancy_reader_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "a.pgm").string();
  std::ofstream(file, std::ios::binary) << "P2 2 1 10 5 10\n";
  EXPECT_EQ(build::readGrayImage(file).pixels, (std::vector<std::uint8_t>{128, 255}));
  std::filesystem::remove_all(dir);
}

TEST(Grid, CellOfAndCentre) {
  OccupancyGrid g;
  g.width = 10;
  g.height = 5;
  g.resolution = 0.5;
  g.origin = {-1, 2};
  EXPECT_EQ(g.cellOf({-1, 2}), (GridCell{0, 0}));
  EXPECT_EQ(g.cellOf({-0.51, 2.49}), (GridCell{0, 0}));
  EXPECT_EQ(g.cellOf({-0.5, 2.5}), (GridCell{1, 1}));
  EXPECT_EQ(g.cellOf({-1.01, 1.99}), (GridCell{-1, -1}));
  EXPECT_EQ(g.cellCenter({2, 1}), (Vec2{0.25, 2.75}));
  EXPECT_TRUE(g.isBlocked(-1, 0));
  const GridCell nan = g.cellOf({NAN, 1});
  EXPECT_FALSE(g.inBounds(nan.x, nan.y));
  const GridCell far = g.cellOf({1e300, -1e300});
  EXPECT_FALSE(g.inBounds(far.x, far.y));
}

TEST(Grid, SizeIsCeil) {
  ObstacleWorld w;
  const OccupancyGrid g = rasterize(w, {0, 0, 10.2, 5}, 1.0, 0.0);
  EXPECT_EQ(g.width, 11);
  EXPECT_EQ(g.height, 5);
  const OccupancyGrid h = rasterize(w, {0, 0, 50, 50}, 0.5, 0.0);
  EXPECT_EQ(h.width, 100);
  for (auto b : h.blocked) EXPECT_EQ(b, 0);
}

TEST(Grid, RejectsBadArguments) {
  ObstacleWorld w;
  EXPECT_THROW(rasterize(w, {0, 0, 1, 1}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rasterize(w, {0, 0, 1, 1}, 0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(rasterize(w, {0, 0, 0, 1}, 0.1, 0.0), std::invalid_argument);
}

TEST(Grid, AlignedBoxNoInflationBlocksExactlyItsCells) {
  ObstacleWorld w;
  w.add(box(2, 2, 4, 3));  // cells x 2..3, y 2 exactly; neighbours only touch
  const OccupancyGrid g = rasterize(w, {0, 0, 6, 6}, 1.0, 0.0);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_EQ(g.isBlocked(x, y), (y == 2 && (x == 2 || x == 3))) << x << "," << y;
}

TEST(Grid, InflationUsesTheSquareNotTheCentre) {
  ObstacleWorld w;
  w.add(circle({0, 0}, 0));  // a point at the origin
  // Cell (1,1) covers [1,2]^2: its nearest point (1,1) is sqrt(2) from the point, its centre 2.12.
  const OccupancyGrid a = rasterize(w, {-3, -3, 3, 3}, 1.0, 1.42);
  EXPECT_TRUE(a.isBlocked(4, 4));  // cell [1,2]^2
  const OccupancyGrid b = rasterize(w, {-3, -3, 3, 3}, 1.0, 1.41);
  EXPECT_FALSE(b.isBlocked(4, 4));
  EXPECT_TRUE(b.isBlocked(4, 3));  // [1,2]x[0,1]: 1.0 away
  // A point on a grid line blocks both cells that share it at zero inflation.
  const OccupancyGrid c = rasterize(w, {-3, -3, 3, 3}, 1.0, 0.0);
  int n = 0;
  for (auto v : c.blocked) n += v;
  EXPECT_EQ(n, 4);
}

TEST(Grid, FreeCellsKeepTheInflationClearance) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 20), r(0, 1.5);
  ObstacleWorld w;
  for (int i = 0; i < 15; ++i) w.add(circle({u(rng), u(rng)}, r(rng)));
  for (int i = 0; i < 5; ++i) {
    const double x = u(rng), y = u(rng);
    w.add(box(x, y, x + r(rng) + 0.1, y + r(rng) + 0.1));
  }
  const double infl = 0.7, res = 0.5;
  const OccupancyGrid g = rasterize(w, {0, 0, 20, 20}, res, infl);
  std::uniform_real_distribution<double> f(0, 1);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      // Sample the square: a free cell has every sample >= infl away; a blocked one has its exact
      // nearest square point closer, checked loosely by dense sampling.
      double best = 1e9;
      for (int k = 0; k <= 10; ++k)
        for (int l = 0; l <= 10; ++l) {
          const Vec2 p{g.origin.x + (x + k / 10.0) * res, g.origin.y + (y + l / 10.0) * res};
          best = std::min(best, w.nearest(p).distance);
        }
      if (!g.isBlocked(x, y)) {
        ASSERT_GE(best, infl) << x << "," << y;
      } else {
        ASSERT_LT(best, infl + 0.05 * res * 1.5) << x << "," << y;
      }
    }
}

}  // namespace
}  // namespace swarmform::collision
