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
inline GridSearchKey makeKey(double f, double g, std::uint32_t index) {
  const std::uint64_t fbits = std::bit_cast<std::uint64_t>(f);
  const std::uint64_t gbits = std::bit_cast<std::uint32_t>(static_cast<float>(g));
  const std::uint64_t low = ((0xFFFFFFFFull - gbits) << 32) | index;
  return (static_cast<GridSearchKey>(fbits) << 64) | low;
}
inline std::uint32_t keyIndex(GridSearchKey k) { return static_cast<std::uint32_t>(k); }

// Binary min-heap: push sifts up (new entries have large f, so it stops early); pop is Floyd's
// bottom-up: walk the smaller children down to a leaf without comparing against the moved element,
// then sift it up a level or two.
inline void heapPush(std::vector<GridSearchKey>& h, GridSearchKey k) {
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

inline GridSearchKey heapPop(std::vector<GridSearchKey>& h) {
  const GridSearchKey top = h.front();
  const GridSearchKey last = h.back();
  h.pop_back();
  const std::size_t n = h.size();
  if (n == 0) return top;
  GridSearchKey* d = h.data();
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

// The 3D moves, bit k of a neighbourhood mask standing for offset k = (dx+1) + 3 (dy+1) + 9 (dz+1).
struct VoxelMove {
  int dx, dy, dz;
  double cost;
  std::uint32_t need_box;  // every voxel of the box the move spans (target included), centre excluded
  std::uint32_t need_target;
};
constexpr int kCentre = 13;
constexpr int neighbourBit(int dx, int dy, int dz) { return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1); }

struct VoxelMoves {
  VoxelMove move[26];
  int count;
};

// Faces first, then edges, then corners (the order moves are relaxed; it never changes a cost,
// only which of equal entries is pushed first, and keys break every tie anyway).
constexpr VoxelMoves makeVoxelMoves(bool all26) {
  VoxelMoves m{};
  m.count = 0;
  for (int axes = 1; axes <= (all26 ? 3 : 1); ++axes)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx != 0) + (dy != 0) + (dz != 0) != axes) continue;
          std::uint32_t box = 0;
          for (int bz = 0; bz <= 1; ++bz)
            for (int by = 0; by <= 1; ++by)
              for (int bx = 0; bx <= 1; ++bx) box |= 1u << neighbourBit(bx * dx, by * dy, bz * dz);
          box &= ~(1u << kCentre);
          const double cost = axes == 1 ? 1.0 : axes == 2 ? kDiagonalStepCost : kSpaceDiagonalStepCost;
          m.move[m.count++] = VoxelMove{dx, dy, dz, cost, box, 1u << neighbourBit(dx, dy, dz)};
        }
  return m;
}
constexpr VoxelMoves kMoves26 = makeVoxelMoves(true);
constexpr VoxelMoves kMoves6 = makeVoxelMoves(false);

}  // namespace

double octileDistance3(int dx, int dy, int dz) {
  int a = std::abs(dx), b = std::abs(dy), c = std::abs(dz);
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  return kSpaceDiagonalStepCost * c + kDiagonalStepCost * (b - c) + (a - b);
}

template <int D>
void BasicGridAStar<D>::release() {
  std::vector<std::uint8_t>().swap(stamp_);
  std::vector<double>().swap(g_);
  std::vector<std::uint32_t>().swap(parent_);
  std::vector<Key>().swap(heap_);
  gen_ = 0;
}

template <int D>
typename BasicGridAStar<D>::Result BasicGridAStar<D>::search(const Grid& grid, Cell start, Cell goal,
                                                             const GridSearchLimits& limits) {
  return run(grid, start, goal, limits, [](std::uint32_t, double) { return true; });
}

template <int D>
typename BasicGridAStar<D>::Result BasicGridAStar<D>::searchWithin(const Grid& grid, Cell start, Cell goal,
                                                                   const std::vector<double>& cost_to_goal,
                                                                   double bound, const GridSearchLimits& limits) {
  if (cost_to_goal.size() != grid.blocked.size())
    throw std::invalid_argument("grid A*: " + std::to_string(cost_to_goal.size()) + " costs to the goal for " +
                                std::to_string(grid.blocked.size()) + " cells");
  const double limit = bound + 1e-9 * (1.0 + std::abs(bound));
  const double* to_goal = cost_to_goal.data();
  return run(grid, start, goal, limits, [to_goal, limit](std::uint32_t cell, double g) {
    return g + to_goal[cell] <= limit;
  });
}

template <int D>
template <class Keep>
typename BasicGridAStar<D>::Result BasicGridAStar<D>::run(const Grid& grid, Cell start, Cell goal,
                                                          const GridSearchLimits& limits, Keep keep) {
  if constexpr (D == 2) {
    if (rule_.connectivity != 4 && rule_.connectivity != 8)
      throw std::invalid_argument("grid A*: connectivity " + std::to_string(rule_.connectivity) +
                                  " (expected 4 or 8)");
    if (grid.width <= 0 || grid.height <= 0)
      throw std::invalid_argument("grid A*: empty grid " + std::to_string(grid.width) + "x" +
                                  std::to_string(grid.height));
  } else {
    if (rule_.connectivity != 6 && rule_.connectivity != 26)
      throw std::invalid_argument("voxel A*: connectivity " + std::to_string(rule_.connectivity) +
                                  " (expected 6 or 26)");
    if (grid.width <= 0 || grid.height <= 0 || grid.depth <= 0)
      throw std::invalid_argument("voxel A*: empty grid " + std::to_string(grid.width) + "x" +
                                  std::to_string(grid.height) + "x" + std::to_string(grid.depth));
  }
  std::size_t n = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  if constexpr (D == 3) n *= static_cast<std::size_t>(grid.depth);
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("grid A*: grid of " + std::to_string(n) + " cells is too large");
  if (grid.blocked.size() != n)
    throw std::invalid_argument("grid A*: grid has " + std::to_string(grid.blocked.size()) + " cells (expected " +
                                std::to_string(n) + ")");

  Result result;
  auto isBlocked = [&grid](Cell c) {
    if constexpr (D == 2)
      return grid.isBlocked(c.x, c.y);
    else
      return grid.isBlocked(c.x, c.y, c.z);
  };
  if (isBlocked(start)) {
    result.status = GridSearchStatus::kStartBlocked;
    return result;
  }
  if (isBlocked(goal)) {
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
  const std::size_t plane = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  auto indexOf = [w, plane](Cell c) {
    std::size_t i = static_cast<std::size_t>(c.y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c.x);
    if constexpr (D == 3) i += static_cast<std::size_t>(c.z) * plane;
    return static_cast<std::uint32_t>(i);
  };
  auto cellOf = [w, plane](std::uint32_t i) {
    const std::uint32_t uw = static_cast<std::uint32_t>(w);
    if constexpr (D == 2) {
      return Cell{static_cast<int>(i % uw), static_cast<int>(i / uw)};
    } else {
      const std::uint32_t z = static_cast<std::uint32_t>(i / plane);
      const std::uint32_t rest = static_cast<std::uint32_t>(i - z * plane);
      return Cell{static_cast<int>(rest % uw), static_cast<int>(rest / uw), static_cast<int>(z)};
    }
  };
  const std::uint32_t s = indexOf(start);
  const std::uint32_t t = indexOf(goal);
  const double gx = goal.x;
  const double gy = goal.y;
  int goal_z = 0;
  if constexpr (D == 3) goal_z = goal.z;
  auto heuristic = [gx, gy, goal_z](int x, int y, int z = 0) {
    if constexpr (D == 2) {
      (void)goal_z;
      (void)z;
      const double dx = x - gx;
      const double dy = y - gy;
      return std::sqrt(dx * dx + dy * dy);
    } else {
      return octileDistance3(x - static_cast<int>(gx), y - static_cast<int>(gy), z - goal_z);
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  heap_.clear();
  stamp[s] = open;
  gs[s] = 0.0;
  parent[s] = s;
  if constexpr (D == 2)
    heap_.push_back(makeKey(heuristic(start.x, start.y), 0.0, s));
  else
    heap_.push_back(makeKey(heuristic(start.x, start.y, start.z), 0.0, s));

  const bool eight = rule_.connectivity == 8;
  const bool cut = rule_.corner_cutting;
  (void)eight;
  (void)inv_w;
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
        result.cells.push_back(cellOf(i));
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

    const double g = gs[index];
    // Queues neighbour ni (at nx, ny, nz) reached by a step of `step`; the heuristic is evaluated
    // only when it is queued. Coordinates by value, not a closure, so they stay in registers.
    auto relaxWith = [&](std::uint32_t ni, double step, int nx, int ny, int nz) {
      const std::uint8_t st = stamp[ni];
      if (st == closed) return;
      const double ng = g + step;
      if (!keep(ni, ng)) return;
      if (st != open || ng < gs[ni]) {
        gs[ni] = ng;
        parent[ni] = index;
        stamp[ni] = open;
        heapPush(heap_, makeKey(ng + heuristic(nx, ny, nz), ng, ni));
      }
    };

    if constexpr (D == 2) {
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
      auto relax = [&](int nx, int ny, std::uint32_t ni, double step) {
        relaxWith(ni, step, nx, ny, 0);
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
    } else {
      // The 27-voxel neighbourhood as a mask of free voxels (off-grid counts as blocked); a move is
      // taken when every voxel it needs is free.
      const Cell c = cellOf(index);
      const long long sx = 1, sy = w, sz = static_cast<long long>(plane);
      std::uint32_t free = 0;
      for (int dz = -1; dz <= 1; ++dz) {
        if (c.z + dz < 0 || c.z + dz >= grid.depth) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          if (c.y + dy < 0 || c.y + dy >= h) continue;
          const long long row = static_cast<long long>(index) + dz * sz + dy * sy;
          for (int dx = -1; dx <= 1; ++dx) {
            if (c.x + dx < 0 || c.x + dx >= w) continue;
            if (blocked[row + dx * sx] == 0) free |= 1u << neighbourBit(dx, dy, dz);
          }
        }
      }
      const VoxelMoves& moves = rule_.connectivity == 26 ? kMoves26 : kMoves6;
      for (int m = 0; m < moves.count; ++m) {
        const VoxelMove& mv = moves.move[m];
        const std::uint32_t need = cut ? mv.need_target : mv.need_box;
        if ((free & need) != need) continue;
        const int nx = c.x + mv.dx, ny = c.y + mv.dy, nz = c.z + mv.dz;
        const std::uint32_t ni =
            static_cast<std::uint32_t>(static_cast<long long>(index) + mv.dx * sx + mv.dy * sy + mv.dz * sz);
        relaxWith(ni, mv.cost, nx, ny, nz);
      }
    }
  }

  result.status = GridSearchStatus::kNoPath;
  result.expansions = expansions;
  return result;
}

template class BasicGridAStar<2>;
template class BasicGridAStar<3>;

}  // namespace swarmform::planners
