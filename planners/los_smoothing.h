#pragma once
// Line-of-sight smoothing of a grid path (the paper's post-processing after A*): greedy shortcutting
// with a segment predicate. Each shortcut replaces a sub-path by a straight segment (triangle
// inequality), so smoothing never lengthens a path, and a segment is kept only when the predicate
// accepts it, so the result is exactly as valid as the predicate.
#include <cstddef>
#include <functional>
#include <vector>

#include "collision/occupancy_grid.h"
#include "core/vec2.h"

namespace swarmform::planners {

using collision::GridCell;
using collision::OccupancyGrid;
using core::Vec2;

// Returns the indices of the kept waypoints (always the first and the last). From each kept
// waypoint i it extends the shortcut to j = i+1, i+2, ... while visible(i, j) holds and keeps the
// last visible one. visible(i, i+1) is assumed (consecutive waypoints of the input are connected);
// if the predicate rejects it anyway, that segment is kept as is.
std::vector<std::size_t> smoothIndices(std::size_t count, const std::function<bool(std::size_t, std::size_t)>& visible);

// Shortcuts a polyline with a segment predicate, e.g. world->segmentFree(a, b, clearance).
std::vector<Vec2> smoothPath(const std::vector<Vec2>& path, const std::function<bool(Vec2, Vec2)>& segment_free);

// Exact line of sight between two cell centres on the grid (integer supercover traversal): false when
// the segment passes through a blocked cell, or, with corner_cutting false, through a lattice corner
// where one of the two cells beside the corner is blocked (the A* corner rule applied to segments).
// With corner_cutting true a segment may pass exactly through the corner between two blocked cells,
// like the diagonal move it generalises.
bool gridLineOfSight(const OccupancyGrid& grid, GridCell a, GridCell b, bool corner_cutting);

// Drops the interior cells where the path goes straight on (same step direction), keeping turns.
std::vector<GridCell> collapseCollinear(const std::vector<GridCell>& cells);

// Greedy LOS shortcutting of a cell path with gridLineOfSight.
std::vector<GridCell> smoothCells(const OccupancyGrid& grid, const std::vector<GridCell>& cells, bool corner_cutting);

// Length of a cell path in cell units (sum of centre-to-centre distances).
double cellPathLength(const std::vector<GridCell>& cells);

// Line of sight between two voxel centres, an exact integer voxel traversal (Amanatides-Woo's order
// of boundary crossings, compared as integers): false when the segment passes through a blocked
// voxel. Where it crosses two or three boundaries at once (along a voxel edge or through a corner)
// it is a supercover: with corner_cutting false every voxel touching that edge or corner must be
// free, the voxel A* box rule applied to segments; with corner_cutting true only the voxels the
// segment enters.
bool voxelLineOfSight(const collision::VoxelGrid& grid, collision::VoxelCell a, collision::VoxelCell b,
                      bool corner_cutting);

// Greedy LOS shortcutting of a voxel path with voxelLineOfSight (collinear runs collapsed first).
// Never longer than the input, never through a blocked voxel.
std::vector<collision::VoxelCell> smoothVoxels(const collision::VoxelGrid& grid,
                                               const std::vector<collision::VoxelCell>& cells, bool corner_cutting);

// gridLineOfSight through the dimension-generic traversal voxelLineOfSight uses (the tests check
// that both agree on every segment).
bool gridLineOfSightGeneric(const OccupancyGrid& grid, GridCell a, GridCell b, bool corner_cutting);

// Length of a voxel path in voxel units.
double voxelPathLength(const std::vector<collision::VoxelCell>& cells);

}  // namespace swarmform::planners
