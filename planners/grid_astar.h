#pragma once
// The grid A* core (paper eqs. 19-21), Nav2-smac style: it knows only an OccupancyGrid and a cost
// rule, nothing of worlds or metres. g is the sum of Euclidean step lengths (1 or sqrt(2) cells),
// h the Euclidean distance to the goal cell (consistent, so a closed cell is never reopened).
// Memory is flat arrays sized to the grid, reused across calls; nothing is allocated per node.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "collision/occupancy_grid.h"

namespace swarmform::planners {

using collision::GridCell;
using collision::OccupancyGrid;

// The cost rule: which moves exist. Step costs are Euclidean in cell units.
// The cost of a diagonal move in cells (sqrt 2, spelt out so that it is the same constant everywhere).
inline constexpr double kDiagonalStepCost = 1.4142135623730951;

struct GridCostRule {
  int connectivity = 8;  // 4 or 8
  // false (MovingAI rule): a diagonal move needs both orthogonal neighbours free, so the path never
  // squeezes past a blocked corner. true: a diagonal move needs only its target cell free.
  bool corner_cutting = false;
};

enum class GridSearchStatus { kFound, kNoPath, kTimeout, kCancelled, kStartBlocked, kGoalBlocked };

struct GridSearchLimits {
  double time_budget_s = 0.0;                 // <= 0: unlimited
  const std::atomic<bool>* cancel = nullptr;  // checked every kCheckInterval expansions
  std::size_t max_expansions = 0;             // 0: unlimited (tests)
};

struct GridSearchResult {
  GridSearchStatus status = GridSearchStatus::kNoPath;
  std::vector<GridCell> cells;  // start ... goal (empty unless kFound)
  double cost = 0.0;            // cell units
  std::size_t expansions = 0;
};

class GridAStar {
 public:
  static constexpr std::size_t kCheckInterval = 1024;

  explicit GridAStar(GridCostRule rule = {}) : rule_(rule) {}
  const GridCostRule& rule() const { return rule_; }
  void setRule(GridCostRule rule) { rule_ = rule; }

  // Shortest path from start to goal cell. Ties on f go to the larger g (deeper node), then the
  // lower cell index, so the result is fully deterministic. Throws std::invalid_argument on an empty
  // or inconsistent grid.
  GridSearchResult search(const OccupancyGrid& grid, GridCell start, GridCell goal,
                          const GridSearchLimits& limits = {});

  // search() that queues a cell v only while g(v) + cost_to_goal[v] <= bound (to a relative 1e-9, for
  // rounding). Given the exact cost to the goal on every cell of a shortest path (any larger value,
  // or +inf, elsewhere) and the shortest cost as `bound`, it expands only the cells of shortest paths
  // and returns what search() returns: the same open-list order picks among equal-cost paths, and
  // the cells it skips could only have offered longer ways. D* Lite, which knows the cost to the
  // goal, reads its path off this way (so both planners give the same path). One entry per cell.
  GridSearchResult searchWithin(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                const std::vector<double>& cost_to_goal, double bound,
                                const GridSearchLimits& limits = {});

  // Drops the reusable buffers (memory back to the system).
  void release();

  __extension__ using Key = unsigned __int128;  // packed (f, -g, index) open-list key; see grid_astar.cpp

 private:
  // The search; keep(cell, g) says whether a cell reached with cost g is queued.
  template <class Keep>
  GridSearchResult run(const OccupancyGrid& grid, GridCell start, GridCell goal, const GridSearchLimits& limits,
                       Keep keep);

  GridCostRule rule_;
  // Per cell, structure of arrays: the stamp is read for every neighbour, g only for open ones.
  std::vector<std::uint8_t> stamp_;  // == gen_: open (g_ valid); == gen_ + 1: closed; else unseen
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_;
  std::vector<Key> heap_;  // open list: binary heap of packed (f, g, index) keys
  std::uint8_t gen_ = 0;
};

}  // namespace swarmform::planners
