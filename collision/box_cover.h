#pragma once
// A coarse, exact pre-check for box queries against a static set of axis-aligned boxes: a uniform
// grid over the boxes' union counts the boxes touching each cell, with 2D prefix sums, so "can any
// box overlap this query box?" costs four lookups. A "no" is exact (no box overlaps the query,
// closed intervals, as the broad phase tests); a "maybe" sends the query on to the broad phase.
// Agents far from every obstacle (most of a large swarm) then skip the tree walk.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace swarmform::collision {

class BoxCover {
 public:
  BoxCover() = default;
  // max_cells bounds the grid (cells per side <= sqrt(max_cells) on the longer side).
  explicit BoxCover(const std::vector<core::Bounds>& boxes, std::size_t max_cells = 1u << 16);

  // False only when no box overlaps [x0, x1] x [y0, y1] (NaN bounds give true: the caller decides).
  bool mayOverlap(double x0, double y0, double x1, double y1) const;

  int columns() const { return nx_; }
  int rows() const { return ny_; }

 private:
  int colOf(double x) const;
  int rowOf(double y) const;

  core::Bounds all_{};
  bool any_ = false;
  double inv_cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> sum_;  // (nx + 1) x (ny + 1) prefix sums of the per-cell counts
};

}  // namespace swarmform::collision
