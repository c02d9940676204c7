// Grid sizing and clearance at the rounding edges: a bounds width that is a whole number of cells
// only up to floating point gets that many cells (not one more), a width a hair over gets one more;
// a cell whose square comes just inside the inflation distance of a box is blocked, just outside free.
#include <gtest/gtest.h>

#include "test/common/obstacles.h"
#include "collision/occupancy_grid.h"
#include "collision/world.h"

namespace swarmform::collision {
namespace {

collision::Obstacle box(double x0, double y0, double x1, double y1) { return test::boxObstacle(x0, y0, x1, y1); }

TEST(GridRounding, WholeCellCountsSurviveFloatingPoint) {
  ObstacleWorld w;
  // 2.1 / 0.7 = 3.0000000000000004 and 0.7 / 0.1 = 6.999999999999999 in doubles.
  EXPECT_EQ(rasterize(w, {0, 0, 2.1, 2.1}, 0.7, 0.0).width, 3);
  EXPECT_EQ(rasterize(w, {0, 0, 0.7, 0.7}, 0.1, 0.0).width, 7);
  EXPECT_EQ(rasterize(w, {0, 0, 10.001, 4}, 1.0, 0.0).width, 11);  // a real remainder: one more cell
  EXPECT_EQ(rasterize(w, {0, 0, 10.001, 4}, 1.0, 0.0).height, 4);
  EXPECT_EQ(rasterize(w, {0, 0, 0.3, 0.3}, 1.0, 0.0).width, 1);  // smaller than a cell: one cell
}

TEST(GridRounding, BoxInflationAtTheSquareEdge) {
  ObstacleWorld w;
  w.add(box(2, 2, 3, 3));
  // Cell x = 4 covers [4, 5): its square is exactly 1 m right of the box.
  const OccupancyGrid inside = rasterize(w, {0, 0, 8, 8}, 1.0, 1.01);
  EXPECT_TRUE(inside.isBlocked(4, 2));
  EXPECT_FALSE(inside.isBlocked(5, 2));
  const OccupancyGrid outside = rasterize(w, {0, 0, 8, 8}, 1.0, 0.99);
  EXPECT_FALSE(outside.isBlocked(4, 2));
  EXPECT_TRUE(outside.isBlocked(3, 2));  // touching the box's right face
  // Diagonal neighbour [4,5) x [4,5): its corner (4, 4) is sqrt(2) = 1.414 from the box corner (3, 3).
  EXPECT_TRUE(rasterize(w, {0, 0, 8, 8}, 1.0, 1.42).isBlocked(4, 4));
  EXPECT_FALSE(rasterize(w, {0, 0, 8, 8}, 1.0, 1.41).isBlocked(4, 4));
}

}  // namespace
}  // namespace swarmform::collision
