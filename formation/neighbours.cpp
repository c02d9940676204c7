// Neighbour lists (CSR).
#include "formation/neighbours.h"

#include <algorithm>

namespace swarmform::formation {

std::size_t Neighbours::maxDegree() const {
  std::size_t m = 0;
  for (std::size_t i = 0; i + 1 < offset.size(); ++i) m = std::max<std::size_t>(m, offset[i + 1] - offset[i]);
  return m;
}

}  // namespace swarmform::formation
