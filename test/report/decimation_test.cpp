// Decimation of the trajectories figure, judged by what is drawn: the SVG of a huge swarm holds at
// most kMaxDrawnTrajectories trajectory lines of at most kMaxTrajectoryPoints vertices each, and
// small swarms are drawn whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "report/figures.h"

namespace swarmform::report {
namespace {

namespace fs = std::filesystem;
using core::Vec2;

std::string outPath(const std::string& name) {
  const fs::path p = fs::path(SWARMFORM_BINARY_DIR) / "test_out" / "decimation";
  fs::create_directories(p);
  return (p / name).string();
}

std::string slurp(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Vertex counts of the SVG's trajectory lines: unfilled strokes of the given width at the
// trajectories' opacity 0.6 (nothing else is drawn that way); one entry per line.
std::vector<std::size_t> trajectoryLines(const std::string& svg, const std::string& width) {
  std::vector<std::size_t> out;
  const std::string style = "fill:none;stroke-width:" + width + ";";
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 5)) {
    const std::string el = svg.substr(at, svg.find("/>", at) - at);
    if (el.find(style) == std::string::npos || el.find("stroke-opacity:0.6;") == std::string::npos) continue;
    const std::size_t d = el.find(" d=\"");
    if (d == std::string::npos) continue;
    const std::string path = el.substr(d + 4, el.find('"', d + 4) - d - 4);
    out.push_back(static_cast<std::size_t>(std::count(path.begin(), path.end(), 'M') +
                                           std::count(path.begin(), path.end(), 'L')));
  }
  return out;
}

// n agents, each on its own long jagged line: x advances, y jumps randomly by up to +-0.5 m (a few
// pixels), so no three consecutive vertices are collinear and the renderer (which merges collinear
// segments) keeps every vertex it is given.
FigureData swarm(std::size_t n, std::size_t points) {
  FigureData d;
  d.bounds = {0, 0, 100, 100};
  d.body_radius = 0.1;
  d.trajectories.resize(n);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  for (std::size_t i = 0; i < n; ++i) {
    const double y0 = 5.0 + 90.0 * static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(1, n - 1));
    for (std::size_t k = 0; k < points; ++k)
      d.trajectories[i].push_back(
          {5.0 + 90.0 * static_cast<double>(k) / static_cast<double>(points), y0 + jitter(rng)});
    d.final_positions.push_back(d.trajectories[i].back());
  }
  d.has_start = d.has_goal = false;
  return d;
}

TEST(Decimation, HugeSwarmDrawsAtMostTheLimits) {
  const FigureData d = swarm(kMaxDrawnTrajectories * 2 + 7, kMaxTrajectoryPoints + 1500);
  const std::string svg_path = outPath("huge.svg");
  drawTrajectoriesFigure(d, svg_path);
  const std::vector<std::size_t> lines = trajectoryLines(slurp(svg_path), "0.7");
  EXPECT_EQ(lines.size(), kMaxDrawnTrajectories);
  for (std::size_t v : lines) {
    EXPECT_LE(v, kMaxTrajectoryPoints);
    EXPECT_GE(v, kMaxTrajectoryPoints * 95 / 100);  // decimated to the limit, not dropped
  }
}

TEST(Decimation, SmallSwarmIsDrawnWhole) {
  const FigureData d = swarm(150, 300);  // > 100 agents: thin lines (0.7), but under both limits
  const std::string svg_path = outPath("small.svg");
  drawTrajectoriesFigure(d, svg_path);
  const std::vector<std::size_t> lines = trajectoryLines(slurp(svg_path), "0.7");
  ASSERT_EQ(lines.size(), 150u);
  for (std::size_t v : lines) {
    EXPECT_LE(v, 300u);
    EXPECT_GE(v, 295u);  // every vertex (a rare near-collinear triple may be merged by the renderer)
  }
}

}  // namespace
}  // namespace swarmform::report
