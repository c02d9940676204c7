#include "planners/movingai.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/parse_number.h"

namespace swarmform::planners {

using core::InputError;

namespace {

bool nextLine(std::istream& in, std::string& line, int& number) {
  if (!std::getline(in, line)) return false;
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
  return true;
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// "key value" header line; returns the value.
std::string header(std::istream& in, const std::string& file, int& number, const std::string& key) {
  std::string line;
  if (!nextLine(in, line, number))
    throw InputError(file, number + 1, "the file ends before the '" + key + "' line", "'" + key + " ...'");
  std::istringstream ss(line);
  std::string k, v, extra;
  ss >> k >> v;
  if (k != key || v.empty() || (ss >> extra))
    throw InputError(file, number, "'" + trimmed(line) + "' is not a '" + key + "' line", "'" + key + " <value>'");
  return v;
}

long parseLong(const std::string& text, const std::string& file, int line, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw InputError(file, line, what + " '" + text + "' is not an integer");
  return v;
}

double parseDouble(const std::string& text, const std::string& file, int line, const std::string& what) {
  double v = 0.0;
  if (!core::parseFiniteNumber(text, v)) throw InputError(file, line, what + " '" + text + "' is not a number");
  return v;
}

// Why an ifstream failed to open, from errno: " (No such file or directory)".
std::string openReason() {
  return errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string();
}

}  // namespace

OccupancyGrid parseMovingAiMap(std::istream& in, const std::string& file) {
  int number = 0;
  const std::string type = header(in, file, number, "type");
  if (type != "octile") throw InputError(file, number, "map type '" + type + "' is not supported", "'type octile'");
  // Separate statements: `number` must be read after header() advanced it.
  const std::string height_text = header(in, file, number, "height");
  const int height_line = number;
  const long h = parseLong(height_text, file, number, "height");
  const std::string width_text = header(in, file, number, "width");
  const long w = parseLong(width_text, file, number, "width");
  if (h <= 0) throw InputError(file, height_line, "height " + std::to_string(h) + " is not positive");
  if (w <= 0) throw InputError(file, number, "width " + std::to_string(w) + " is not positive");
  if (static_cast<long double>(w) * h > kMaxMovingAiCells)
    throw InputError(file, number, "map of " + std::to_string(w) + " x " + std::to_string(h) + " cells is too large",
                     "at most " + std::to_string(kMaxMovingAiCells) + " cells");
  std::string line;
  if (!nextLine(in, line, number) || trimmed(line) != "map")
    throw InputError(file, number, "missing the 'map' line after the header", "'map'");

  OccupancyGrid grid;
  grid.width = static_cast<int>(w);
  grid.height = static_cast<int>(h);
  grid.resolution = 1.0;
  grid.origin = {0.0, 0.0};
  grid.blocked.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  for (long r = 0; r < h; ++r) {
    if (!nextLine(in, line, number))
      throw InputError(file, number + 1, "the map ends after " + std::to_string(r) + " rows",
                       std::to_string(h) + " rows");
    if (static_cast<long>(line.size()) != w)
      throw InputError(file, number, "row of " + std::to_string(line.size()) + " characters",
                       std::to_string(w) + " characters");
    const std::size_t y = static_cast<std::size_t>(h - 1 - r);  // row 0 is the top
    for (long x = 0; x < w; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      std::uint8_t blocked = 0;
      switch (c) {
        case '.':
        case 'G':
        case 'S':
          blocked = 0;
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          blocked = 1;
          break;
        default:
          throw InputError(file, number,
                           std::string("unknown map character '") + c + "' in column " + std::to_string(x + 1),
                           "one of . G S @ O T W");
      }
      grid.blocked[y * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = blocked;
    }
  }
  while (nextLine(in, line, number))
    if (!trimmed(line).empty()) throw InputError(file, number, "extra text after the last map row");
  return grid;
}

OccupancyGrid loadMovingAiMap(const std::string& path) {
  core::checkInputFile(path, "the map file", core::kMaxDataFileBytes);
  errno = 0;
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the map file" + openReason());
  return parseMovingAiMap(in, path);
}

std::vector<MovingAiProblem> parseMovingAiScenario(std::istream& in, const std::string& file) {
  int number = 0;
  std::string line;
  if (!nextLine(in, line, number)) throw InputError(file, 1, "empty scenario file", "'version 1'");
  {
    std::istringstream ss(line);
    std::string k, v;
    ss >> k >> v;
    if (k != "version" || (v != "1" && v != "1.0"))
      throw InputError(file, number, "'" + trimmed(line) + "' is not a supported version line", "'version 1'");
  }
  std::vector<MovingAiProblem> problems;
  while (nextLine(in, line, number)) {
    if (trimmed(line).empty()) continue;
    std::vector<std::string> f;
    std::size_t pos = 0;
    while (true) {
      const std::size_t tab = line.find('\t', pos);
      f.push_back(line.substr(pos, tab == std::string::npos ? std::string::npos : tab - pos));
      if (tab == std::string::npos) break;
      pos = tab + 1;
    }
    if (f.size() != 9)
      throw InputError(file, number, std::to_string(f.size()) + " tab-separated fields",
                       "9: bucket, map, width, height, start x, start y, goal x, goal y, optimal");
    MovingAiProblem p;
    p.line = number;
    p.bucket = static_cast<int>(parseLong(trimmed(f[0]), file, number, "bucket"));
    p.map = trimmed(f[1]);
    const long mw = parseLong(trimmed(f[2]), file, number, "map width");
    const long mh = parseLong(trimmed(f[3]), file, number, "map height");
    if (mw <= 0 || mh <= 0 || static_cast<long double>(mw) * mh > kMaxMovingAiCells)
      throw InputError(file, number, "map size " + std::to_string(mw) + " x " + std::to_string(mh) + " is invalid",
                       "positive and at most " + std::to_string(kMaxMovingAiCells) + " cells");
    p.map_width = static_cast<int>(mw);
    p.map_height = static_cast<int>(mh);
    const char* names[4] = {"start x", "start y", "goal x", "goal y"};
    long v[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = parseLong(trimmed(f[4 + i]), file, number, names[i]);
      const long limit = (i % 2 == 0) ? mw : mh;
      if (v[i] < 0 || v[i] >= limit)
        throw InputError(file, number, std::string(names[i]) + " " + std::to_string(v[i]) + " is outside the map",
                         "0.." + std::to_string(limit - 1));
    }
    p.start_x = static_cast<int>(v[0]);
    p.start_y = static_cast<int>(v[1]);
    p.goal_x = static_cast<int>(v[2]);
    p.goal_y = static_cast<int>(v[3]);
    p.optimal = parseDouble(trimmed(f[8]), file, number, "optimal length");
    if (p.optimal < 0.0) throw InputError(file, number, "optimal length " + trimmed(f[8]) + " is negative");
    problems.push_back(std::move(p));
  }
  return problems;
}

std::vector<MovingAiProblem> loadMovingAiScenario(const std::string& path) {
  core::checkInputFile(path, "the scenario file", core::kMaxDataFileBytes);
  errno = 0;
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the scenario file" + openReason());
  return parseMovingAiScenario(in, path);
}

}  // namespace swarmform::planners
