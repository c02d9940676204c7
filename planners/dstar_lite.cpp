#include "planners/dstar_lite.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarmform::planners {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool keyLess(double a1, double a2, double b1, double b2) { return a1 < b1 || (a1 == b1 && a2 < b2); }

}  // namespace

template <int D>
BasicDStarLite<D>::BasicDStarLite(GridCostRule rule) : rule_(rule), corridor_(rule) {}

template <int D>
bool BasicDStarLite<D>::less(const Entry& a, const Entry& b) {
  if (a.key.k1 != b.key.k1) return a.key.k1 < b.key.k1;
  if (a.key.k2 != b.key.k2) return a.key.k2 < b.key.k2;
  return a.index < b.index;  // deterministic order among equal keys
}

template <int D>
void BasicDStarLite<D>::release() {
  initialized_ = false;
  has_start_ = false;
  grid_ = Grid{};
  std::vector<double>().swap(g_);
  std::vector<double>().swap(rhs_);
  std::vector<std::uint32_t>().swap(pos_);
  std::vector<Entry>().swap(heap_);
  corridor_.release();
}

template <int D>
void BasicDStarLite<D>::reset(const Grid& grid, Cell goal) {
  std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  if constexpr (D == 2) {
    if (rule_.connectivity != 4 && rule_.connectivity != 8)
      throw std::invalid_argument("D* Lite: connectivity " + std::to_string(rule_.connectivity) +
                                  " (expected 4 or 8)");
    if (grid.width <= 0 || grid.height <= 0)
      throw std::invalid_argument("D* Lite: empty grid " + std::to_string(grid.width) + "x" +
                                  std::to_string(grid.height));
  } else {
    if (rule_.connectivity != 6 && rule_.connectivity != 26)
      throw std::invalid_argument("D* Lite: connectivity " + std::to_string(rule_.connectivity) +
                                  " (expected 6 or 26)");
    if (grid.width <= 0 || grid.height <= 0 || grid.depth <= 0)
      throw std::invalid_argument("D* Lite: empty grid " + std::to_string(grid.width) + "x" +
                                  std::to_string(grid.height) + "x" + std::to_string(grid.depth));
    n *= static_cast<std::size_t>(grid.depth);
  }
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("D* Lite: grid of " + std::to_string(n) + " cells is too large");
  if (grid.blocked.size() != n)
    throw std::invalid_argument("D* Lite: grid has " + std::to_string(grid.blocked.size()) + " cells (expected " +
                                std::to_string(n) + ")");
  bool goal_inside = false;
  if constexpr (D == 2)
    goal_inside = grid.inBounds(goal.x, goal.y);
  else
    goal_inside = grid.inBounds(goal.x, goal.y, goal.z);
  if (!goal_inside) {
    std::string at;
    for (int c : coordsOf(goal)) at += (at.empty() ? "" : ", ") + std::to_string(c);
    throw std::invalid_argument("D* Lite: goal cell (" + at + ") outside the grid");
  }
  grid_ = grid;
  goal_ = goal;
  goal_index_ = indexOf(coordsOf(goal));
  g_.assign(n, kInf);
  rhs_.assign(n, kInf);
  pos_.assign(n, 0);
  heap_.clear();
  rhs_[goal_index_] = 0.0;
  km_ = 0.0;
  has_start_ = false;
  initialized_ = true;
}

template <int D>
typename BasicDStarLite<D>::Coords BasicDStarLite<D>::coords(std::uint32_t i) const {
  const auto w = static_cast<std::uint32_t>(grid_.width);
  if constexpr (D == 2) {
    return {static_cast<int>(i % w), static_cast<int>(i / w)};
  } else {
    const std::uint32_t plane = w * static_cast<std::uint32_t>(grid_.height);
    const std::uint32_t rest = i % plane;
    return {static_cast<int>(rest % w), static_cast<int>(rest / w), static_cast<int>(i / plane)};
  }
}

template <int D>
typename BasicDStarLite<D>::Coords BasicDStarLite<D>::coordsOf(Cell c) {
  if constexpr (D == 2)
    return {c.x, c.y};
  else
    return {c.x, c.y, c.z};
}

template <int D>
typename BasicDStarLite<D>::Cell BasicDStarLite<D>::cellOf(const Coords& c) {
  if constexpr (D == 2)
    return Cell{c[0], c[1]};
  else
    return Cell{c[0], c[1], c[2]};
}

template <int D>
bool BasicDStarLite<D>::inGrid(const Coords& c) const {
  if constexpr (D == 2)
    return grid_.inBounds(c[0], c[1]);
  else
    return grid_.inBounds(c[0], c[1], c[2]);
}

template <int D>
std::uint32_t BasicDStarLite<D>::indexOf(const Coords& c) const {
  std::uint32_t i = static_cast<std::uint32_t>(c[1]) * static_cast<std::uint32_t>(grid_.width) +
                    static_cast<std::uint32_t>(c[0]);
  if constexpr (D == 3)
    i += static_cast<std::uint32_t>(c[2]) * static_cast<std::uint32_t>(grid_.width) *
         static_cast<std::uint32_t>(grid_.height);
  return i;
}

// 2D: Euclidean, as grid A*; 3D: the exact octile distance, as voxel A*. Both consistent.
template <int D>
double BasicDStarLite<D>::distance(std::uint32_t a, std::uint32_t b) const {
  const Coords ca = coords(a), cb = coords(b);
  if constexpr (D == 2) {
    const double dx = static_cast<double>(ca[0]) - static_cast<double>(cb[0]);
    const double dy = static_cast<double>(ca[1]) - static_cast<double>(cb[1]);
    return std::sqrt(dx * dx + dy * dy);
  } else {
    return octileDistance3(ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]);
  }
}

template <int D>
double BasicDStarLite<D>::heuristic(std::uint32_t s) const {
  return distance(s, start_index_);
}

template <int D>
typename BasicDStarLite<D>::Key BasicDStarLite<D>::calculateKey(std::uint32_t s) const {
  const double m = std::min(g_[s], rhs_[s]);
  return Key{m + heuristic(s) + km_, m};
}

// The move u -> v between neighbours under the rule (the graph is undirected: the corner rule
// looks at the same box from either end): every cell of the box the move spans must be free.
template <int D>
double BasicDStarLite<D>::edgeCost(std::uint32_t u, std::uint32_t v) const {
  const std::uint8_t* b = grid_.blocked.data();
  if (b[u] != 0 || b[v] != 0) return kInf;
  const Coords cu = coords(u), cv = coords(v);
  int axes = 0;
  for (int i = 0; i < D; ++i) axes += cu[i] != cv[i] ? 1 : 0;
  if (axes == 1) return 1.0;
  if (rule_.connectivity == 4 || rule_.connectivity == 6) return kInf;
  if (!rule_.corner_cutting) {
    // The box's other corners: each coordinate taken from u or from v.
    for (int mask = 1; mask + 1 < (1 << D); ++mask) {
      Coords c = cu;
      for (int i = 0; i < D; ++i)
        if ((mask >> i) & 1) c[i] = cv[i];
      if (b[indexOf(c)] != 0) return kInf;
    }
  }
  return axes == 2 ? kDiagonalStepCost : kSpaceDiagonalStepCost;
}

template <int D>
template <typename F>
void BasicDStarLite<D>::forEachNeighbour(std::uint32_t u, F&& f, bool all_around) const {
  const Coords c = coords(u);
  const bool straight_only = !all_around && (rule_.connectivity == 4 || rule_.connectivity == 6);
  const int z_reach = D == 3 ? 1 : 0;
  for (int dz = -z_reach; dz <= z_reach; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int moved = (dx != 0) + (dy != 0) + (dz != 0);
        if (moved == 0) continue;
        if (straight_only && moved > 1) continue;
        Coords n = c;
        n[0] += dx;
        n[1] += dy;
        if constexpr (D == 3) n[2] += dz;
        if (!inGrid(n)) continue;
        f(indexOf(n));
      }
}

template <int D>
double BasicDStarLite<D>::bestSuccessor(std::uint32_t u) const {
  double best = kInf;
  forEachNeighbour(u, [&](std::uint32_t v) {
    const double c = edgeCost(u, v);
    if (c < kInf) best = std::min(best, c + g_[v]);
  });
  return best;
}

template <int D>
void BasicDStarLite<D>::updateVertex(std::uint32_t u) {
  if (u != goal_index_) rhs_[u] = bestSuccessor(u);
  if (g_[u] != rhs_[u]) {
    if (pos_[u] != 0) {
      heapUpdate(u, calculateKey(u));
    } else {
      heapInsert(u, calculateKey(u));
    }
  } else if (pos_[u] != 0) {
    heapRemove(u);
  }
}

template <int D>
bool BasicDStarLite<D>::setBlocked(Cell cell, bool blocked) {
  if (!initialized_) throw std::logic_error("D* Lite: setBlocked() before reset()");
  if (!inGrid(coordsOf(cell))) return false;
  const std::uint32_t c = indexOf(coordsOf(cell));
  const std::uint8_t v = blocked ? 1 : 0;
  if (grid_.blocked[c] == v) return false;
  grid_.blocked[c] = v;
  if (!has_start_) return true;  // nothing searched yet
  // Every move whose cost changed has both ends in the cell's 3^D block (a diagonal whose box holds
  // the cell starts and ends next to it), so those vertices get their rhs recomputed.
  updateVertex(c);
  forEachNeighbour(c, [&](std::uint32_t n) { updateVertex(n); }, true);
  return true;
}

template <int D>
std::size_t BasicDStarLite<D>::updateTo(const Grid& grid) {
  if (!initialized_) throw std::logic_error("D* Lite: updateTo() before reset()");
  bool same_depth = true;
  if constexpr (D == 3) same_depth = grid.depth == grid_.depth;
  if (grid.width != grid_.width || grid.height != grid_.height || !same_depth ||
      grid.blocked.size() != grid_.blocked.size())
    throw std::invalid_argument("D* Lite: updated grid is " + std::to_string(grid.width) + "x" +
                                std::to_string(grid.height) + " (expected " + std::to_string(grid_.width) + "x" +
                                std::to_string(grid_.height) + ")");
  std::size_t changed = 0;
  for (std::size_t i = 0; i < grid.blocked.size(); ++i) {
    if ((grid.blocked[i] != 0) == (grid_.blocked[i] != 0)) continue;
    if (setBlocked(cellOf(coords(static_cast<std::uint32_t>(i))), grid.blocked[i] != 0)) ++changed;
  }
  return changed;
}

template <int D>
void BasicDStarLite<D>::computeShortestPath(const GridSearchLimits& limits, Result& result) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t s = start_index_;
  std::size_t expansions = 0;
  while (!heap_.empty()) {
    // Run while the queue's top is at or below the start's key (ties included, with a rounding
    // tolerance, so that every vertex of an optimal path is consistent when the path is read off)
    // or the start itself is inconsistent.
    const Key ks = calculateKey(s);
    const Entry top = heap_.front();
    const double tol = 1e-9 * (1.0 + std::abs(ks.k1));
    const bool at_or_below = top.key.k1 < ks.k1 + tol;
    if (!at_or_below && g_[s] == rhs_[s]) break;

    ++expansions;
    if ((expansions & (BasicGridAStar<D>::kCheckInterval - 1)) == 0) {
      if (limits.cancel != nullptr && limits.cancel->load(std::memory_order_relaxed)) {
        result.status = GridSearchStatus::kCancelled;
        result.expansions = expansions;
        return;
      }
      if (limits.time_budget_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limits.time_budget_s) {
        result.status = GridSearchStatus::kTimeout;
        result.expansions = expansions;
        return;
      }
    }
    if (limits.max_expansions != 0 && expansions > limits.max_expansions) {
      result.status = GridSearchStatus::kTimeout;
      result.expansions = expansions;
      return;
    }

    const std::uint32_t u = top.index;
    const Key knew = calculateKey(u);
    if (keyLess(top.key.k1, top.key.k2, knew.k1, knew.k2)) {
      heapUpdate(u, knew);  // a key from before the start moved: lazily raised
    } else if (g_[u] > rhs_[u]) {
      // Overconsistent: settle it; its neighbours may now reach the goal more cheaply through it.
      g_[u] = rhs_[u];
      heapRemove(u);
      const double gu = g_[u];
      forEachNeighbour(u, [&](std::uint32_t p) {
        if (p == goal_index_) return;
        const double c = edgeCost(p, u);
        if (c < kInf && c + gu < rhs_[p]) {
          rhs_[p] = c + gu;
          if (g_[p] != rhs_[p]) {
            if (pos_[p] != 0) {
              heapUpdate(p, calculateKey(p));
            } else {
              heapInsert(p, calculateKey(p));
            }
          } else if (pos_[p] != 0) {
            heapRemove(p);
          }
        }
      });
    } else {
      // Underconsistent (its path got longer or was cut): forget it and recompute it and its
      // neighbours from their remaining successors.
      g_[u] = kInf;
      updateVertex(u);
      forEachNeighbour(u, [&](std::uint32_t p) { updateVertex(p); });
    }
  }
  result.expansions = expansions;
}

template <int D>
typename BasicDStarLite<D>::Result BasicDStarLite<D>::search(Cell start, const GridSearchLimits& limits) {
  if (!initialized_) throw std::logic_error("D* Lite: search() before reset()");
  const auto t0 = std::chrono::steady_clock::now();
  Result result;
  last_read_off_expansions_ = 0;
  auto isBlocked = [this](const Coords& c) { return !inGrid(c) || grid_.blocked[indexOf(c)] != 0; };
  if (isBlocked(coordsOf(start))) {
    result.status = GridSearchStatus::kStartBlocked;
    return result;
  }
  if (isBlocked(coordsOf(goal_))) {
    result.status = GridSearchStatus::kGoalBlocked;
    return result;
  }
  const std::uint32_t s = indexOf(coordsOf(start));
  if (!has_start_) {
    start_index_ = s;
    has_start_ = true;
    heapInsert(goal_index_, calculateKey(goal_index_));
  } else if (s != start_index_) {
    // The start moved: old keys stay valid lower bounds once km grows by the distance moved.
    const double old_h_to_new = distance(s, start_index_);
    km_ += old_h_to_new;
    start_index_ = s;
  }

  result.status = GridSearchStatus::kNoPath;
  computeShortestPath(limits, result);
  if (result.status == GridSearchStatus::kCancelled || result.status == GridSearchStatus::kTimeout) return result;
  if (!(g_[s] < kInf)) {
    result.status = GridSearchStatus::kNoPath;
    return result;
  }

  // Read the path off as grid A* finds it: A* from the start over the cells of shortest paths only
  // (those whose cost from the start plus g, the cost to the goal, is the start's g), so its open-list
  // order picks among equal-cost paths and both planners give the same cells. A stepwise read-off
  // (the cheapest move from each cell) is cheaper but breaks ties its own way. The corridor search
  // costs about the cells of shortest paths, not the repair's work, and is counted apart.
  GridSearchLimits rest = limits;
  rest.max_expansions = 0;
  if (limits.time_budget_s > 0.0) {
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rest.time_budget_s = std::max(1e-6, limits.time_budget_s - used);
  }
  Result path = corridor_.searchWithin(grid_, start, goal_, g_, g_[s], rest);
  last_read_off_expansions_ = path.expansions;
  if (path.status == GridSearchStatus::kCancelled || path.status == GridSearchStatus::kTimeout) {
    result.status = path.status;
    return result;
  }
  if (path.status != GridSearchStatus::kFound || std::abs(path.cost - g_[s]) > 1e-9 * (1.0 + g_[s])) {
    // Cannot happen on a consistent search (its g is exact on every shortest path); never hand out
    // a wrong path: A* from scratch on the same map.
    ++fallbacks_;
    path = corridor_.search(grid_, start, goal_, rest);
    last_read_off_expansions_ = path.expansions;
    if (path.status != GridSearchStatus::kFound) {
      result.status = path.status;
      return result;
    }
  }
  result.status = GridSearchStatus::kFound;
  result.cells = std::move(path.cells);
  result.cost = path.cost;
  return result;
}

// --- indexed binary heap -------------------------------------------------------------------------

template <int D>
void BasicDStarLite<D>::place(std::size_t i, const Entry& e) {
  heap_[i] = e;
  pos_[e.index] = static_cast<std::uint32_t>(i + 1);
}

template <int D>
void BasicDStarLite<D>::siftUp(std::size_t i) {
  const Entry e = heap_[i];
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!less(e, heap_[parent])) break;
    place(i, heap_[parent]);
    i = parent;
  }
  place(i, e);
}

template <int D>
void BasicDStarLite<D>::siftDown(std::size_t i) {
  const Entry e = heap_[i];
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t c = 2 * i + 1;
    if (c >= n) break;
    if (c + 1 < n && less(heap_[c + 1], heap_[c])) ++c;
    if (!less(heap_[c], e)) break;
    place(i, heap_[c]);
    i = c;
  }
  place(i, e);
}

template <int D>
void BasicDStarLite<D>::heapInsert(std::uint32_t s, Key k) {
  heap_.push_back(Entry{k, s});
  pos_[s] = static_cast<std::uint32_t>(heap_.size());
  siftUp(heap_.size() - 1);
}

template <int D>
void BasicDStarLite<D>::heapRemove(std::uint32_t s) {
  const std::size_t i = pos_[s] - 1;
  pos_[s] = 0;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (i == heap_.size()) return;
  place(i, last);
  siftUp(i);
  siftDown(pos_[last.index] - 1);
}

template <int D>
void BasicDStarLite<D>::heapUpdate(std::uint32_t s, Key k) {
  const std::size_t i = pos_[s] - 1;
  heap_[i].key = k;
  siftUp(i);
  siftDown(pos_[s] - 1);
}

template class BasicDStarLite<2>;
template class BasicDStarLite<3>;

}  // namespace swarmform::planners
