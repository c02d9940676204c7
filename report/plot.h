#pragma once
// A small plotting layer over Cairo (Cairo stays inside plot.cpp): a PNG canvas, axes with "nice"
// ticks, lines, markers, filled polygons, discs, text, legends; plus two ready-made charts (box plot,
// bar chart) for the benchmark. Output is deterministic: same calls, same PNG bytes.
//
// Coordinates: pixels have (0, 0) at the top-left of the image, y downwards. Data coordinates are the
// usual mathematical ones (y upwards); an Axes maps one to the other.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmform::report {

struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;  // each in [0, 1]
};

namespace colors {
inline constexpr Color kBlack{0.0, 0.0, 0.0, 1.0};
inline constexpr Color kWhite{1.0, 1.0, 1.0, 1.0};
inline constexpr Color kGray{0.5, 0.5, 0.5, 1.0};
inline constexpr Color kLightGray{0.82, 0.82, 0.82, 1.0};
inline constexpr Color kBlue{0.0, 0.27, 0.80, 1.0};    // planned path
inline constexpr Color kGreen{0.10, 0.62, 0.15, 1.0};  // start
inline constexpr Color kRed{0.85, 0.10, 0.10, 1.0};    // goal, obstacles in the trajectory figure
}  // namespace colors

// The i-th colour of the shared qualitative palette (cycles): Okabe and Ito's eight colours, which
// stay distinct under the common colour-vision deficiencies, then the same hues darker. Figures,
// bench plots and replay.html (which gets them as "#rrggbb" from paletteHex) use it alike.
Color paletteColor(std::size_t i);
std::string paletteHex(std::size_t i);
std::string colorHex(Color c);
// Semantic colours of the agents, shared by the figures, the replay and the video.
namespace roles {
inline constexpr Color kAgent{0.337, 0.706, 0.914, 1.0};    // sky blue: outside the shape
inline constexpr Color kEntered{0.0, 0.620, 0.451, 1.0};    // bluish green: counted "entered"
inline constexpr Color kInformed{0.902, 0.624, 0.0, 1.0};   // orange ring: knows the reference
inline constexpr Color kFailed{0.835, 0.369, 0.0, 1.0};     // vermillion cross: failed agent
inline constexpr Color kInvalid{0.60, 0.60, 0.60, 1.0};     // gray: an invalid result in a chart
}  // namespace roles
// A distinct colour for item i of n (hue wheel with varying lightness), for per-agent trajectories.
Color distinctColor(std::size_t i, std::size_t n);

// ---- Ticks -------------------------------------------------------------------------------------------
// The "nice number" of Heckbert (Graphics Gems, 1990): 1, 2, 5 or 10 times a power of ten near x;
// round = true picks the nearest, false the smallest nice number >= x. x must be > 0.
double niceNumber(double x, bool round);
// Tick step (niceNumber((hi - lo) / (target - 1), round)) and positions covering [lo, hi] with about
// `target` ticks; every tick lies inside [lo, hi]
// (up to a relative 1e-9 slack) and is a multiple of step. lo == hi gives a single tick; lo > hi is
// swapped; non-finite input gives no ticks.
struct Ticks {
  double step = 0.0;
  std::vector<double> values;
};
Ticks niceTicks(double lo, double hi, int target = 6);
// Range [lo, hi] widened outward to multiples of the nice step (for axis limits that end on ticks).
void niceRange(double& lo, double& hi, int target = 6);
// A tick label with as many decimals as the step needs ("0", "2.5", "0.25", "1e+06" for huge values).
std::string formatTick(double value, double step);

// ---- Box-plot statistics -----------------------------------------------------------------------------
// Quartiles by linear interpolation between order statistics (Hyndman-Fan type 7, numpy's default):
// q(p) = x[floor(h)] + (h - floor(h)) * (x[floor(h)+1] - x[floor(h)]), h = (n - 1) p.
// Whiskers reach the most extreme data within 1.5 IQR of the box; the rest are outliers.
// NaN and infinite values are ignored (counted in `nan_count`); n = 0 gives all-NaN statistics.
struct BoxStats {
  std::size_t n = 0;
  std::size_t nan_count = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  double whisker_lo = 0, whisker_hi = 0;
  std::vector<double> outliers;  // ascending
};
BoxStats boxStats(std::vector<double> values);
double quantile(std::vector<double> sorted_values, double p);  // sorted ascending, p in [0, 1]

// ---- Canvas and axes ---------------------------------------------------------------------------------
struct PixelRect {
  double x = 0, y = 0, w = 0, h = 0;  // top-left corner, size (pixels)
};

// A data rectangle mapped into a pixel rectangle.
class Axes {
 public:
  Axes() = default;
  // equal_aspect: shrink the pixel rect (centred) so one metre is the same length on both axes.
  Axes(PixelRect area, double x0, double x1, double y0, double y1, bool equal_aspect = false);
  core::Vec2 toPixel(core::Vec2 p) const;
  double toPixelX(double x) const;
  double toPixelY(double y) const;
  double scaleX() const { return sx_; }  // pixels per data unit
  double scaleY() const { return sy_; }
  const PixelRect& area() const { return area_; }
  double x0() const { return x0_; }
  double x1() const { return x1_; }
  double y0() const { return y0_; }
  double y1() const { return y1_; }

 private:
  PixelRect area_;
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  double sx_ = 1, sy_ = 1;
};

enum class Marker { kCircle, kSquare, kTriangle, kDiamond, kCross };
// kBest: the inside corner that covers the fewest of the points passed to drawLegend.
enum class LegendPos { kTopLeft, kTopRight, kBottomLeft, kBottomRight, kOutsideRight, kBest };
enum class TextAlign { kLeft, kCenter, kRight };

struct LineStyle {
  Color color = colors::kBlack;
  double width_px = 1.5;
  bool dashed = false;
};

struct LegendEntry {
  std::string label;
  // What the key shows: a line (line_width_px > 0), a marker (has_marker), a filled box (has_fill).
  Color color = colors::kBlack;
  double line_width_px = 0.0;
  bool dashed = false;
  bool has_marker = false;
  Marker marker = Marker::kCircle;
  double marker_px = 8.0;
  bool has_fill = false;
  Color fill = colors::kLightGray;
};

struct AxisOptions {
  std::string x_label, y_label;  // include the unit, e.g. "x (m)"
  int x_ticks = 6, y_ticks = 6;  // target tick counts; 0 = no ticks on that axis
  bool grid = true;              // light grid lines at the ticks
  bool frame = true;             // box around the plot area
  Color y_label_color = colors::kBlack;
  // Log y axis: the axes' y values are log10 of the data; ticks at every decade in range, labelled
  // with the data value (decadeLabel), e.g. 1e-06 .. 0.1 for plan times from 1 us to 0.1 s.
  bool log_y = false;
};

// The decades (integers k, for 10^k) within [lo, hi] of a log10 axis (step 1), at least one.
Ticks decadeTicks(double lo, double hi);
// 10^k as a tick label: "0.001" .. "1000" for |k| <= 3, else "1e-06", "1e+04" (printf %g).
std::string decadeLabel(int k);

// A white canvas, anti-aliased drawing, written as PNG or SVG; text uses Cairo's toy API
// ("sans-serif", unhinted so the layout is the same in both formats).
class PlotCanvas {
 public:
  PlotCanvas(int width_px, int height_px);
  ~PlotCanvas();
  PlotCanvas(const PlotCanvas&) = delete;
  PlotCanvas& operator=(const PlotCanvas&) = delete;

  int width() const;
  int height() const;

  // Axes ticks, tick labels, axis labels, grid and frame; draw it before the data (grid underneath).
  void drawAxes(const Axes& ax, const AxisOptions& opt);
  // A second y axis on the right side of `ax` (ticks, labels; no grid).
  void drawRightAxis(const Axes& ax, const std::string& label, int ticks = 6, Color color = colors::kBlack);
  // Title centred over the whole image, subtitle (smaller, gray) below it.
  void drawTitle(const std::string& title, const std::string& subtitle = "");

  // Data-space drawing, clipped to the axes' area.
  void drawPolyline(const Axes& ax, const std::vector<core::Vec2>& pts, const LineStyle& style);
  void drawPolyline(const Axes& ax, const std::vector<double>& xs, const std::vector<double>& ys,
                    const LineStyle& style);
  void fillPolygon(const Axes& ax, const std::vector<core::Vec2>& pts, Color fill, Color edge = {0, 0, 0, 0},
                   double edge_width_px = 0.0);
  // Many polygons filled as one union (no anti-aliasing seams between touching pieces, e.g. raster
  // cells or the convex pieces of one obstacle); the edge, if any, is stroked per polygon.
  void fillPolygons(const Axes& ax, const std::vector<std::vector<core::Vec2>>& polys, Color fill,
                    Color edge = {0, 0, 0, 0}, double edge_width_px = 0.0);
  // A disc with its radius in data units (to scale); edge alpha 0 = no outline.
  void fillDisc(const Axes& ax, core::Vec2 c, double radius, Color fill, Color edge = {0, 0, 0, 0},
                double edge_width_px = 0.0);
  // Many small filled dots with a fixed pixel radius (cheap for 100k points).
  void drawDots(const Axes& ax, const std::vector<core::Vec2>& pts, double radius_px, Color fill);
  // A marker of fixed pixel size at a data point.
  void drawMarker(const Axes& ax, core::Vec2 p, Marker m, double size_px, Color fill, Color edge = colors::kBlack,
                  double edge_width_px = 1.0);
  // A filled axis-aligned rectangle in data units (bars, boxes).
  void fillRect(const Axes& ax, double x0, double y0, double x1, double y1, Color fill, Color edge = {0, 0, 0, 0},
                double edge_width_px = 0.0);

  // Pixel-space drawing. drawText's y is the vertical centre of the text line; the angle turns the text
  // about (x, y), counter-clockwise on screen for positive angles.
  void drawText(double x_px, double y_px, const std::string& text, double size_px, Color color = colors::kBlack,
                TextAlign align = TextAlign::kLeft, double angle_rad = 0.0, bool bold = false);
  double textWidth(const std::string& text, double size_px, bool bold = false);
  // `avoid` (data space) is only used by LegendPos::kBest.
  void drawLegend(const Axes& ax, const std::vector<LegendEntry>& entries, LegendPos pos = LegendPos::kTopLeft,
                  const std::vector<core::Vec2>& avoid = {});

  // Throws std::runtime_error("cannot write PNG '<path>': <reason>") on failure. The canvas can be
  // written any number of times, in either format.
  void writePng(const std::string& path);
  // The same drawing as a scalable SVG (text as glyph outlines; 1 unit = 1 px).
  void writeSvg(const std::string& path);
  // The same drawing as a PDF (vector; no creation date, so the same drawing gives the same bytes).
  void writePdf(const std::string& path);
  // SVG or PDF when the path ends in ".svg" / ".pdf" (any case), PNG otherwise.
  void write(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- Reading a PNG back (tests, figure checks) --------------------------------------------------------------
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, 3 bytes per pixel, row 0 at the top
  Color at(int x, int y) const;    // outside the image: transparent black {0, 0, 0, 0}
};
// Throws std::runtime_error("cannot read PNG '<path>': <reason>").
RgbImage readPng(const std::string& path);

// ---- Ready-made charts for the benchmark ---------------------------------------------------------------
// Per-category extras of the two charts below (every vector empty or one entry per category).
struct CategoryMarks {
  // Invalid results: drawn gray and hatched, the label followed by " \u2717", and a legend line.
  std::vector<bool> invalid;
  std::string invalid_note = "\xe2\x9c\x97 invalid: no run met the success rule with a collision-free path";
  std::vector<double> lo, hi;  // bar chart: an error bar per bar (NaN: none)
  std::vector<std::size_t> n;  // bar chart: "n=" above the frame
  std::string caption;         // a gray line under the title (what the intervals are)
  bool isInvalid(std::size_t i) const { return i < invalid.size() && invalid[i]; }
};
// Both charts write SVG / PDF instead of PNG when `png` ends in ".svg" / ".pdf".
// One box per group (median line, IQR box, 1.5 IQR whiskers, outliers as open circles, n under the
// label). Groups with no finite value are drawn as "n/a". Writes a 1200x800 PNG. Throws
// std::invalid_argument if labels and values differ in length, std::runtime_error if the file cannot
// be written.
// With log_y the y axis is logarithmic (decade ticks): non-positive values cannot be drawn and are
// left out (n counts the drawn ones).
void drawBoxPlot(const std::string& png, const std::string& title, const std::string& y_label,
                 const std::vector<std::string>& group_labels, const std::vector<std::vector<double>>& values,
                 bool log_y = false, const CategoryMarks& marks = {});
// Whether a box plot of `values` should use a log axis: every finite value positive and the largest at
// least 100 times the smallest (plan times from microseconds to tenths of a second).
bool wantsLogAxis(const std::vector<std::vector<double>>& values);
// One bar per label with its value printed above it; y axis from 0 to y_max (y_max <= 0: automatic).
void drawBarChart(const std::string& png, const std::string& title, const std::string& y_label,
                  const std::vector<std::string>& labels, const std::vector<double>& values, double y_max,
                  const CategoryMarks& marks = {});

}  // namespace swarmform::report
