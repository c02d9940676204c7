// The grid search's expansion limit, at the boundary: a limit equal to the expansions a search needs
// still finds the path; one less stops with a timeout after exactly that many expansions.
#include <gtest/gtest.h>

#include "planners/grid_astar.h"

namespace swarmform::planners {
namespace {

using collision::GridCell;
using collision::OccupancyGrid;

OccupancyGrid openGrid(int w, int h) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.blocked.assign(static_cast<std::size_t>(w) * h, 0);
  return g;
}

TEST(ExpansionLimit, ExactlyEnoughSolvesOneLessTimesOut) {
  OccupancyGrid g = openGrid(40, 30);
  for (int y = 0; y < 25; ++y) g.blocked[static_cast<std::size_t>(y) * 40 + 20] = 1;  // a wall with a gap on top
  GridAStar a;
  const GridSearchResult free_run = a.search(g, {2, 2}, {37, 3});
  ASSERT_EQ(free_run.status, GridSearchStatus::kFound);
  const std::size_t needed = free_run.expansions;
  ASSERT_GT(needed, 10u);
  GridSearchLimits limits;
  limits.max_expansions = needed;
  const GridSearchResult enough = a.search(g, {2, 2}, {37, 3}, limits);
  EXPECT_EQ(enough.status, GridSearchStatus::kFound);
  EXPECT_EQ(enough.cells, free_run.cells);
  EXPECT_EQ(enough.expansions, needed);
  limits.max_expansions = needed - 1;
  const GridSearchResult short_run = a.search(g, {2, 2}, {37, 3}, limits);
  EXPECT_EQ(short_run.status, GridSearchStatus::kTimeout);
  EXPECT_EQ(short_run.expansions, needed - 1);
  EXPECT_TRUE(short_run.cells.empty());
  limits.max_expansions = 1;
  const GridSearchResult one = a.search(g, {2, 2}, {37, 3}, limits);
  EXPECT_EQ(one.status, GridSearchStatus::kTimeout);
  EXPECT_EQ(one.expansions, 1u);
}

}  // namespace
}  // namespace swarmform::planners
