#pragma once
// The paper's three figures (§4, Figs. 2-4) from plain data, so the simulator, the CLI and tests can
// all draw them without sharing any simulator type but the metric table's descriptors. Drawn with sim/plot.h (Cairo);
// PNG output, deterministic (same data, same bytes).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "core/vec2.h"
#include "sim/metric_table.h"

namespace swarmform::report {

struct FigureData {
  // Map extent (metres). Width or height <= 0: taken from everything drawn.
  core::Bounds bounds;
  // Drawn from convex_pieces (filled), circles (filled discs; radius 0 = point obstacle, drawn as a
  // filled square of side point_obstacle_size) and outline rings (edge lines).
  std::vector<collision::Obstacle> obstacles;
  // Side of the square drawn for a point obstacle, metres; <= 0: 1.2% of the larger map side.
  double point_obstacle_size = 0.0;
  std::vector<core::Vec2> path;  // planned path (empty = none, e.g. planning failed)
  core::Vec2 start, goal;
  bool has_start = true, has_goal = true;
  // Per-agent trajectories (each a sequence of positions). Long ones are decimated for drawing.
  std::vector<std::vector<core::Vec2>> trajectories;
  std::vector<core::Vec2> final_positions;  // drawn as discs of body_radius (to scale)
  double body_radius = 0.2;
  // The target shape's black cells at the layer's final pose (corner quads in world coordinates).
  std::vector<std::array<core::Vec2, 4>> shape_cells;
  // Step-metric series, indexed by sim::StepMetric (same length as t; shorter series are drawn up to
  // their length). fig_metrics draws those whose table entry names a panel.
  std::vector<double> t;
  std::array<std::vector<double>, sim::kStepMetricCount> series;
  // When crossings_given: the first time each step metric reached 0.95 as the run measured it (every
  // step: summary.json's t_enter95_s / t_cover95_s; nullopt = never), so the figure states the same
  // times; otherwise the first recorded sample >= 0.95 of `series`.
  std::array<std::optional<double>, sim::kStepMetricCount> crossing95{};
  bool crossings_given = false;
  // Dynamic runs only (docs/dynamic.md, "What the figures and the replay show"); all empty for a
  // static run, which draws as it always has. The adopted plans before `path` (then the last adopted
  // one), oldest first, drawn lighter and thinner; `path_label` names `path` in the legend then.
  std::vector<std::vector<core::Vec2>> earlier_paths;
  std::string path_label;  // e.g. "plan at 2.51 s, blocked"
  // The obstacles that move, appear, disappear or are unknown (`obstacles` then holds the others).
  struct DynamicObstacle {
    collision::Obstacle shape;      // at its pose at the end, or at its last present pose
    std::vector<core::Vec2> track;  // a moving one: its anchor at the recorded times it was present
    bool moves = false;             // drawn in the moving obstacles' colour, with its track
    bool present_at_end = true;     // false (it disappeared): an outline, dashed, at its last pose
    bool known = true;              // false: a light fill with a dashed outline
    std::optional<double> discovered_s;  // unknown ones an agent sensed: when, and where that agent was
    core::Vec2 discovered_at;
  };
  std::vector<DynamicObstacle> dynamic_obstacles;
  std::string title;     // e.g. "paper: snowflake, 30 agents"
  std::string subtitle;  // e.g. "seed 1 | planner astar8 | controller discrete_layers"
};

// Limits that keep drawing fast for huge swarms: at most this many trajectories are drawn (evenly
// chosen agents), each with at most kMaxTrajectoryPoints vertices; above kMaxDiscAgents final
// positions are drawn as small fixed-size dots instead of discs to scale.
inline constexpr std::size_t kMaxDrawnTrajectories = 500;
inline constexpr std::size_t kMaxTrajectoryPoints = 2000;
inline constexpr std::size_t kMaxDiscAgents = 5000;

// Paper Fig. 2: the obstacles (black), the planned path (blue), start (green dot), goal (red dot);
// axes in metres, equal aspect.
void drawPathFigure(const FigureData& data, const std::string& png_path);
// Paper Fig. 3: the obstacles (red), the path (thin dashed), each agent's trajectory in its own colour,
// the shape's black cells (light gray) and the final formation (agent discs to scale) over them.
void drawTrajectoriesFigure(const FigureData& data, const std::string& png_path);
// Paper Fig. 4: the step metrics vs time, by their table panel: the rates (coverage, entering) on
// 0..1 in the top panel, the metrics on their own scale (uniformity) in the bottom one.
void drawMetricsFigure(const FigureData& data, const std::string& png_path);
// When the rate `metric` (a sim::StepMetric) first reaches 0.95 in the figure: crossing95 when
// given, else the first recorded sample; and its legend label, e.g. "entering rate (>= 0.95 at 9.61 s)"
// (%.2f, as `swarmform run` prints t_enter95).
std::optional<double> figureCrossing95(const FigureData& data, std::size_t metric);
std::string rateLegendLabel(const FigureData& data, std::size_t metric);
// Each draw* function writes an SVG instead of a PNG when png_path ends in ".svg".
// Writes dir/fig_path.EXT, dir/fig_trajectories.EXT, dir/fig_metrics.EXT (dir must exist) for each
// format: "png", "svg" or "pdf" (vector, for papers). Throws std::invalid_argument on another format.
// threads > 1 draws the three figures of a format side by side (the same bytes; measured on a busy
// 2-core machine, side by side costs ~10% more CPU than one after the other, so it is what `--threads`
// asks for, not the default).
void drawRunFigures(const FigureData& data, const std::string& dir,
                    const std::vector<std::string>& formats = {"png"}, int threads = 1);
// The figure formats `--format` accepts, in this order.
inline const std::vector<std::string> kFigureFormats = {"png", "svg", "pdf"};

// Image size of the two map figures and of the metrics figure (pixels).
inline constexpr int kMapFigureWidth = 1200, kMapFigureHeight = 1000;
inline constexpr int kMetricsFigureWidth = 1200, kMetricsFigureHeight = 1000;

// Where a data point lands in the PNG of drawPathFigure / drawTrajectoriesFigure (pixels, y down);
// for tests and for anyone annotating the figure afterwards.
core::Vec2 mapFigurePixel(const FigureData& data, core::Vec2 p);
// Where (t, rate) lands in the top (coverage / entering) panel of drawMetricsFigure's PNG.
core::Vec2 metricsFigurePixel(const FigureData& data, double t, double rate);

// Errors: a PNG that cannot be written throws std::runtime_error with one line naming the file.

}  // namespace swarmform::report
