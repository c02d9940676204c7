#pragma once
// Neighbour lists in compressed form (CSR): the agents each agent senses (within r_sense), filled by
// the simulator's spatial index once per step and read by the controller and the negotiation.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace swarmform::formation {

struct Neighbours {
  std::vector<std::uint32_t> offset{0};  // size N + 1
  std::vector<std::uint32_t> index;      // neighbours of i: index[offset[i] .. offset[i+1]), ascending

  std::size_t agents() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index.data() + offset[i], index.data() + offset[i + 1]};
  }
  std::size_t degree(std::size_t i) const { return offset[i + 1] - offset[i]; }
  std::size_t maxDegree() const;
};

}  // namespace swarmform::formation
