#include "report/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace swarmform::report {
using namespace swarmform::core;
namespace {

namespace fs = std::filesystem;

std::string outDir() {
  const fs::path p = fs::path(SWARMFORM_BINARY_DIR) / "test_out" / "plot";
  fs::create_directories(p);
  return p.string();
}

std::vector<double> tickValues(double lo, double hi, int target) { return niceTicks(lo, hi, target).values; }

TEST(PlotNiceNumber, HandValues) {
  EXPECT_DOUBLE_EQ(niceNumber(50.0, false), 50.0);  // exact nice value kept
  EXPECT_DOUBLE_EQ(niceNumber(51.0, false), 100.0);
  EXPECT_DOUBLE_EQ(niceNumber(1.58, false), 2.0);
  EXPECT_DOUBLE_EQ(niceNumber(0.2, true), 0.2);
  EXPECT_DOUBLE_EQ(niceNumber(1.4, true), 1.0);
  EXPECT_DOUBLE_EQ(niceNumber(2.9, true), 2.0);
  EXPECT_DOUBLE_EQ(niceNumber(3.2, true), 5.0);
  EXPECT_DOUBLE_EQ(niceNumber(7.0, true), 10.0);
  EXPECT_DOUBLE_EQ(niceNumber(0.0031, true), 0.005);
}

TEST(PlotNiceTicks, HandValues) {
  EXPECT_EQ(tickValues(0, 50, 6), (std::vector<double>{0, 10, 20, 30, 40, 50}));
  EXPECT_EQ(niceTicks(0, 50, 6).step, 10.0);
  // 15.8 / 4 = 3.95 -> 5; only multiples of 5 inside [-3.7, 12.1].
  EXPECT_EQ(tickValues(-3.7, 12.1, 5), (std::vector<double>{0, 5, 10}));
  // 0..20 with 9 wanted: 20 / 8 = 2.5 rounds to 2.
  const Ticks t = niceTicks(0, 20, 9);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  ASSERT_EQ(t.values.size(), 11u);
  EXPECT_DOUBLE_EQ(t.values[5], 10.0);
  // Decimals: 0..1 with 11 wanted gives a step of 0.1, and exact-looking values.
  const Ticks d = niceTicks(0, 1, 11);
  EXPECT_NEAR(d.step, 0.1, 1e-15);
  ASSERT_EQ(d.values.size(), 11u);
  EXPECT_NEAR(d.values[3], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(d.values.back(), 1.0);
  // Reversed range is swapped; a zero range gives one tick; non-finite gives none.
  EXPECT_EQ(tickValues(50, 0, 6), tickValues(0, 50, 6));
  EXPECT_EQ(tickValues(5, 5, 6), (std::vector<double>{5}));
  EXPECT_TRUE(tickValues(0, std::numeric_limits<double>::quiet_NaN(), 6).empty());
  // Negative ranges keep their sign and no "-0".
  EXPECT_EQ(tickValues(-1, 1, 5), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
  EXPECT_FALSE(std::signbit(tickValues(-1, 1, 5)[2]));
}

TEST(PlotNiceRange, WidensToTicks) {
  double lo = 0.3, hi = 9.2;  // 8.9 / 5 = 1.78 -> 2
  niceRange(lo, hi, 6);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 10.0);
  lo = -0.7;
  hi = 0.55;  // 1.25 / 5 = 0.25 -> 0.2 (2.5 rounds down to 2)
  niceRange(lo, hi, 6);
  EXPECT_NEAR(hi, 0.6, 1e-12);
  EXPECT_NEAR(lo, -0.8, 1e-12);
  lo = hi = 4.0;  // zero width widens by 10% first
  niceRange(lo, hi, 6);
  EXPECT_LT(lo, 4.0);
  EXPECT_GT(hi, 4.0);
}

TEST(PlotFormatTick, Decimals) {
  EXPECT_EQ(formatTick(10.0, 10.0), "10");
  EXPECT_EQ(formatTick(0.2, 0.2), "0.2");
  EXPECT_EQ(formatTick(0.25, 0.05), "0.25");
  EXPECT_EQ(formatTick(0.5, 0.25), "0.50");
  EXPECT_EQ(formatTick(2.5, 0.5), "2.5");
  EXPECT_EQ(formatTick(-1e-12, 0.1), "0.0");
  EXPECT_EQ(formatTick(2000000.0, 1000000.0), "2e+06");
}

TEST(PlotBoxStats, QuartilesByLinearInterpolation) {
  // {1,2,3,4}: h = 3p; q1 = 1 + 0.75 * 1 = 1.75, median 2.5, q3 = 3 + 0.25 = 3.25.
  const BoxStats a = boxStats({4, 1, 3, 2});
  EXPECT_EQ(a.n, 4u);
  EXPECT_DOUBLE_EQ(a.q1, 1.75);
  EXPECT_DOUBLE_EQ(a.median, 2.5);
  EXPECT_DOUBLE_EQ(a.q3, 3.25);
  EXPECT_DOUBLE_EQ(a.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(a.whisker_hi, 4.0);
  EXPECT_TRUE(a.outliers.empty());
}

TEST(PlotBoxStats, WhiskersAndOutliers) {
  // {1,2,3,4,100}: q1 = 2, median 3, q3 = 4, IQR 2, fences [-1, 7]: 100 is an outlier.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BoxStats s = boxStats({100, 3, nan, 1, 4, 2});
  EXPECT_EQ(s.n, 5u);
  EXPECT_EQ(s.nan_count, 1u);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(s.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_hi, 4.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{100}));
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  // Low outlier: {-50, 10, 11, 12, 13}: q1 10, q3 12, fences [7, 15].
  const BoxStats l = boxStats({10, 11, 12, 13, -50});
  EXPECT_EQ(l.outliers, (std::vector<double>{-50}));
  EXPECT_DOUBLE_EQ(l.whisker_lo, 10.0);
  EXPECT_DOUBLE_EQ(l.whisker_hi, 13.0);
  // Empty and single.
  EXPECT_TRUE(std::isnan(boxStats({}).median));
  const BoxStats one = boxStats({7});
  EXPECT_DOUBLE_EQ(one.q1, 7);
  EXPECT_DOUBLE_EQ(one.q3, 7);
}

TEST(PlotQuantile, Endpoints) {
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9), 9.1);  // h = 8.1
}

TEST(PlotAxes, EqualAspectShrinksAndCentres) {
  const Axes ax(PixelRect{0, 0, 200, 100}, 0, 10, 0, 10, true);
  EXPECT_DOUBLE_EQ(ax.area().x, 50.0);
  EXPECT_DOUBLE_EQ(ax.area().w, 100.0);
  EXPECT_DOUBLE_EQ(ax.scaleX(), 10.0);
  EXPECT_DOUBLE_EQ(ax.scaleY(), 10.0);
  const auto p0 = ax.toPixel({0, 0});
  const auto p1 = ax.toPixel({10, 10});
  EXPECT_DOUBLE_EQ(p0.x, 50.0);
  EXPECT_DOUBLE_EQ(p0.y, 100.0);  // y up in data is down in pixels
  EXPECT_DOUBLE_EQ(p1.x, 150.0);
  EXPECT_DOUBLE_EQ(p1.y, 0.0);
  const Axes free(PixelRect{10, 20, 200, 100}, 0, 10, 0, 5);
  EXPECT_DOUBLE_EQ(free.scaleX(), 20.0);
  EXPECT_DOUBLE_EQ(free.scaleY(), 20.0);
  EXPECT_DOUBLE_EQ(free.toPixel({5, 2.5}).x, 110.0);
  EXPECT_DOUBLE_EQ(free.toPixel({5, 2.5}).y, 70.0);
}

TEST(PlotCanvas, DrawsWhereTheTransformSays) {
  PlotCanvas c(400, 300);
  const Axes ax(PixelRect{50, 30, 300, 200}, 0, 10, 0, 10);
  AxisOptions opt;
  opt.x_label = "x (m)";
  opt.y_label = "y (m)";
  c.drawAxes(ax, opt);
  c.drawPolyline(ax, {{1, 7}, {9, 7}}, LineStyle{Color{1, 0, 0, 1}, 5.0, false});
  c.fillPolygon(ax, {{2, 2}, {4, 2}, {4, 4}, {2, 4}}, Color{0, 0, 1, 1});
  c.fillDisc(ax, {7, 3}, 1.0, Color{0, 1, 0, 1});
  const std::string png = outDir() + "/canvas.png";
  c.writePng(png);
  const RgbImage img = readPng(png);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  auto px = [&](double x, double y) {
    const auto p = ax.toPixel({x, y});
    return img.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  const Color red = px(5, 7), blue = px(3, 3), green = px(7, 3), white = px(5, 5.3);
  EXPECT_GT(red.r, 0.9);
  EXPECT_LT(red.g, 0.1);
  EXPECT_GT(blue.b, 0.9);
  EXPECT_LT(blue.r, 0.1);
  EXPECT_GT(green.g, 0.9);
  EXPECT_LT(green.b, 0.1);
  EXPECT_GT(white.r + white.g + white.b, 2.9);
  // The frame is black at the left edge of the area.
  const Color frame = img.at(50, 130);
  EXPECT_LT(frame.r + frame.g + frame.b, 1.0);
}

TEST(PlotCanvas, ClipsToTheAxesArea) {
  PlotCanvas c(200, 200);
  const Axes ax(PixelRect{50, 50, 100, 100}, 0, 1, 0, 1);
  c.fillPolygon(ax, {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}, Color{1, 0, 0, 1});
  const std::string png = outDir() + "/clip.png";
  c.writePng(png);
  const RgbImage img = readPng(png);
  EXPECT_GT(img.at(100, 100).r, 0.9);
  EXPECT_LT(img.at(100, 100).g, 0.1);
  EXPECT_GT(img.at(20, 20).g, 0.9);  // outside the area stays white
}

// Above kSoftwareRasterMin shapes the canvas rasterises itself: touching cells must still fill without
// seams, and dots must land where the transform says.
TEST(PlotCanvas, ManySmallShapesFillWithoutSeams) {
  PlotCanvas c(300, 300);
  const Axes ax(PixelRect{0, 0, 300, 300}, 0, 3, 0, 3);
  std::vector<std::vector<core::Vec2>> cells;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      const double x = 0.5 + 0.037 * i, y = 0.5 + 0.037 * j;  // 3.7 px cells, off the pixel grid
      cells.push_back({{x, y}, {x + 0.037, y}, {x + 0.037, y + 0.037}, {x, y + 0.037}});
    }
  c.fillPolygons(ax, cells, Color{0, 0, 1, 1});
  std::vector<core::Vec2> dots;
  for (int k = 0; k < 3000; ++k) dots.push_back({2.5 + 0.0001 * k, 2.5});
  c.drawDots(ax, dots, 2.0, Color{1, 0, 0, 1});
  const std::string png = outDir() + "/many.png";
  c.writePng(png);
  const RgbImage img = readPng(png);
  // Cells span x, y in [0.5, 2.35] m = pixels [50, 235]; every interior pixel is pure blue.
  int not_blue = 0;
  for (int y = 70; y < 225; ++y)
    for (int x = 52; x < 233; ++x) not_blue += img.at(x, y).r > 0.01 || img.at(x, y).b < 0.99;
  EXPECT_EQ(not_blue, 0);
  EXPECT_GT(img.at(40, 150).g, 0.99);  // outside: white
  const core::Vec2 d = ax.toPixel({2.6, 2.5});
  EXPECT_GT(img.at(static_cast<int>(d.x), static_cast<int>(d.y)).r, 0.99);
  EXPECT_LT(img.at(static_cast<int>(d.x), static_cast<int>(d.y)).g, 0.01);
  EXPECT_GT(img.at(static_cast<int>(d.x), static_cast<int>(d.y) + 5).g, 0.99);  // 5 px below the dots: white
}

TEST(PlotCanvas, UnwritablePathIsOneLineError) {
  PlotCanvas c(10, 10);
  const std::string bad = "/nonexistent-dir-swarmform/x.png";
  try {
    c.writePng(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(bad), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_THROW(readPng(bad), std::runtime_error);
}

TEST(PlotCanvas, SameCallsSameBytes) {
  auto draw = [](const std::string& png) {
    PlotCanvas c(300, 200);
    const Axes ax(PixelRect{40, 20, 240, 150}, 0, 3, 0, 1);
    AxisOptions opt;
    opt.x_label = "t (s)";
    c.drawAxes(ax, opt);
    c.drawRightAxis(Axes(PixelRect{40, 20, 240, 150}, 0, 3, 0, 50), "other (m)", 5, paletteColor(3));
    c.drawPolyline(ax, {0, 1, 2, 3}, {0, 0.7, 0.4, 1.0}, LineStyle{paletteColor(0), 2.0, true});
    c.drawLegend(ax, {{.label = "series", .color = paletteColor(0), .line_width_px = 2.0}}, LegendPos::kBest,
                 {{0, 0}, {1, 0.7}});
    c.writePng(png);
  };
  const std::string a = outDir() + "/det_a.png", b = outDir() + "/det_b.png";
  draw(a);
  draw(b);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_GT(sa.size(), 100u);
  EXPECT_EQ(sa, sb);
}

TEST(PlotCharts, BoxPlotAndBarChartWritePngs) {
  const std::string box = outDir() + "/box.png", bar = outDir() + "/bar.png";
  drawBoxPlot(box, "Planning time by planner", "planning time (s)", {"astar8", "rrtstar", "prm", "straight"},
              {{0.01, 0.012, 0.011, 0.013, 0.05}, {0.2, 0.25, 0.3, 0.22, 0.28}, {0.1, 0.12, 0.5, 0.11, 0.13}, {}});
  drawBarChart(bar, "Success rate by planner", "success rate", {"astar8", "rrtstar", "prm", "straight"},
               {1.0, 0.8, 1.0, 0.0}, 1.0);
  for (const auto& f : {box, bar}) {
    const RgbImage img = readPng(f);
    EXPECT_EQ(img.width, 1200);
    EXPECT_EQ(img.height, 800);
    std::size_t dark = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) dark += img.rgb[i] < 128 && img.rgb[i + 1] < 128;
    EXPECT_GT(dark, 2000u) << f;
  }
  // The first bar reaches the top (value 1.0 of 1.0): its colour is found in the upper half, in the
  // first quarter of the image; the last bar (0.0) leaves the lower right part of its slot white.
  const RgbImage img = readPng(bar);
  const Color c0 = paletteColor(0);
  std::size_t bar0 = 0;
  for (int y = 150; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      const Color p = img.at(x, y);
      bar0 += std::abs(p.r - c0.r) < 0.12 && std::abs(p.g - c0.g) < 0.12 && std::abs(p.b - c0.b) < 0.12;
    }
  EXPECT_GT(bar0, 5000u);
  EXPECT_THROW(drawBoxPlot(box, "t", "y", {"a"}, {}), std::invalid_argument);
  EXPECT_THROW(drawBarChart(bar, "t", "y", {"a", "b"}, {1.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(drawBarChart("/nonexistent-dir-swarmform/b.png", "t", "y", {"a"}, {1.0}, 1.0), std::runtime_error);
}

TEST(PlotCharts, LongLabelsAndAutoRange) {
  const std::string box = outDir() + "/box_long.png", bar = outDir() + "/bar_auto.png";
  std::vector<std::string> labels;
  std::vector<std::vector<double>> vals;
  for (int i = 0; i < 12; ++i) {
    labels.push_back("scenario_" + std::to_string(i) +
                     (i == 3 ? "/a_really_long_planner_instance_name_x" : "/planner_long_name"));
    vals.push_back({1.0 * i, 1.0 * i + 0.5, 1.0 * i + 1.5, 2.0 * i});
  }
  drawBoxPlot(box, "Path length", "path length (m)", labels, vals);
  drawBarChart(bar, "Transit time", "time (s)", {"a", "b", "c"}, {3.2, std::nan(""), 17.5}, 0.0);
  EXPECT_EQ(readPng(box).width, 1200);
  EXPECT_EQ(readPng(bar).height, 800);
}

}  // namespace
}  // namespace swarmform::report

namespace swarmform::report {
namespace {

// Log axes: a tick at every decade in range, labelled with the value.
TEST(PlotLogAxis, DecadeTicksAndLabels) {
  const Ticks t = decadeTicks(-6.3, -0.2);  // 5e-7 .. 0.63
  EXPECT_EQ(t.values, (std::vector<double>{-6, -5, -4, -3, -2, -1}));
  EXPECT_EQ(decadeTicks(-7, 0).values.size(), 8u);  // both ends are decades
  EXPECT_EQ(decadeTicks(0.2, 0.4).values.size(), 1u);
  EXPECT_EQ(decadeLabel(-6), "1e-06");
  EXPECT_EQ(decadeLabel(-3), "0.001");
  EXPECT_EQ(decadeLabel(0), "1");
  EXPECT_EQ(decadeLabel(2), "100");
  EXPECT_EQ(decadeLabel(4), "1e+04");
  // Plan times from the straight line's 8e-7 s to RRT*'s 0.3 s span 5.6 decades: log; 0.01-0.5 does not.
  EXPECT_TRUE(wantsLogAxis({{8e-7, 9e-7}, {0.1, 0.3}}));
  EXPECT_FALSE(wantsLogAxis({{0.01, 0.05}, {0.1, 0.5}}));
  EXPECT_FALSE(wantsLogAxis({{0.0, 1e-6}, {0.1, 0.3}}));  // a zero cannot be drawn on a log axis
}

// On a linear axis the microsecond planner is a flat line at 0; on the log axis its box stands at
// the 1e-06 decade, well above the bottom of the plot.
TEST(PlotLogAxis, FastPlannerBoxIsLiftedOffTheBottom) {
  const std::vector<std::vector<double>> v = {{8e-7, 9e-7, 1e-6, 1.1e-6, 1.2e-6}, {0.1, 0.12, 0.2, 0.25, 0.3}};
  const std::string lin = outDir() + "/box_lin.png", log = outDir() + "/box_log.png";
  drawBoxPlot(lin, "t", "plan time (s)", {"straight", "rrtstar"}, v);
  drawBoxPlot(log, "t", "plan time (s)", {"straight", "rrtstar"}, v, /*log_y=*/true);
  auto topOfColour0 = [](const std::string& f) {
    const RgbImage img = readPng(f);
    const Color c0 = paletteColor(0);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width / 2; ++x) {
        const Color p = img.at(x, y);
        if (std::abs(p.r - c0.r) < 0.05 && std::abs(p.g - c0.g) < 0.05 && std::abs(p.b - c0.b) < 0.05) return y;
      }
    return img.height;
  };
  // Log axis from 1e-07 to 1 (7 decades): the box (log10 around -6) sits 1/7 of the plot height up,
  // about 80 px above the linear plot's box on a ~600 px plot area.
  EXPECT_LT(topOfColour0(log) + 50, topOfColour0(lin));
}

}  // namespace
}  // namespace swarmform::report
