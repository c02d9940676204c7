#include "planners/movingai3d.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <stdexcept>

#include "core/error.h"
#include "core/input_file.h"
#include "core/parse_number.h"

namespace swarmform::planners {

using core::InputError;

// Named: the unity build compiles this file with movingai.cpp, whose helpers share these names.
namespace text3d {

bool nextLine(std::istream& in, std::string& line, int& number) {
  if (!std::getline(in, line)) return false;
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
  return true;
}

// The blank- or tab-separated words of a line.
std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back(line.substr(b, i - b));
  }
  return out;
}

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (const std::string& x : w) s += (s.empty() ? "" : " ") + x;
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

bool toLong(const std::string& text, long long& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end == text.c_str() + text.size() && errno == 0;
}

long long integer(const std::string& text, const std::string& file, int line, const std::string& what) {
  long long v = 0;
  if (!toLong(text, v)) throw InputError(file, line, what + " '" + text + "' is not an integer");
  return v;
}

std::string openReason() {
  return errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string();
}

}  // namespace text3d

VoxelGrid parseMovingAi3dMap(std::istream& in, const std::string& file) {
  int number = 0;
  std::string line;
  if (!text3d::nextLine(in, line, number)) throw InputError(file, 1, "empty voxel map", "'voxel X Y Z'");
  const std::vector<std::string> head = text3d::words(line);
  if (head.size() != 4 || head[0] != "voxel")
    throw InputError(file, number, "'" + text3d::joined(head) + "' is not a voxel map header", "'voxel X Y Z'");
  long long size[3];
  const char* axis[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    size[i] = text3d::integer(head[1 + i], file, number, std::string("size ") + axis[i]);
    if (size[i] <= 0 || size[i] > 1'000'000'000)
      throw InputError(file, number, std::string("size ") + axis[i] + " " + head[1 + i] + " is not positive",
                       "voxel X Y Z with X, Y, Z >= 1");
  }
  // Before the grid is allocated: a header can ask for any size.
  const std::string too_large = collision::voxelGridSizeProblem(size[0], size[1], size[2]);
  if (!too_large.empty()) throw InputError(file, number, too_large);
  VoxelGrid grid = collision::makeVoxelGrid(static_cast<int>(size[0]), static_cast<int>(size[1]),
                                            static_cast<int>(size[2]));
  while (text3d::nextLine(in, line, number)) {
    const std::vector<std::string> w = text3d::words(line);
    if (w.empty()) continue;
    if (w.size() != 3)
      throw InputError(file, number, "'" + text3d::joined(w) + "' is not a voxel", "three integers 'x y z'");
    long long v[3];
    for (int i = 0; i < 3; ++i) {
      if (!text3d::toLong(w[i], v[i]))
        throw InputError(file, number, "'" + text3d::joined(w) + "' is not a voxel", "three integers 'x y z'");
      if (v[i] < 0 || v[i] >= size[i])
        throw InputError(file, number,
                         "voxel " + text3d::joined(w) + " is outside the header's " + std::to_string(size[0]) + " x " +
                             std::to_string(size[1]) + " x " + std::to_string(size[2]),
                         std::string(1, "xyz"[i]) + " from 0 to " + std::to_string(size[i] - 1));
    }
    grid.blocked[grid.index(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]))] = 1;
  }
  return grid;
}

VoxelGrid loadMovingAi3dMap(const std::string& path) {
  core::checkInputFile(path, "the voxel map file", core::kMaxDataFileBytes);
  errno = 0;
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the voxel map file" + text3d::openReason());
  return parseMovingAi3dMap(in, path);
}

MovingAi3dScenario parseMovingAi3dScenario(std::istream& in, const std::string& file) {
  int number = 0;
  std::string line;
  if (!text3d::nextLine(in, line, number)) throw InputError(file, 1, "empty scenario file", "'version 1'");
  {
    const std::vector<std::string> w = text3d::words(line);
    if (w.size() != 2 || w[0] != "version" || (w[1] != "1" && w[1] != "1.0"))
      throw InputError(file, number, "'" + text3d::joined(w) + "' is not a supported version line", "'version 1'");
  }
  MovingAi3dScenario scen;
  if (!text3d::nextLine(in, line, number)) throw InputError(file, 2, "the file ends before the map name", "a map file name");
  {
    const std::vector<std::string> w = text3d::words(line);
    if (w.size() != 1) throw InputError(file, number, "'" + text3d::joined(w) + "' is not a map name", "one file name");
    scen.map = w[0];
  }
  while (text3d::nextLine(in, line, number)) {
    const std::vector<std::string> w = text3d::words(line);
    if (w.empty()) continue;
    const char* expected = "8 numbers: sx sy sz gx gy gz optimal ratio";
    if (w.size() != 8)
      throw InputError(file, number, std::to_string(w.size()) + " fields in '" + text3d::joined(w) + "'", expected);
    MovingAi3dProblem p;
    p.line = number;
    const char* names[6] = {"start x", "start y", "start z", "goal x", "goal y", "goal z"};
    long long v[6];
    for (int i = 0; i < 6; ++i) {
      v[i] = text3d::integer(w[i], file, number, names[i]);
      if (v[i] < 0 || v[i] > 1'000'000'000)
        throw InputError(file, number, std::string(names[i]) + " " + w[i] + " is negative or too large",
                         "a voxel coordinate >= 0");
    }
    p.start = {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2])};
    p.goal = {static_cast<int>(v[3]), static_cast<int>(v[4]), static_cast<int>(v[5])};
    if (!core::parseFiniteNumber(w[6], p.optimal) || p.optimal < 0.0)
      throw InputError(file, number, "optimal length '" + w[6] + "' is not a number >= 0");
    if (!core::parseFiniteNumber(w[7], p.ratio) || p.ratio < 0.0)
      throw InputError(file, number, "ratio '" + w[7] + "' is not a number >= 0");
    scen.problems.push_back(p);
  }
  return scen;
}

MovingAi3dScenario loadMovingAi3dScenario(const std::string& path) {
  core::checkInputFile(path, "the scenario file", core::kMaxDataFileBytes);
  errno = 0;
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the scenario file" + text3d::openReason());
  return parseMovingAi3dScenario(in, path);
}

void checkMovingAi3dProblems(const MovingAi3dScenario& scenario, const VoxelGrid& grid, const std::string& file) {
  const std::string size =
      std::to_string(grid.width) + " x " + std::to_string(grid.height) + " x " + std::to_string(grid.depth);
  for (const MovingAi3dProblem& p : scenario.problems)
    for (const auto& [c, what] : {std::pair{p.start, "start"}, std::pair{p.goal, "goal"}}) {
      const std::string at = std::string(what) + " voxel (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                             ", " + std::to_string(c.z) + ")";
      if (!grid.inBounds(c.x, c.y, c.z))
        throw InputError(file, p.line, at + " is outside the " + size + " map",
                         "x < " + std::to_string(grid.width) + ", y < " + std::to_string(grid.height) + ", z < " +
                             std::to_string(grid.depth));
      if (grid.isBlocked(c.x, c.y, c.z)) throw InputError(file, p.line, at + " is blocked", "a free voxel");
    }
}

}  // namespace swarmform::planners
