#include "report/stat_charts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/plot.h"

namespace swarmform::report {

namespace {

using core::Vec2;

const Color kBarInvalid{0.85, 0.85, 0.85, 1.0};

// Data range of the drawn values and interval ends, padded and widened to nice ticks.
void dataRange(const std::vector<const IntervalPoint*>& pts, bool from_zero, bool log_y, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const IntervalPoint* p : pts)
    for (double v : {p->value, p->lo, p->hi}) {
      if (!std::isfinite(v) || (log_y && v <= 0.0)) continue;
      const double y = log_y ? std::log10(v) : v;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (from_zero && !log_y) lo = std::min(lo, 0.0);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d, hi += d;
  }
  if (log_y) {
    lo = std::floor(lo + 1e-9), hi = std::ceil(hi - 1e-9);
    if (hi <= lo) hi = lo + 1.0;
    return;
  }
  const bool non_negative = lo >= 0.0;
  const double pad = 0.05 * (hi - lo);
  lo -= pad, hi += pad;
  niceRange(lo, hi, 7);
  if (non_negative) lo = std::max(lo, 0.0);
}

double toAxis(double v, bool log_y) { return log_y ? (v > 0.0 ? std::log10(v) : std::nan("")) : v; }

void errorBar(PlotCanvas& c, const Axes& ax, double x, double lo, double hi, double cap, Color col) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return;
  const LineStyle line{col, 1.6, false};
  c.drawPolyline(ax, {{x, lo}, {x, hi}}, line);
  c.drawPolyline(ax, {{x - cap, lo}, {x + cap, lo}}, line);
  c.drawPolyline(ax, {{x - cap, hi}, {x + cap, hi}}, line);
}

LegendEntry invalidEntry(const std::string& note, bool bars) {
  LegendEntry e;
  e.label = note.empty() ? "\xe2\x9c\x97 invalid" : note;
  e.color = roles::kInvalid;
  if (bars) {
    e.has_fill = true;
    e.fill = kBarInvalid;
  } else {
    e.has_marker = true;
    e.marker = Marker::kCross;
  }
  return e;
}

}  // namespace

void drawGroupedChart(const std::string& path, const GroupedChart& g) {
  if (g.points.size() != g.groups.size())
    throw std::invalid_argument("drawGroupedChart: " + std::to_string(g.points.size()) + " point rows for " +
                                std::to_string(g.groups.size()) + " groups (expected one per group)");
  std::vector<const IntervalPoint*> all;
  for (const auto& row : g.points) {
    if (row.size() != g.series.size())
      throw std::invalid_argument("drawGroupedChart: a group has " + std::to_string(row.size()) + " points for " +
                                  std::to_string(g.series.size()) + " series (expected one per series)");
    for (const IntervalPoint& p : row) all.push_back(&p);
  }
  const int W = 1400, H = 760;
  PlotCanvas c(W, H);
  double lo, hi;
  dataRange(all, g.bars, g.log_y, lo, hi);
  if (std::isfinite(g.y_min)) lo = g.y_min;
  if (std::isfinite(g.y_max)) hi = g.y_max;
  // Legend outside on the right: its width from the longest series name.
  double legend_w = 0.0;
  for (const auto& s : g.series) legend_w = std::max(legend_w, c.textWidth(s, 16.0));
  legend_w += 90.0;
  const double ng = static_cast<double>(std::max<std::size_t>(g.groups.size(), 1));
  const PixelRect area{110.0, 100.0, W - 110.0 - legend_w - 30.0, H - 100.0 - 110.0};
  const Axes ax(area, 0.5, ng + 0.5, lo, hi);
  c.drawTitle(g.title, g.caption);
  AxisOptions opt;
  opt.y_label = g.y_label + (g.log_y ? " (log scale)" : "");
  opt.x_ticks = 0;
  opt.y_ticks = 7;
  opt.log_y = g.log_y;
  c.drawAxes(ax, opt);
  const double ns = static_cast<double>(std::max<std::size_t>(g.series.size(), 1));
  const double slot = 0.8 / ns;  // of a group's width 1
  bool any_invalid = false;
  for (std::size_t gi = 0; gi < g.groups.size(); ++gi) {
    const double centre = static_cast<double>(gi + 1);
    if (gi > 0) {
      const double sep = centre - 0.5;
      c.drawPolyline(ax, {{sep, lo}, {sep, hi}}, LineStyle{Color{0.8, 0.8, 0.8, 1}, 1.0, true});
    }
    for (std::size_t si = 0; si < g.series.size(); ++si) {
      const IntervalPoint& p = g.points[gi][si];
      const double x = centre - 0.4 + slot * (static_cast<double>(si) + 0.5);
      const double v = toAxis(p.value, g.log_y);
      if (!std::isfinite(v)) continue;
      any_invalid = any_invalid || p.invalid;
      const Color col = p.invalid ? roles::kInvalid : paletteColor(si);
      const double vc = std::clamp(v, lo, hi);
      if (g.bars) {
        const Color fill = p.invalid ? kBarInvalid : col;
        c.fillRect(ax, x - 0.42 * slot, std::max(lo, 0.0), x + 0.42 * slot, vc, fill,
                   Color{fill.r * 0.7, fill.g * 0.7, fill.b * 0.7, 1}, 1.0);
        errorBar(c, ax, x, std::clamp(toAxis(p.lo, g.log_y), lo, hi), std::clamp(toAxis(p.hi, g.log_y), lo, hi),
                 0.25 * slot, colors::kBlack);
      } else {
        errorBar(c, ax, x, std::clamp(toAxis(p.lo, g.log_y), lo, hi), std::clamp(toAxis(p.hi, g.log_y), lo, hi),
                 0.25 * slot, col);
        if (p.invalid)
          c.drawMarker(ax, {x, vc}, Marker::kCross, 11.0, col, col, 2.0);
        else
          c.drawMarker(ax, {x, vc}, Marker::kCircle, 10.0, col, colors::kBlack, 1.0);
      }
    }
    // Group label under the axis, shortened to its width.
    std::string label = g.groups[gi];
    const double room = ax.scaleX() * 0.95;
    while (label.size() > 4 && c.textWidth(label, 17.0) > room) label = label.substr(0, label.size() - 4) + "\xe2\x80\xa6";
    c.drawText(ax.toPixelX(centre), area.y + area.h + 22.0, label, 17.0, colors::kBlack, TextAlign::kCenter);
  }
  std::vector<LegendEntry> legend;
  for (std::size_t si = 0; si < g.series.size(); ++si) {
    LegendEntry e;
    e.label = g.series[si];
    e.color = paletteColor(si);
    if (g.bars) {
      e.has_fill = true;
      e.fill = paletteColor(si);
    } else {
      e.has_marker = true;
      e.marker = Marker::kCircle;
    }
    legend.push_back(e);
  }
  if (any_invalid) legend.push_back(invalidEntry("\xe2\x9c\x97 invalid", g.bars));
  c.drawLegend(ax, legend, LegendPos::kOutsideRight);
  if (any_invalid && !g.invalid_note.empty())
    c.drawText(area.x, H - 28.0, g.invalid_note, 15.0, Color{0.3, 0.3, 0.3, 1});
  c.write(path);
}

void drawSweepChart(const std::string& path, const SweepChart& s) {
  std::vector<const IntervalPoint*> all;
  for (const SweepSeries& ser : s.series) {
    if (ser.points.size() != s.x.size())
      throw std::invalid_argument("drawSweepChart: series '" + ser.label + "' has " + std::to_string(ser.points.size()) +
                                  " points for " + std::to_string(s.x.size()) + " x values (expected one per value)");
    for (const IntervalPoint& p : ser.points) all.push_back(&p);
  }
  const int W = 960, H = 640;
  PlotCanvas c(W, H);
  double lo, hi;
  dataRange(all, false, false, lo, hi);
  if (std::isfinite(s.y_min)) lo = s.y_min;
  if (std::isfinite(s.y_max)) hi = s.y_max;
  double x0 = s.x.empty() ? 0.0 : s.x.front(), x1 = s.x.empty() ? 1.0 : s.x.back();
  if (x1 <= x0) x1 = x0 + 1.0;
  const double xpad = 0.04 * (x1 - x0);
  const PixelRect area{105.0, 95.0, W - 105.0 - 30.0, H - 95.0 - 80.0};
  const Axes ax(area, x0 - xpad, x1 + xpad, lo, hi);
  c.drawTitle(s.title, s.caption);
  AxisOptions opt;
  opt.x_label = s.x_label;
  opt.y_label = s.y_label;
  c.drawAxes(ax, opt);
  const Marker markers[] = {Marker::kCircle, Marker::kSquare, Marker::kTriangle, Marker::kDiamond};
  std::vector<LegendEntry> legend;
  std::vector<Vec2> drawn;
  bool any_invalid = false;
  for (std::size_t k = 0; k < s.series.size(); ++k) {
    const SweepSeries& ser = s.series[k];
    const Color col = paletteColor(k);
    // The 95% band: upper ends left to right, lower ends back, over each run of defined points.
    std::vector<Vec2> upper, lower, line;
    auto flush = [&] {
      if (upper.size() >= 2) {
        std::vector<Vec2> poly = upper;
        poly.insert(poly.end(), lower.rbegin(), lower.rend());
        c.fillPolygon(ax, poly, Color{col.r, col.g, col.b, 0.18});
      }
      if (line.size() >= 2) c.drawPolyline(ax, line, LineStyle{col, 2.4, k % 2 == 1});
      upper.clear(), lower.clear(), line.clear();
    };
    std::size_t n_min = 0, n_max = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const IntervalPoint& p = ser.points[i];
      if (!std::isfinite(p.value)) {
        flush();
        continue;
      }
      n_min = n_min == 0 ? p.n : std::min(n_min, p.n);
      n_max = std::max(n_max, p.n);
      line.push_back({s.x[i], p.value});
      if (std::isfinite(p.lo) && std::isfinite(p.hi)) {
        upper.push_back({s.x[i], p.hi});
        lower.push_back({s.x[i], p.lo});
      }
      drawn.push_back({s.x[i], p.value});
    }
    flush();
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const IntervalPoint& p = ser.points[i];
      if (!std::isfinite(p.value)) continue;
      any_invalid = any_invalid || p.invalid;
      if (p.invalid)
        c.drawMarker(ax, {s.x[i], p.value}, Marker::kCross, 12.0, roles::kInvalid, roles::kInvalid, 2.0);
      else
        c.drawMarker(ax, {s.x[i], p.value}, markers[k % 4], 10.0, col, colors::kBlack, 1.0);
    }
    LegendEntry e;
    e.label = ser.label + " (n=" + (n_min == n_max ? std::to_string(n_max) : std::to_string(n_min) + "-" +
                                                                                  std::to_string(n_max)) + " per value)";
    e.color = col;
    e.line_width_px = 2.4;
    e.dashed = k % 2 == 1;
    e.has_marker = true;
    e.marker = markers[k % 4];
    legend.push_back(e);
  }
  if (any_invalid) legend.push_back(invalidEntry("\xe2\x9c\x97 no valid run", false));
  c.drawLegend(ax, legend, LegendPos::kBest, drawn);
  c.write(path);
}

}  // namespace swarmform::report
