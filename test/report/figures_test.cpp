#include "report/figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "collision/builder_util.h"
#include "report/plot.h"

namespace swarmform::report {
using namespace swarmform::core;
namespace {

namespace fs = std::filesystem;
using core::Vec2;

constexpr double kPi = 3.14159265358979323846;

std::string outDir() {
  const fs::path p = fs::path(SWARMFORM_BINARY_DIR) / "test_out" / "figures";
  fs::create_directories(p);
  return p.string();
}

std::string slurp(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// Point on a polyline at arc-length fraction s in [0, 1].
Vec2 along(const std::vector<Vec2>& p, double s) {
  double total = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) total += core::distance(p[i - 1], p[i]);
  double want = s * total;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double seg = core::distance(p[i - 1], p[i]);
    if (want <= seg) return p[i - 1] + (p[i] - p[i - 1]) * (want / seg);
    want -= seg;
  }
  return p.back();
}

// Distance from q to segment ab.
double segDist(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return core::distance(q, a + ab * t);
}

// The demo: a 50 m x 50 m map, 10 point obstacles on the start-goal diagonal, a bent path around them,
// 30 agents spiralling along the path into a six-armed snowflake of 0.5 m cells at the goal, and
// sigmoid metric curves.
FigureData demo() {
  FigureData d;
  d.bounds = {0, 0, 50, 50};
  for (int k = 0; k < 10; ++k) {
    collision::Obstacle o;
    o.type = "point";
    o.name = "p" + std::to_string(k);
    o.circles.push_back({{14.0 + 2.5 * k, 14.0 + 2.5 * k}, 0.0});
    d.obstacles.push_back(o);
  }
  d.path = {{10, 10}, {28, 12}, {34, 30}, {40, 40}};
  d.start = {10, 10};
  d.goal = {40, 40};
  d.body_radius = 0.2;
  const double l = 0.5;
  std::vector<Vec2> cell_centres;
  for (int i = -12; i <= 12; ++i) {
    for (int j = -12; j <= 12; ++j) {
      const Vec2 q{i * l, j * l};
      bool in = q.norm() < 1.0;
      for (int k = 0; k < 6 && !in; ++k) in = segDist(q, {0, 0}, core::rotate({5.0, 0.0}, k * kPi / 3)) < 0.45;
      if (!in) continue;
      const Vec2 c = d.goal + q;
      cell_centres.push_back(c);
      const double h = l / 2;
      d.shape_cells.push_back({{{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}}});
    }
  }
  const int n = 30, steps = 400;
  for (int a = 0; a < n; ++a) {
    const Vec2 o0 = core::rotate({2.0, 0.0}, 2 * kPi * a / n);
    const Vec2 final_pos = cell_centres[static_cast<std::size_t>(a) * (cell_centres.size() - 1) / (n - 1)];
    const Vec2 o1 = core::rotate(final_pos - d.goal, -3 * kPi);
    std::vector<Vec2> tr;
    for (int s = 0; s <= steps; ++s) {
      const double u = static_cast<double>(s) / steps;
      const double e = u * u * (3 - 2 * u);
      tr.push_back(along(d.path, e) + core::rotate(o0 * (1 - e) + o1 * e, 3 * kPi * e));
    }
    d.final_positions.push_back(tr.back());
    d.trajectories.push_back(std::move(tr));
  }
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.02 * i;
    d.t.push_back(t);
    d.series[sim::kStepCoverage].push_back(1.0 / (1.0 + std::exp(-2.0 * (t - 8.0))));
    d.series[sim::kStepEntering].push_back(1.0 / (1.0 + std::exp(-2.5 * (t - 7.5))));
    d.series[sim::kStepUniformity].push_back(0.4 + 5.0 * std::exp(-std::pow((t - 8.0) / 2.5, 2)) +
                                             1.5 * std::pow(std::sin(3.0 * t), 2) * std::exp(-t / 6.0));
  }
  d.title = "demo: snowflake, 30 agents";
  d.subtitle = "seed 1 | planner astar8 | controller discrete_layers";
  return d;
}

Color pixelAt(const RgbImage& img, const FigureData& d, Vec2 p) {
  const Vec2 q = mapFigurePixel(d, p);
  return img.at(static_cast<int>(q.x), static_cast<int>(q.y));
}

bool near(Color a, Color b, double tol) {
  return std::abs(a.r - b.r) < tol && std::abs(a.g - b.g) < tol && std::abs(a.b - b.b) < tol;
}

std::size_t countNear(const RgbImage& img, Color c, double tol) {
  std::size_t k = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) k += near(img.at(x, y), c, tol);
  return k;
}

TEST(Figures, PathFigureDrawsPathStartGoalObstacles) {
  const FigureData d = demo();
  const std::string png = outDir() + "/fig_path.png";
  drawPathFigure(d, png);
  const RgbImage img = readPng(png);
  ASSERT_EQ(img.width, kMapFigureWidth);
  ASSERT_EQ(img.height, kMapFigureHeight);
  // Midpoints of the path's segments are blue.
  for (std::size_t i = 1; i < d.path.size(); ++i) {
    const Color c = pixelAt(img, d, (d.path[i - 1] + d.path[i]) * 0.5);
    EXPECT_TRUE(near(c, colors::kBlue, 0.15)) << "segment " << i << ": " << c.r << " " << c.g << " " << c.b;
  }
  EXPECT_TRUE(near(pixelAt(img, d, d.start), colors::kGreen, 0.15));
  EXPECT_TRUE(near(pixelAt(img, d, d.goal), colors::kRed, 0.15));
  // A point obstacle is a dark square; an empty spot of the map is white.
  const Color ob = pixelAt(img, d, {19.0, 19.0});
  EXPECT_LT(ob.r + ob.g + ob.b, 0.5);
  const Color empty = pixelAt(img, d, {4.3, 45.7});
  EXPECT_GT(empty.r + empty.g + empty.b, 2.95);
  // Equal aspect: 10 m is as long horizontally as vertically.
  const Vec2 a = mapFigurePixel(d, {0, 0}), b = mapFigurePixel(d, {10, 10});
  EXPECT_NEAR(b.x - a.x, a.y - b.y, 1e-9);
  EXPECT_GT(b.x - a.x, 100.0);
}

// An obstacle made of several pieces is drawn as one outline (issue 28). An L of 4 m raster cells at
// (20, 20): rows (top first) "XX.", "XX.", "XXX" merge into the rectangles [20, 28] x [20, 32] and
// [28, 32] x [20, 24], which share the edge x = 28, y in [20, 24]. Only the union's boundary is
// stroked, so that shared edge is fill colour in the trajectories figure, while the L's own edge at
// x = 32 is the darker edge colour.
TEST(Figures, AMultiPieceObstacleIsDrawnAsOneOutline) {
  FigureData d;
  d.bounds = {0, 0, 50, 50};
  d.start = {5, 5};
  d.goal = {45, 45};
  d.path = {d.start, d.goal};
  const std::vector<std::uint8_t> occ = {1, 1, 0, 1, 1, 0, 1, 1, 1};
  collision::build::rasterObstacles(occ, 3, 3, 4.0, {20, 20}, 0.0, "occupancy_image", "L", d.obstacles);
  ASSERT_EQ(d.obstacles.size(), 1u);
  ASSERT_EQ(d.obstacles[0].convex_pieces.size(), 2u);
  ASSERT_EQ(d.obstacles[0].outline.size(), 1u);
  EXPECT_EQ(d.obstacles[0].outline[0].size(), 6u);  // an L has 6 corners
  const std::string png = outDir() + "/fig_trajectories_seam.png";
  drawTrajectoriesFigure(d, png);
  const RgbImage img = readPng(png);
  const Color fill{0.85, 0.12, 0.10, 1.0}, edge{0.5, 0.0, 0.0, 1.0};
  for (double y : {21.0, 22.0, 23.0}) {
    const Color seam = pixelAt(img, d, {28.0, y});
    EXPECT_TRUE(near(seam, fill, 0.12)) << "seam at y " << y << ": " << seam.r << " " << seam.g << " " << seam.b;
  }
  // The outer edge is stroked (one pixel inside x = 32 is still fill; on the line it is darker).
  const Vec2 q = mapFigurePixel(d, {32.0, 22.0});
  double darkest = 1.0;
  for (int dx = -1; dx <= 1; ++dx) darkest = std::min(darkest, img.at(static_cast<int>(q.x) + dx, static_cast<int>(q.y)).r);
  EXPECT_LT(darkest, 0.5 * (fill.r + edge.r));
}

TEST(Figures, TrajectoriesFigureShowsAgentsAndShape) {
  const FigureData d = demo();
  const std::string png = outDir() + "/fig_trajectories.png";
  drawTrajectoriesFigure(d, png);
  const RgbImage img = readPng(png);
  ASSERT_EQ(img.width, kMapFigureWidth);
  // Each final disc shows its agent's colour at its centre.
  for (std::size_t i = 0; i < d.final_positions.size(); i += 7) {
    const Color c = pixelAt(img, d, d.final_positions[i]);
    EXPECT_TRUE(near(c, distinctColor(i, d.final_positions.size()), 0.2)) << "agent " << i;
  }
  // A shape cell far from every agent is light gray.
  bool found = false;
  for (const auto& q : d.shape_cells) {
    const Vec2 c = (q[0] + q[2]) * 0.5;
    bool free = true;
    for (const auto& p : d.final_positions) free = free && core::distance(p, c) > 0.6;
    for (const auto& t : d.trajectories)
      for (const auto& p : t) free = free && core::distance(p, c) > 0.4;
    if (!free) continue;
    found = true;
    const Color px = pixelAt(img, d, c);
    EXPECT_NEAR(px.r, 0.80, 0.03);
    EXPECT_NEAR(px.g, 0.80, 0.03);
    break;
  }
  EXPECT_TRUE(found);
  // Obstacles are red in this figure.
  const Color ob = pixelAt(img, d, {19.0, 19.0});
  EXPECT_GT(ob.r, 0.7);
  EXPECT_LT(ob.g, 0.3);
  // Mid-transit, agent 0's trajectory point is drawn in a non-white colour.
  const Color mid = pixelAt(img, d, d.trajectories[0][200]);
  EXPECT_LT(mid.r + mid.g + mid.b, 2.7);
}

TEST(Figures, MetricsFigureDrawsThreeCurves) {
  const FigureData d = demo();
  const std::string png = outDir() + "/fig_metrics.png";
  drawMetricsFigure(d, png);
  const RgbImage img = readPng(png);
  ASSERT_EQ(img.width, kMetricsFigureWidth);
  ASSERT_EQ(img.height, kMetricsFigureHeight);
  // Each series' colour covers a line's worth of pixels (solid lines ~ 1000 px long, 2.5 px wide).
  EXPECT_GT(countNear(img, paletteColor(0), 0.1), 1000u);  // coverage (partly under the dashed entering)
  EXPECT_GT(countNear(img, paletteColor(1), 0.1), 800u);   // entering (dashed)
  EXPECT_GT(countNear(img, paletteColor(2), 0.1), 1500u);  // uniformity
  // At t = 8 s coverage is 0.5 and entering 0.78: each curve is where the transform puts it.
  for (const auto& [rate, col] : {std::pair{d.series[sim::kStepCoverage][400], paletteColor(0)},
                                  std::pair{d.series[sim::kStepEntering][400], paletteColor(1)}}) {
    const Vec2 p = metricsFigurePixel(d, 8.0, rate);
    bool hit = false;  // the dashed line may have a gap right there: look one dash length along it
    for (int dy = -12; dy <= 12 && !hit; ++dy)
      hit = near(img.at(static_cast<int>(p.x), static_cast<int>(p.y) + dy), col, 0.12);
    EXPECT_TRUE(hit) << "rate " << rate;
  }
  const Color empty =
      img.at(static_cast<int>(metricsFigurePixel(d, 3.0, 0.6).x), static_cast<int>(metricsFigurePixel(d, 3.0, 0.6).y));
  EXPECT_GT(empty.r + empty.g + empty.b, 2.9);
}

TEST(Figures, RunFiguresAreDeterministic) {
  const FigureData d = demo();
  const fs::path a = fs::path(outDir()) / "run_a", b = fs::path(outDir()) / "run_b";
  fs::create_directories(a);
  fs::create_directories(b);
  drawRunFigures(d, a.string());
  drawRunFigures(d, b.string() + "/");
  for (const char* f : {"fig_path.png", "fig_trajectories.png", "fig_metrics.png"}) {
    const std::string sa = slurp((a / f).string()), sb = slurp((b / f).string());
    EXPECT_GT(sa.size(), 1000u) << f;
    EXPECT_EQ(sa, sb) << f;
  }
}

// Side by side (threads > 1) the figures are the same bytes as one after the other, in every format.
TEST(Figures, FiguresDrawnSideBySideAreTheSameBytes) {
  const FigureData d = demo();
  const fs::path a = fs::path(outDir()) / "serial", b = fs::path(outDir()) / "side_by_side";
  fs::remove_all(a);
  fs::create_directories(a);
  drawRunFigures(d, a.string(), {"png", "svg"}, 1);
  for (int k = 0; k < 3; ++k) {
    fs::remove_all(b);  // every file must come from this round
    fs::create_directories(b);
    drawRunFigures(d, b.string(), {"png", "svg"}, 2);
    for (const char* f : {"fig_path", "fig_trajectories", "fig_metrics"})
      for (const char* ext : {".png", ".svg"}) {
        const std::string name = std::string(f) + ext;
        EXPECT_EQ(slurp((a / name).string()), slurp((b / name).string())) << name << " round " << k;
      }
  }
}

// Every figure is waited for and the first failure in figure order is the one reported, as serially.
TEST(Figures, SideBySideFailureIsTheFirstFiguresOneLineError) {
  const FigureData d = demo();
  try {
    drawRunFigures(d, "/nonexistent-dir-swarmform/out", {"png"}, 3);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent-dir-swarmform/out/fig_path.png"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(Figures, SvgCopiesAreVectorAndDeterministic) {
  const FigureData d = demo();
  const fs::path a = fs::path(outDir()) / "svg_a", b = fs::path(outDir()) / "svg_b";
  fs::create_directories(a);
  fs::create_directories(b);
  drawRunFigures(d, a.string(), {"png", "svg", "pdf"});
  drawMetricsFigure(d, (b / "fig_metrics.svg").string());
  drawMetricsFigure(d, (b / "fig_metrics.pdf").string());
  for (const char* f : {"fig_path", "fig_trajectories", "fig_metrics"}) {
    EXPECT_TRUE(fs::exists(a / (std::string(f) + ".png"))) << f;
    const std::string svg = slurp((a / (std::string(f) + ".svg")).string());
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << f;
    EXPECT_NE(svg.find("<svg"), std::string::npos) << f;
    EXPECT_NE(svg.find("<path"), std::string::npos) << f;  // drawn as vector paths
  }
  EXPECT_EQ(slurp((a / "fig_metrics.svg").string()), slurp((b / "fig_metrics.svg").string()));
  for (const char* f : {"fig_path", "fig_trajectories", "fig_metrics"})
    EXPECT_EQ(slurp((a / (std::string(f) + ".pdf")).string()).rfind("%PDF-", 0), 0u) << f;
  // Same drawing, same PDF bytes (no creation date).
  EXPECT_EQ(slurp((a / "fig_metrics.pdf").string()), slurp((b / "fig_metrics.pdf").string()));
  EXPECT_THROW(drawPathFigure(d, "/nonexistent-dir-swarmform/p.svg"), std::runtime_error);
  EXPECT_THROW(drawPathFigure(d, "/nonexistent-dir-swarmform/p.pdf"), std::runtime_error);
  EXPECT_THROW(drawRunFigures(d, a.string(), {"gif"}), std::invalid_argument);
}

// The legend and the crossing lines state the run's t_enter95 / t_cover95 (measured every step), not
// the first recorded sample >= 0.95, with the rounding `swarmform run` prints (%.2f).
TEST(Figures, MetricsLegendStatesTheRunsCrossingTimes) {
  FigureData d;
  d.t = {0.0, 0.1, 0.2};  // recorded every 0.1 s
  d.series[sim::kStepEntering] = {0.0, 0.5, 1.0};
  d.series[sim::kStepCoverage] = {0.0, 0.2, 0.9};
  // From the recorded rows alone: entering first >= 0.95 at the row t = 0.2; coverage never.
  EXPECT_EQ(rateLegendLabel(d, sim::kStepEntering), "entering rate (>= 0.95 at 0.20 s)");
  EXPECT_EQ(rateLegendLabel(d, sim::kStepCoverage), "coverage rate (never >= 0.95)");
  // With the run's crossings: entering crossed at 0.137 s (between the rows), rounded to 0.14.
  d.crossings_given = true;
  d.crossing95[sim::kStepEntering] = 0.137;
  EXPECT_EQ(rateLegendLabel(d, sim::kStepEntering), "entering rate (>= 0.95 at 0.14 s)");
  EXPECT_EQ(rateLegendLabel(d, sim::kStepCoverage), "coverage rate (never >= 0.95)");
  ASSERT_TRUE(figureCrossing95(d, sim::kStepEntering).has_value());
  EXPECT_DOUBLE_EQ(*figureCrossing95(d, sim::kStepEntering), 0.137);
}

TEST(Figures, UnwritableDirectoryIsOneLineErrorNamingTheFile) {
  const FigureData d = demo();
  try {
    drawRunFigures(d, "/nonexistent-dir-swarmform/out");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent-dir-swarmform/out/fig_path.png"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(Figures, EmptyAndDegenerateDataStillDraw) {
  FigureData d;  // no bounds, no path, nothing
  d.has_start = d.has_goal = false;
  const std::string dir = outDir() + "/empty";
  fs::create_directories(dir);
  drawRunFigures(d, dir);
  EXPECT_EQ(readPng(dir + "/fig_path.png").width, kMapFigureWidth);
  EXPECT_EQ(readPng(dir + "/fig_metrics.png").height, kMetricsFigureHeight);
  // Bounds from content; NaN samples break the curve instead of poisoning it.
  FigureData e = demo();
  e.bounds = {};
  e.series[sim::kStepCoverage][500] = std::nan("");
  e.series[sim::kStepUniformity].resize(10);
  drawRunFigures(e, dir);
  const Vec2 p = mapFigurePixel(e, e.start);
  EXPECT_GT(p.x, 90.0);
  EXPECT_LT(p.x, kMapFigureWidth);
}

TEST(Figures, HugeSwarmIsDecimated) {
  FigureData d;
  d.bounds = {0, 0, 500, 500};
  d.body_radius = 0.2;
  const std::size_t n = 100000;
  d.trajectories.resize(n);
  d.final_positions.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 0.001 * static_cast<double>(i), r = 20.0 + 200.0 * static_cast<double>(i) / n;
    for (int s = 0; s < 12; ++s)
      d.trajectories[i].push_back(
          {250 + (r - 10 * s) * std::cos(a + 0.05 * s), 250 + (r - 10 * s) * std::sin(a + 0.05 * s)});
    d.final_positions.push_back(d.trajectories[i].back());
  }
  d.start = {250, 250};
  d.goal = {400, 400};
  d.title = "100,000 agents";
  const std::string png = outDir() + "/fig_trajectories_huge.png";
  drawTrajectoriesFigure(d, png);
  EXPECT_EQ(readPng(png).width, kMapFigureWidth);
}

}  // namespace
}  // namespace swarmform::report
