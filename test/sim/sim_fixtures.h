#pragma once
// Small on-the-fly fixtures for the sim tests: a temporary folder with shape images and scenarios.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "formation/neighbours.h"
#include "formation/shape_raster.h"

namespace swarmform::test {
using namespace swarmform::core;

// Every j != i within distance r of i, ascending: the O(N^2) reference for the neighbour index.
inline formation::Neighbours bruteForceNeighbours(const std::vector<core::Vec2>& p, double r) {
  formation::Neighbours nb;
  nb.offset.assign(p.size() + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j != i && (p[j] - p[i]).squaredNorm() <= r * r) nb.index.push_back(static_cast<std::uint32_t>(j));
    }
    nb.offset[i + 1] = static_cast<std::uint32_t>(nb.index.size());
  }
  return nb;
}

// One folder per process and name: CTest runs each test in its own process, in parallel, so a
// shared folder would let one test delete another's files.
inline std::filesystem::path tempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("swarmform_sim_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

// A w x h raster whose inner block [x0, x1) x [y0, y1) is black.
inline formation::ShapeRaster blockRaster(int w, int h, int x0, int y0, int x1, int y1) {
  formation::ShapeRaster r;
  r.width = w;
  r.height = h;
  r.black.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) r.black[static_cast<std::size_t>(y) * w + x] = 1;
  return r;
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A minimal valid scenario around a square shape "square.pgm" in `dir`; `extra` is appended (YAML
// lets later top-level keys be tested by replacing whole sections via overrides instead).
inline std::string minimalScenario(const std::filesystem::path& dir) {
  formation::writePgm(blockRaster(20, 20, 2, 2, 18, 18), (dir / "square.pgm").string());
  return "name: mini\n"
         "seed: 3\n"
         "map: {bounds: [0, 0, 30, 30]}\n"
         "obstacles:\n"
         "  - {type: point, position: [15, 12]}\n"
         "start: [8, 8]\n"
         "goal: [20, 20]\n"
         "swarm:\n"
         "  n: 12\n"
         "  placement: {type: disc, radius: 3}\n"
         "dt: 0.01\n"
         "duration: 1.0\n"
         "shape:\n"
         "  file: square.pgm\n"
         "planner:\n"
         "  id: astar\n"
         "  clearance: 0.5\n";
}

}  // namespace swarmform::test
