#include "collision/box_cover.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace swarmform::collision {
using namespace swarmform::core;
namespace {

bool overlaps(const Bounds& b, double x0, double y0, double x1, double y1) {
  return b.min_x <= x1 && x0 <= b.max_x && b.min_y <= y1 && y0 <= b.max_y;  // closed, as FCL's AABB test
}

TEST(BoxCover, HandCheckedQueries) {
  const BoxCover cover({{0.0, 0.0, 1.0, 1.0}, {9.0, 9.0, 10.0, 10.0}});
  EXPECT_TRUE(cover.mayOverlap(0.5, 0.5, 0.6, 0.6));     // inside the first box
  EXPECT_TRUE(cover.mayOverlap(1.0, 1.0, 2.0, 2.0));     // touches its corner (closed intervals)
  EXPECT_FALSE(cover.mayOverlap(4.0, 4.0, 6.0, 6.0));    // the empty middle
  EXPECT_FALSE(cover.mayOverlap(-5.0, 0.0, -1.0, 1.0));  // left of everything
  EXPECT_FALSE(cover.mayOverlap(11.0, 11.0, 12.0, 12.0));
  EXPECT_TRUE(cover.mayOverlap(-100.0, -100.0, 100.0, 100.0));
  EXPECT_TRUE(cover.mayOverlap(std::nan(""), 0.0, 1.0, 1.0));  // undecidable: a "maybe"
  EXPECT_FALSE(BoxCover(std::vector<Bounds>{}).mayOverlap(0.0, 0.0, 1.0, 1.0));
}

TEST(BoxCover, DegenerateBoxesAndPoints) {
  const BoxCover point({{2.0, 3.0, 2.0, 3.0}});  // a single point: one cell
  EXPECT_TRUE(point.mayOverlap(2.0, 3.0, 2.0, 3.0));
  EXPECT_TRUE(point.mayOverlap(1.0, 2.0, 2.0, 3.0));
  EXPECT_FALSE(point.mayOverlap(2.1, 3.0, 3.0, 4.0));
  const BoxCover line({{0.0, 5.0, 10.0, 5.0}});  // zero height
  EXPECT_TRUE(line.mayOverlap(4.0, 4.0, 4.5, 5.0));
  EXPECT_FALSE(line.mayOverlap(4.0, 5.1, 4.5, 6.0));
}

// Never a "no" where a box overlaps; and most far-away queries are answered "no".
TEST(BoxCover, NeverMissesAnOverlapOnRandomWorlds) {
  std::mt19937_64 rng(7);
  for (int world = 0; world < 40; ++world) {
    std::uniform_real_distribution<double> pos(-50.0, 50.0), size(0.0, world % 4 == 0 ? 20.0 : 2.0);
    std::vector<Bounds> boxes(1 + world * 7);
    for (Bounds& b : boxes) {
      b.min_x = pos(rng), b.min_y = pos(rng);
      b.max_x = b.min_x + size(rng), b.max_y = b.min_y + size(rng);
    }
    const BoxCover cover(boxes, world % 3 == 0 ? 64 : 1u << 16);
    int no = 0, empty = 0;
    for (int q = 0; q < 2000; ++q) {
      const double x0 = pos(rng) * 1.2, y0 = pos(rng) * 1.2, hw = size(rng) * 0.5, hh = size(rng) * 0.5;
      bool any = false;
      for (const Bounds& b : boxes) any = any || overlaps(b, x0, y0, x0 + hw, y0 + hh);
      const bool may = cover.mayOverlap(x0, y0, x0 + hw, y0 + hh);
      if (any) {
        ASSERT_TRUE(may) << "world " << world << " query " << q;
      }
      empty += !any, no += !may;
    }
    if (world > 0 && world % 4 != 0) {
      EXPECT_GT(no, empty / 4) << "world " << world << ": pre-check rarely helps";
    }
  }
}

}  // namespace
}  // namespace swarmform::collision
