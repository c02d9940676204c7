#include "sim/placement_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/csv.h"
#include "core/error.h"
#include "core/input_file.h"
#include "sim/world_limits.h"
#include "core/param_spec.h"
#include "core/parse_number.h"
#include "core/text_input.h"

namespace swarmform::sim {

namespace {

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool skipped(const std::string& t) { return t.empty() || t[0] == '#'; }

}  // namespace

std::vector<core::Vec2> readPlacementFile(const std::string& path, std::size_t n, double body_radius,
                                          const core::Bounds* map, std::vector<int>* lines_out) {
  using core::InputError;
  core::checkInputFile(path, "the placement file", core::kMaxDataFileBytes);
  std::istringstream in(core::readTextInput(path, "placement file", "a CSV file with a header row x,y"));
  std::string line;
  int line_no = 0;
  std::vector<std::string> f;
  int cx = -1, cy = -1;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trimmed(line);
    if (skipped(t)) continue;
    if (!core::splitCsvLine(t, f)) throw InputError(path, line_no, "a quote is left open", "a header like x,y");
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::string h = trimmed(f[k]);
      if (h == "x" && cx < 0) cx = static_cast<int>(k);
      if (h == "y" && cy < 0) cy = static_cast<int>(k);
    }
    if (cx < 0 || cy < 0) throw InputError(path, line_no, "the header has no 'x' and 'y' columns", "a header like x,y");
    break;
  }
  if (cx < 0) throw InputError(path, 0, "the placement file is empty", "a header row x,y and one row per agent");
  const int header_line = line_no;
  const std::size_t need = static_cast<std::size_t>(std::max(cx, cy)) + 1;
  std::vector<core::Vec2> pts;
  std::vector<int> lines;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trimmed(line);
    if (skipped(t)) continue;
    if (pts.size() == n) {
      throw InputError(path, line_no, "more rows than agents (swarm.n = " + std::to_string(n) + ")",
                       "exactly " + std::to_string(n) + " data rows");
    }
    if (!core::splitCsvLine(t, f)) throw InputError(path, line_no, "a quote is left open", "a CSV row x,y");
    if (f.size() < need) {
      throw InputError(path, line_no, "the row has " + std::to_string(f.size()) + " fields",
                       "at least " + std::to_string(need) + " like the header");
    }
    core::Vec2 p;
    const std::string sx = trimmed(f[static_cast<std::size_t>(cx)]), sy = trimmed(f[static_cast<std::size_t>(cy)]);
    if (!core::parseFiniteNumber(sx, p.x))
      throw InputError(path, line_no, "x = '" + sx + "' is not a finite number", "a finite real number (m)");
    if (!core::parseFiniteNumber(sy, p.y))
      throw InputError(path, line_no, "y = '" + sy + "' is not a finite number", "a finite real number (m)");
    if (map) {
      const std::string far = pointReachProblem(p, "agent " + std::to_string(pts.size()) + " at", *map);
      if (!far.empty()) throw InputError(path, line_no, far, reachExpected(*map));
    }
    pts.push_back(p);
    lines.push_back(line_no);
  }
  if (pts.size() < n) {
    throw InputError(path, pts.empty() ? header_line : lines.back(),
                     "only " + std::to_string(pts.size()) + " data rows for swarm.n = " + std::to_string(n) + " agents",
                     "exactly " + std::to_string(n) + " data rows");
  }
  // Overlapping bodies: sweep in x order; a pair closer than 2 r in x and in distance. The pair
  // reported is the one whose later line is smallest (deterministic whatever the order).
  const double contact = 2.0 * body_radius;
  if (contact > 0.0) {
    std::vector<std::size_t> order(pts.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && a < b);
    });
    std::size_t best_a = 0, best_b = 0;
    bool found = false;
    for (std::size_t u = 0; u < order.size(); ++u)
      for (std::size_t w = u + 1; w < order.size() && pts[order[w]].x - pts[order[u]].x < contact; ++w) {
        const std::size_t a = std::min(order[u], order[w]), b = std::max(order[u], order[w]);
        if (core::distance(pts[a], pts[b]) >= contact) continue;
        if (!found || b < best_b || (b == best_b && a < best_a)) best_a = a, best_b = b, found = true;
      }
    if (found) {
      throw InputError(path, lines[best_b],
                       "agent " + std::to_string(best_b) + " overlaps agent " + std::to_string(best_a) + " (line " +
                           std::to_string(lines[best_a]) + "): centres " +
                           core::messageNumber(core::distance(pts[best_a], pts[best_b])) + " m apart",
                       "centres at least 2 body_radius = " + core::messageNumber(contact) + " m apart");
    }
  }
  if (lines_out) *lines_out = lines;
  return pts;
}

}  // namespace swarmform::sim
