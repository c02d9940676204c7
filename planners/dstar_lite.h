#pragma once
// D* Lite (Koenig & Likhachev 2002) on an occupancy grid: an incremental shortest-path search that
// keeps its work between calls. It searches backwards from the goal, so cost-to-goal values survive
// when the start moves (the swarm flies along) and when cells change (a door closes, a wall is
// discovered): only the vertices whose shortest path is affected are searched again.
// Same moves and step costs as GridAStar (GridCostRule: 4/8-connected, Euclidean steps, the corner
// rule), and the path is read off with A*'s own tie rule (GridAStar::searchWithin over the cells of
// shortest paths), so on any map it returns the same cells as A* from scratch. One implementation
// over the dimension: BasicDStarLite<3> (VoxelDStarLite) is the same on a VoxelGrid with voxel A*'s
// rule (6/26 neighbours, a move only where its whole box is free, the octile heuristic).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "planners/grid_astar.h"

namespace swarmform::planners {

template <int D>
class BasicDStarLite {
 public:
  using Grid = GridOf<D>;
  using Cell = CellOf<D>;
  using Result = BasicGridSearchResult<D>;
  explicit BasicDStarLite(GridCostRule rule = D == 2 ? GridCostRule{} : kVoxelCostRule);
  const GridCostRule& rule() const { return rule_; }

  // Starts over on a copy of `grid` towards `goal`; the next search() searches from scratch.
  // Throws std::invalid_argument on an empty or inconsistent grid or a bad rule.
  void reset(const Grid& grid, Cell goal);
  bool initialized() const { return initialized_; }
  Cell goal() const { return goal_; }
  // The map as the search knows it (the reset grid with every change applied).
  const Grid& grid() const { return grid_; }

  // Changes one cell (outside the grid: ignored); returns whether it changed. The next search()
  // repairs only what the change affects.
  bool setBlocked(Cell cell, bool blocked);
  // Applies every difference between `grid` (same size as the stored one) and the stored map;
  // returns the number of cells that changed. Throws std::invalid_argument on a size mismatch.
  std::size_t updateTo(const Grid& grid);

  // Shortest path start -> goal on the current map: GridAStar::search's cells and cost. Statuses as
  // GridAStar::search; a timeout or cancel leaves the search state valid (the next call continues).
  // Requires reset() first (std::logic_error otherwise). `expansions` counts the vertices the D* Lite
  // search expanded in this call (the repair); limits.max_expansions applies to them only.
  Result search(Cell start, const GridSearchLimits& limits = {});
  // Cells the last search() expanded to read its path off (A* over the shortest paths' cells).
  std::size_t lastReadOffExpansions() const { return last_read_off_expansions_; }
  // Read-offs that had to fall back to A* from scratch (the search's costs did not hold); 0 unless
  // something is wrong, which the tests check.
  std::size_t fallbacks() const { return fallbacks_; }

  // Drops all buffers; initialized() becomes false.
  void release();

 private:
  struct Key {
    double k1 = 0.0;
    double k2 = 0.0;
  };
  struct Entry {
    Key key;
    std::uint32_t index = 0;
  };
  static bool less(const Entry& a, const Entry& b);
  Key calculateKey(std::uint32_t s) const;
  using Coords = std::array<int, D>;
  Coords coords(std::uint32_t i) const;
  static Coords coordsOf(Cell c);
  static Cell cellOf(const Coords& c);
  bool inGrid(const Coords& c) const;
  std::uint32_t indexOf(const Coords& c) const;
  double distance(std::uint32_t a, std::uint32_t b) const;  // the heuristic between two cells
  double heuristic(std::uint32_t s) const;  // from the current start
  double edgeCost(std::uint32_t u, std::uint32_t v) const;  // neighbours only; +inf when not a move
  double bestSuccessor(std::uint32_t u) const;              // min over moves of cost + g
  void updateVertex(std::uint32_t u);
  void computeShortestPath(const GridSearchLimits& limits, Result& result);
  // Indexed binary heap.
  void heapInsert(std::uint32_t s, Key k);
  void heapRemove(std::uint32_t s);
  void heapUpdate(std::uint32_t s, Key k);
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);
  void place(std::size_t i, const Entry& e);
  // The neighbours u has moves to under the connectivity (all_around: every cell of its 3^D block).
  template <typename F>
  void forEachNeighbour(std::uint32_t u, F&& f, bool all_around = false) const;

  GridCostRule rule_;
  bool initialized_ = false;
  Grid grid_;
  Cell goal_;
  std::uint32_t goal_index_ = 0;
  std::uint32_t start_index_ = 0;
  bool has_start_ = false;
  double km_ = 0.0;
  std::vector<double> g_;
  std::vector<double> rhs_;
  std::vector<std::uint32_t> pos_;  // heap position + 1, 0 = not in the queue
  std::vector<Entry> heap_;
  BasicGridAStar<D> corridor_;  // the path read-off (its buffers kept between calls)
  std::size_t last_read_off_expansions_ = 0, fallbacks_ = 0;
};

extern template class BasicDStarLite<2>;
extern template class BasicDStarLite<3>;
using DStarLite = BasicDStarLite<2>;
using VoxelDStarLite = BasicDStarLite<3>;

}  // namespace swarmform::planners
