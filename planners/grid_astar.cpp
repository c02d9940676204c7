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

constexpr double kSqrt2 = 1.4142135623730951;

// "a has lower priority than b". Best = smallest f, then largest g, then lowest index: `tie` packs
// g (as float bits, monotonic for g >= 0) above the complemented index, so one integer compare does both.
template <typename E>
inline bool worse(const E& a, const E& b) {
  if (a.f != b.f) return a.f > b.f;
  return a.tie < b.tie;
}

// A 4-ary min-heap over a vector (the best entry at [0]): half the depth of a binary heap and the
// four children of a node share cache lines, which matters once the open list outgrows the cache.
template <typename E>
inline void heapPush(std::vector<E>& h, const E& e) {
  std::size_t i = h.size();
  h.push_back(e);
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 2;
    if (!worse(h[parent], e)) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = e;
}

template <typename E>
inline E heapPop(std::vector<E>& h) {
  const E top = h.front();
  const E last = h.back();
  h.pop_back();
  const std::size_t n = h.size();
  if (n == 0) return top;
  std::size_t i = 0;
  while (true) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t best = first;
    const std::size_t end = first + 4 < n ? first + 4 : n;
    for (std::size_t c = first + 1; c < end; ++c)
      if (worse(h[best], h[c])) best = c;
    if (!worse(last, h[best])) break;
    h[i] = h[best];
    i = best;
  }
  h[i] = last;
  return top;
}

}  // namespace

void GridAStar::release() {
  std::vector<Node>().swap(nodes_);
  std::vector<HeapEntry>().swap(heap_);
  gen_ = 0;
}

GridSearchResult GridAStar::search(const OccupancyGrid& grid, GridCell start, GridCell goal,
                                   const GridSearchLimits& limits) {
  if (rule_.connectivity != 4 && rule_.connectivity != 8)
    throw std::invalid_argument("grid A*: connectivity " + std::to_string(rule_.connectivity) + " (expected 4 or 8)");
  if (grid.width <= 0 || grid.height <= 0)
    throw std::invalid_argument("grid A*: empty grid " + std::to_string(grid.width) + "x" + std::to_string(grid.height));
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

  // Generation counters instead of clearing: a stamp from an earlier search reads as "unseen".
  if (nodes_.size() != n) {
    nodes_.assign(n, Node{0.0, 0, 0});
    gen_ = 0;
  }
  if (gen_ >= std::numeric_limits<std::uint32_t>::max() - 4) {
    for (auto& node : nodes_) node.stamp = 0;
    gen_ = 0;
  }
  gen_ += 2;
  const std::uint32_t open = gen_;
  const std::uint32_t closed = gen_ + 1;

  const int w = grid.width;
  const int h = grid.height;
  const std::uint8_t* blocked = grid.blocked.data();
  auto entry = [](double f, double g, std::uint32_t index) {
    const std::uint64_t gbits = std::bit_cast<std::uint32_t>(static_cast<float>(g));
    return HeapEntry{f, (gbits << 32) | (0xFFFFFFFFu - index)};
  };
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
  nodes_[s] = Node{0.0, s, open};
  heap_.push_back(entry(heuristic(start.x, start.y), 0.0, s));

  const bool eight = rule_.connectivity == 8;
  const bool cut = rule_.corner_cutting;
  std::size_t expansions = 0;

  while (!heap_.empty()) {
    const HeapEntry e = heapPop(heap_);
    const std::uint32_t index = 0xFFFFFFFFu - static_cast<std::uint32_t>(e.tie);
    Node& cur = nodes_[index];
    // A stale duplicate (lazy deletion). Otherwise this is the node's best entry (a better one has a
    // lower f and would have been popped first), so cur.g is the entry's g.
    if (cur.stamp == closed) continue;
    cur.stamp = closed;
    ++expansions;

    if (index == t) {
      result.status = GridSearchStatus::kFound;
      result.cost = cur.g;
      result.expansions = expansions;
      for (std::uint32_t i = t;; i = nodes_[i].parent) {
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

    const int x = static_cast<int>(index % static_cast<std::uint32_t>(w));
    const int y = static_cast<int>(index / static_cast<std::uint32_t>(w));
    const double g = cur.g;

    auto relax = [&](int nx, int ny, std::uint32_t ni, double step) {
      Node& m = nodes_[ni];
      if (m.stamp == closed) return;
      const double ng = g + step;
      if (m.stamp != open || ng < m.g) {
        m.g = ng;
        m.parent = index;
        m.stamp = open;
        heapPush(heap_, entry(ng + heuristic(nx, ny), ng, ni));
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
      relax(x - 1, y - 1, index - uw - 1, kSqrt2);
    if (has_r && has_d && (cut || (right && down)) && blocked[index - uw + 1] == 0)
      relax(x + 1, y - 1, index - uw + 1, kSqrt2);
    if (has_l && has_u && (cut || (left && up)) && blocked[index + uw - 1] == 0)
      relax(x - 1, y + 1, index + uw - 1, kSqrt2);
    if (has_r && has_u && (cut || (right && up)) && blocked[index + uw + 1] == 0)
      relax(x + 1, y + 1, index + uw + 1, kSqrt2);
  }

  result.status = GridSearchStatus::kNoPath;
  result.expansions = expansions;
  return result;
}

}  // namespace swarmform::planners
