#pragma once
// Small on-the-fly fixtures for the sim tests: a temporary folder with shape images and scenarios.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "formation/shape_raster.h"

namespace swarmform::test {

// One folder per process and name: CTest runs each test in its own process, in parallel, so a
// shared folder would let one test delete another's files.
inline std::filesystem::path tempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("swarmform_sim_test_" + std::to_string(::getpid()) + "_" + name);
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
