#pragma once
// Initial positions from a CSV file (`swarm.placement: {type: file, path: positions.csv}`), so a run can
// start from exactly the positions another tool used. docs/scenario.md describes the format.
#include <cstddef>
#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmform::sim {

// Reads a CSV with a header row naming `x` and `y` (other columns ignored, `#` lines and blank lines
// skipped), one data row per agent, in agent order. Throws core::InputError, one line naming the file
// and line: a row with too few fields, a field that is not a finite number (NaN, inf, text), a row
// count other than `n` (naming the first extra row, or the last row when too few), or two bodies of
// radius `body_radius` that overlap (centres closer than 2 body_radius; naming both lines). With `map`,
// a row far outside it (sim/world_limits.h) is refused too. `lines_out`, when given, receives each
// position's line in the file (for later errors about a position).
std::vector<core::Vec2> readPlacementFile(const std::string& path, std::size_t n, double body_radius,
                                          const core::Bounds* map = nullptr, std::vector<int>* lines_out = nullptr);

}  // namespace swarmform::sim
