#include "planners/grid_astar.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarmform::planners {

namespace {

// Open-list order: smallest f, then largest g, then lowest cell index. All three are packed into one
// 128-bit key, compared as an unsigned integer (smaller = better): f >= 0, whose IEEE bits order like
// the values; then the complemented float bits of g; then the cell index. One integer compare makes
// the heap's child selection branch-free; mispredicted branches, not memory, bound a heap this small.
inline GridAStar::Key makeKey(double f, double g, std::uint32_t index) {
  const std::uint64_t fbits = std::bit_cast<std::uint64_t>(f);
  const std::uint64_t gbits = std::bit_cast<std::uint32_t>(static_cast<float>(g));
  const std::uint64_t low = ((0xFFFFFFFFull - gbits) << 32) | index;
  return (static_cast<GridAStar::Key>(fbits) << 64) | low;
}
inline std::uint32_t keyIndex(GridAStar::Key k) { return static_cast<std::uint32_t>(k); }

// Binary min-heap: push sifts up (new entries have large f, so it stops early); pop is Floyd's
// bottom-up: walk the smaller children down to a leaf without comparing against the moved element,
// then sift it up a level or two.
inline void heapPush(std::vector<GridAStar::Key>& h, GridAStar::Key k) {
  std::size_t i = h.size();
  h.push_back(k);
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 1;
    if (!(k < h[parent])) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = k;
}

inline GridAStar::Key heapPop(std::vector<GridAStar::Key>& h) {
  const GridAStar::Key top = h.front();
  const GridAStar::Key last = h.back();
  h.pop_back();
  const std::size_t n = h.size();
  if (n == 0) return top;
  GridAStar::Key* d = h.data();
  std::size_t i = 0;
  for (;;) {
    std::size_t c = 2 * i + 1;
    if (c + 1 < n) {
      c += static_cast<std::size_t>(d[c + 1] < d[c]);
    } else if (c >= n) {
      break;
    }
    d[i] = d[c];
    i = c;
  }
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 1;
    if (!(last < d[parent])) break;
    d[i] = d[parent];
    i = parent;
  }
  d[i] = last;
  return top;
}

}  // namespace

void GridAStar::release() {
  std::vector<std::uint8_t>().swap(stamp_);
  std::vector<double>().swap(g_);
  std::vector<std::uint32_t>().swap(parent_);
  std::vector<Key>().swap(heap_);
  gen_ = 0;
}

GridSearchResult GridAStar::search(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                   const GridSearchLimits& limits) {
  return run(grid, start, goal, limits, [](std::uint32_t, double) { return true; });
}

GridSearchResult GridAStar::searchWithin(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                         const std::vector<double>& cost_to_goal, double bound,
                                         const GridSearchLimits& limits) {
  if (cost_to_goal.size() != grid.blocked.size())
    throw std::invalid_argument("grid A*: " + std::to_string(cost_to_goal.size()) + " costs to the goal for " +
                                std::to_string(grid.blocked.size()) + " cells");
  const double limit = bound + 1e-9 * (1.0 + std::abs(bound));
  const double* to_goal = cost_to_goal.data();
  return run(grid, start, goal, limits, [to_goal, limit](std::uint32_t cell, double g) {
    return g + to_goal[cell] <= limit;
  });
}

template <class Keep>
GridSearchResult GridAStar::run(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                const GridSearchLimits& limits, Keep keep) {
  if (rule_.connectivity != 4 && rule_.connectivity != 8)
    throw std::invalid_argument("grid A*: connectivity " + std::to_string(rule_.connectivity) + " (expected 4 or 8)");
  if (grid.width <= 0 || grid.height <= 0)
    throw std::invalid_argument("grid A*: empty grid " + std::to_string(grid.width) + "x" +
                                std::to_string(grid.height));
  const std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("grid A*: grid of " + std::to_string(n) + " cells is too large");
  if (grid.blocked.size() != n)
    throw std::invalid_argument("grid A*: grid has " + std::to_string(grid.blocked.size()) + " cells (expected " +
                                std::to_string(n) + ")");

  GridSearchResult result;
  if (grid.isBlocked(start.x, start.y)) {
    result.status = GridSearchStatus::kStartBlocked;
    return result;
  }
  if (grid.isBlocked(goal.x, goal.y)) {
    result.status = GridSearchStatus::kGoalBlocked;
    return result;
  }

  // Generation counters instead of clearing: a stamp from an earlier search reads as "unseen". One
  // byte per cell keeps the array touched for every neighbour small (it stays in cache); it wraps
  // every 126 searches, when it is cleared once.
  if (stamp_.size() != n) {
    stamp_.assign(n, 0);
    g_.assign(n, 0.0);
    parent_.assign(n, 0);
    gen_ = 0;
  }
  if (gen_ + 2 > 253) {
    std::fill(stamp_.begin(), stamp_.end(), std::uint8_t{0});
    gen_ = 0;
  }
  gen_ = static_cast<std::uint8_t>(gen_ + 2);
  const std::uint8_t open = gen_;
  const std::uint8_t closed = static_cast<std::uint8_t>(gen_ + 1);
  std::uint8_t* stamp = stamp_.data();
  double* gs = g_.data();
  std::uint32_t* parent = parent_.data();

  const int w = grid.width;
  const int h = grid.height;
  const std::uint8_t* blocked = grid.blocked.data();
  const double inv_w = 1.0 / w;
  const std::uint32_t s = static_cast<std::uint32_t>(start.y * w + start.x);
  const std::uint32_t t = static_cast<std::uint32_t>(goal.y * w + goal.x);
  const double gx = goal.x;
  const double gy = goal.y;
  auto heuristic = [gx, gy](int x, int y) {
    const double dx = x - gx;
    const double dy = y - gy;
    return std::sqrt(dx * dx + dy * dy);
  };

  const auto t0 = std::chrono::steady_clock::now();
  heap_.clear();
  stamp[s] = open;
  gs[s] = 0.0;
  parent[s] = s;
  heap_.push_back(makeKey(heuristic(start.x, start.y), 0.0, s));

  const bool eight = rule_.connectivity == 8;
  const bool cut = rule_.corner_cutting;
  std::size_t expansions = 0;

  while (!heap_.empty()) {
    const std::uint32_t index = keyIndex(heapPop(heap_));
    // A stale duplicate (lazy deletion). Otherwise this is the node's best entry (a better one has a
    // lower f and would have been popped first), so gs[index] is the entry's g.
    if (stamp[index] == closed) continue;
    stamp[index] = closed;
    ++expansions;

    if (index == t) {
      result.status = GridSearchStatus::kFound;
      result.cost = gs[index];
      result.expansions = expansions;
      for (std::uint32_t i = t;; i = parent[i]) {
        result.cells.push_back(GridCell{static_cast<int>(i % static_cast<std::uint32_t>(w)),
                                        static_cast<int>(i / static_cast<std::uint32_t>(w))});
        if (i == s) break;
      }
      std::reverse(result.cells.begin(), result.cells.end());
      return result;
    }

    if ((expansions & (kCheckInterval - 1)) == 0) {
      if (limits.cancel != nullptr && limits.cancel->load(std::memory_order_relaxed)) {
        result.status = GridSearchStatus::kCancelled;
        result.expansions = expansions;
        return result;
      }
      if (limits.time_budget_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limits.time_budget_s) {
        result.status = GridSearchStatus::kTimeout;
        result.expansions = expansions;
        return result;
      }
    }
    if (limits.max_expansions != 0 && expansions >= limits.max_expansions) {
      result.status = GridSearchStatus::kTimeout;
      result.expansions = expansions;
      return result;
    }

    // index -> (x, y) by a multiply instead of a division (a division is ~10% of an expansion here);
    // the estimate is off by at most one row, corrected exactly.
    int y = static_cast<int>(static_cast<double>(index) * inv_w);
    int x = static_cast<int>(index) - y * w;
    if (x < 0) {
      --y;
      x += w;
    } else if (x >= w) {
      ++y;
      x -= w;
    }
    const double g = gs[index];

    auto relax = [&](int nx, int ny, std::uint32_t ni, double step) {
      const std::uint8_t st = stamp[ni];
      if (st == closed) return;
      const double ng = g + step;
      if (!keep(ni, ng)) return;
      if (st != open || ng < gs[ni]) {
        gs[ni] = ng;
        parent[ni] = index;
        stamp[ni] = open;
        heapPush(heap_, makeKey(ng + heuristic(nx, ny), ng, ni));
      }
    };

    const std::uint32_t uw = static_cast<std::uint32_t>(w);
    // Orthogonal neighbours first; their freedom decides the diagonals under the corner rule.
    const bool left = x > 0 && blocked[index - 1] == 0;
    const bool right = x + 1 < w && blocked[index + 1] == 0;
    const bool down = y > 0 && blocked[index - uw] == 0;
    const bool up = y + 1 < h && blocked[index + uw] == 0;
    if (left) relax(x - 1, y, index - 1, 1.0);
    if (right) relax(x + 1, y, index + 1, 1.0);
    if (down) relax(x, y - 1, index - uw, 1.0);
    if (up) relax(x, y + 1, index + uw, 1.0);
    if (!eight) continue;
    const bool has_l = x > 0, has_r = x + 1 < w, has_d = y > 0, has_u = y + 1 < h;
    if (has_l && has_d && (cut || (left && down)) && blocked[index - uw - 1] == 0)
      relax(x - 1, y - 1, index - uw - 1, kDiagonalStepCost);
    if (has_r && has_d && (cut || (right && down)) && blocked[index - uw + 1] == 0)
      relax(x + 1, y - 1, index - uw + 1, kDiagonalStepCost);
    if (has_l && has_u && (cut || (left && up)) && blocked[index + uw - 1] == 0)
      relax(x - 1, y + 1, index + uw - 1, kDiagonalStepCost);
    if (has_r && has_u && (cut || (right && up)) && blocked[index + uw + 1] == 0)
      relax(x + 1, y + 1, index + uw + 1, kDiagonalStepCost);
  }

  result.status = GridSearchStatus::kNoPath;
  result.expansions = expansions;
  return result;
}

}  // namespace swarmform::planners
