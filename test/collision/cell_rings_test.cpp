// The boundary of a union of raster cells (collision/builder_util.h, issue 28): what the figures draw
// as a raster obstacle's outline, so merged rectangles show no seam between them.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "collision/builder_util.h"

namespace swarmform::collision::build {
namespace {

std::vector<std::pair<int, int>> sorted(const CellRing& r) {
  std::vector<std::pair<int, int>> v;
  for (const CellCorner& c : r.corners) v.push_back({c.x, c.y});
  std::sort(v.begin(), v.end());
  return v;
}

// Shoelace area of a ring (twice the area, signed: CCW positive).
long area2(const CellRing& r) {
  long a = 0;
  for (std::size_t i = 0; i < r.corners.size(); ++i) {
    const CellCorner p = r.corners[i], q = r.corners[(i + 1) % r.corners.size()];
    a += static_cast<long>(p.x) * q.y - static_cast<long>(q.x) * p.y;
  }
  return a;
}

TEST(CellRings, AnLIsOneRingOfSixCorners) {
  // Rows top first: "XX.", "XX.", "XXX" (height 3, y = 3 - row). Corners of the L, hand-listed:
  // (0,0) (3,0) (3,1) (2,1) (2,3) (0,3); area 2*3 + 1 = 7 cells.
  const std::vector<std::uint8_t> occ = {1, 1, 0, 1, 1, 0, 1, 1, 1};
  const std::vector<CellRing> rings = cellBoundaryRings(occ, 3, 3);
  ASSERT_EQ(rings.size(), 1u);
  EXPECT_EQ(sorted(rings[0]), (std::vector<std::pair<int, int>>{{0, 0}, {0, 3}, {2, 1}, {2, 3}, {3, 0}, {3, 1}}));
  EXPECT_EQ(area2(rings[0]), 14);  // counter-clockwise around the cells
}

TEST(CellRings, ADonutHasAnOuterRingAndAHole) {
  const std::vector<std::uint8_t> occ = {1, 1, 1, 1, 0, 1, 1, 1, 1};
  const std::vector<CellRing> rings = cellBoundaryRings(occ, 3, 3);
  ASSERT_EQ(rings.size(), 2u);
  long outer = 0, hole = 0;
  for (const CellRing& r : rings) (area2(r) > 0 ? outer : hole) = area2(r);
  EXPECT_EQ(outer, 18);  // 3 x 3, CCW
  EXPECT_EQ(hole, -2);   // the middle cell, clockwise
}

TEST(CellRings, EveryBoundaryEdgeIsOnARingOnce) {
  // Two cells touching at a corner and a lone cell: 4 + 4 + 4 unit edges, 3 squares' perimeters.
  const std::vector<std::uint8_t> occ = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  const std::vector<CellRing> rings = cellBoundaryRings(occ, 4, 3);
  long perimeter = 0, area = 0;
  for (const CellRing& r : rings) {
    for (std::size_t i = 0; i < r.corners.size(); ++i) {
      const CellCorner p = r.corners[i], q = r.corners[(i + 1) % r.corners.size()];
      perimeter += std::abs(q.x - p.x) + std::abs(q.y - p.y);
    }
    area += area2(r);
  }
  EXPECT_EQ(perimeter, 12);
  EXPECT_EQ(area, 6);  // 3 cells
}

}  // namespace
}  // namespace swarmform::collision::build
