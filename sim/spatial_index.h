#pragma once
// Neighbour search through a uniform grid (cell list) rebuilt every step (docs/architecture.md, like RVO2's
// k-d tree role): agents are counting-sorted into square cells of side >= radius over the swarm's
// bounding box, and each agent scans its 3 x 3 block of cells. O(N + pairs) per rebuild, never
// O(N^2); all buffers are reused, so nothing is allocated once the sizes have been seen.
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "formation/neighbours.h"

namespace swarmform::sim {

using core::Vec2;

class SpatialIndex {
 public:
  // Fills `out` (CSR, each list ascending, i never its own neighbour) with every j != i whose
  // distance to i is <= radius. radius <= 0 gives empty lists. Throws std::invalid_argument on a
  // non-finite position (a diverged simulation must not silently lose neighbours).
  void build(std::span<const Vec2> positions, double radius, formation::Neighbours& out);

  // Side of the cells used by the last build (>= radius; larger when the swarm is very spread out,
  // which keeps the cell count <= 4 N + 64).
  double cellSize() const { return cell_; }

 private:
  double cell_ = 0.0;
  std::vector<std::uint32_t> cell_of_;       // cell of each agent
  std::vector<std::uint32_t> cell_start_;    // CSR over cells
  std::vector<std::uint32_t> sorted_;        // agents ordered by cell
  std::vector<double> sorted_x_, sorted_y_;  // their coordinates, same order (contiguous 2-wide scans)
  std::vector<std::uint32_t> found_;         // neighbours per agent as found (cell order, unsorted)
  std::vector<std::uint32_t> found_at_;      // where agent i's run starts in found_
  std::vector<std::uint32_t> cursor_;        // scatter cursor per agent
};

}  // namespace swarmform::sim
