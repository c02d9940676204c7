#pragma once
// Exact disc / swept-disc tests against an occupancy grid (MovingAI maps), used by the OMPL adapters
// when a PlanningSpace has a grid instead of an obstacle world. No OMPL here.
//
// Semantics (cells are closed squares; outside the grid counts as blocked):
//  - clearance r > 0: free when every blocked square is at distance >= r from the point / segment
//    (touching at exactly r is allowed, like ObstacleWorld::discFree).
//  - clearance 0: free when the point / segment touches no blocked square at all, not even at an edge
//    or a corner (the "supercover" of the segment is free), so a path never slips between two
//    diagonally blocked cells.
#include "collision/occupancy_grid.h"
#include "core/vec2.h"

namespace swarmform::ompl_planners {

bool gridDiscFree(const collision::OccupancyGrid& grid, core::Vec2 p, double clearance);
bool gridSegmentFree(const collision::OccupancyGrid& grid, core::Vec2 a, core::Vec2 b, double clearance);

// Distance from segment a-b to the closed axis-aligned box [lo, hi] (0 when they touch or overlap).
double segmentBoxDistance(core::Vec2 a, core::Vec2 b, core::Vec2 lo, core::Vec2 hi);

}  // namespace swarmform::ompl_planners
