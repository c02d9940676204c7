#pragma once
// The grid A* core (paper eqs. 19-21), Nav2-smac style: it knows only an occupancy grid and a cost
// rule, nothing of worlds or metres. One implementation over the dimension D: BasicGridAStar<2>
// (GridAStar) searches an OccupancyGrid, BasicGridAStar<3> (VoxelAStar) a VoxelGrid.
// g is the sum of Euclidean step lengths (1, sqrt(2) or, in 3D, sqrt(3) cells). h is, in 2D, the
// Euclidean distance to the goal cell; in 3D the exact 26-neighbour (octile) distance. Both are
// consistent, so a closed cell is never reopened.
// Memory is flat arrays sized to the grid, reused across calls; nothing is allocated per node.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "collision/occupancy_grid.h"

namespace swarmform::planners {

using collision::CellOf;
using collision::GridCell;
using collision::GridOf;
using collision::OccupancyGrid;
using collision::VoxelCell;
using collision::VoxelGrid;

// The cost rule: which moves exist. Step costs are Euclidean in cell units.
// The cost of a diagonal move in cells (sqrt 2, spelt out so that it is the same constant everywhere).
inline constexpr double kDiagonalStepCost = 1.4142135623730951;
// A 3D move along two axes costs kDiagonalStepCost, along all three this (sqrt 3).
inline constexpr double kSpaceDiagonalStepCost = 1.7320508075688772;

struct GridCostRule {
  int connectivity = 8;  // 2D: 4 or 8; 3D: 6 or 26
  // false (MovingAI rule): a diagonal move needs every cell of the box it spans free (in 2D both
  // orthogonal neighbours, in 3D up to 6 more voxels), so the path never squeezes past a blocked
  // corner or edge. true: a diagonal move needs only its target cell free.
  bool corner_cutting = false;
};
// The 3D rule of the MovingAI voxel benchmark: 26 neighbours, no corner cutting.
inline constexpr GridCostRule kVoxelCostRule{26, false};

enum class GridSearchStatus { kFound, kNoPath, kTimeout, kCancelled, kStartBlocked, kGoalBlocked };

struct GridSearchLimits {
  double time_budget_s = 0.0;                 // <= 0: unlimited
  const std::atomic<bool>* cancel = nullptr;  // checked every kCheckInterval expansions
  std::size_t max_expansions = 0;             // 0: unlimited (tests)
};

template <int D>
struct BasicGridSearchResult {
  GridSearchStatus status = GridSearchStatus::kNoPath;
  std::vector<CellOf<D>> cells;  // start ... goal (empty unless kFound)
  double cost = 0.0;             // cell units
  std::size_t expansions = 0;
};
using GridSearchResult = BasicGridSearchResult<2>;
using VoxelSearchResult = BasicGridSearchResult<3>;

__extension__ using GridSearchKey = unsigned __int128;  // packed (f, -g, index) open-list key; see grid_astar.cpp

// The exact shortest-path length in cells between two cells of an obstacle-free 26-connected
// voxel grid: with |d| sorted a >= b >= c, sqrt(3) c + sqrt(2) (b - c) + (a - b).
double octileDistance3(int dx, int dy, int dz);

template <int D>
class BasicGridAStar {
 public:
  static_assert(D == 2 || D == 3, "grid A* is 2D or 3D");
  using Grid = GridOf<D>;
  using Cell = CellOf<D>;
  using Result = BasicGridSearchResult<D>;
  static constexpr std::size_t kCheckInterval = 1024;

  explicit BasicGridAStar(GridCostRule rule = D == 2 ? GridCostRule{} : kVoxelCostRule) : rule_(rule) {}
  const GridCostRule& rule() const { return rule_; }
  void setRule(GridCostRule rule) { rule_ = rule; }

  // Shortest path from start to goal cell. Ties on f go to the larger g (deeper node), then the
  // lower cell index, so the result is fully deterministic. Throws std::invalid_argument on an empty
  // or inconsistent grid.
  Result search(const Grid& grid, Cell start, Cell goal, const GridSearchLimits& limits = {});

  // search() that queues a cell v only while g(v) + cost_to_goal[v] <= bound (to a relative 1e-9, for
  // rounding). Given the exact cost to the goal on every cell of a shortest path (any larger value,
  // or +inf, elsewhere) and the shortest cost as `bound`, it expands only the cells of shortest paths
  // and returns what search() returns: the same open-list order picks among equal-cost paths, and
  // the cells it skips could only have offered longer ways. D* Lite, which knows the cost to the
  // goal, reads its path off this way (so both planners give the same path). One entry per cell.
  Result searchWithin(const Grid& grid, Cell start, Cell goal, const std::vector<double>& cost_to_goal,
                      double bound, const GridSearchLimits& limits = {});

  // Drops the reusable buffers (memory back to the system).
  void release();

  using Key = GridSearchKey;

 private:
  // The search; keep(cell, g) says whether a cell reached with cost g is queued.
  template <class Keep>
  Result run(const Grid& grid, Cell start, Cell goal, const GridSearchLimits& limits, Keep keep);

  GridCostRule rule_;
  // Per cell, structure of arrays: the stamp is read for every neighbour, g only for open ones.
  std::vector<std::uint8_t> stamp_;  // == gen_: open (g_ valid); == gen_ + 1: closed; else unseen
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<Key> heap_;  // open list: binary heap of packed (f, g, index) keys
  std::uint8_t gen_ = 0;
};

extern template class BasicGridAStar<2>;
extern template class BasicGridAStar<3>;
using GridAStar = BasicGridAStar<2>;
using VoxelAStar = BasicGridAStar<3>;

}  // namespace swarmform::planners
