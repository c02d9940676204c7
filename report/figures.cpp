#include "report/figures.h"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <future>
#include <limits>

#include "core/csv.h"
#include "report/plot.h"

namespace swarmform::report {

using core::Bounds;
using core::Vec2;

namespace {

// Map figure layout: the map on the left, a column on the right for the legend (and the zoom inset).
constexpr PixelRect kMapArea{95.0, 95.0, 760.0, 810.0};

void grow(Bounds& b, bool& any, Vec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  if (!any) {
    b = {p.x, p.y, p.x, p.y};
    any = true;
    return;
  }
  b.min_x = std::min(b.min_x, p.x);
  b.min_y = std::min(b.min_y, p.y);
  b.max_x = std::max(b.max_x, p.x);
  b.max_y = std::max(b.max_y, p.y);
}

Bounds effectiveBounds(const FigureData& d) {
  if (d.bounds.width() > 0.0 && d.bounds.height() > 0.0) return d.bounds;
  Bounds b;
  bool any = false;
  for (const auto& o : d.obstacles) {
    for (const auto& c : o.circles) {
      grow(b, any, c.center - Vec2{c.radius, c.radius});
      grow(b, any, c.center + Vec2{c.radius, c.radius});
    }
    for (const auto& p : o.convex_pieces)
      for (const auto& v : p.vertices) grow(b, any, v);
    for (const auto& r : o.outline)
      for (const auto& v : r) grow(b, any, v);
  }
  for (const auto& v : d.path) grow(b, any, v);
  if (d.has_start) grow(b, any, d.start);
  if (d.has_goal) grow(b, any, d.goal);
  for (const auto& t : d.trajectories)
    for (const auto& v : t) grow(b, any, v);
  for (const auto& v : d.final_positions) grow(b, any, v);
  for (const auto& c : d.shape_cells)
    for (const auto& v : c) grow(b, any, v);
  for (const auto& o : d.dynamic_obstacles) {
    for (const auto& c : o.shape.circles) {
      grow(b, any, c.center - Vec2{c.radius, c.radius});
      grow(b, any, c.center + Vec2{c.radius, c.radius});
    }
    for (const auto& p : o.shape.convex_pieces)
      for (const auto& v : p.vertices) grow(b, any, v);
    for (const auto& v : o.track) grow(b, any, v);
  }
  if (!any) return {0.0, 0.0, 1.0, 1.0};
  const double m = 0.05 * std::max({b.width(), b.height(), 1.0});
  return {b.min_x - m, b.min_y - m, b.max_x + m, b.max_y + m};
}

Axes mapAxes(const FigureData& d) {
  const Bounds b = effectiveBounds(d);
  return Axes(kMapArea, b.min_x, b.max_x, b.min_y, b.max_y, /*equal_aspect=*/true);
}

double pointSize(const FigureData& d, const Bounds& b) {
  return d.point_obstacle_size > 0.0 ? d.point_obstacle_size : 0.012 * std::max(b.width(), b.height());
}

// Obstacles: convex pieces as one union, discs, point obstacles as squares, outline rings stroked.
void drawObstacles(PlotCanvas& c, const Axes& ax, const FigureData& d, Color fill, Color edge) {
  const Bounds b = effectiveBounds(d);
  const double half = pointSize(d, b) / 2.0;
  std::vector<std::vector<Vec2>> pieces;
  for (const auto& o : d.obstacles) {
    for (const auto& p : o.convex_pieces) pieces.push_back(p.vertices);
    for (const auto& ci : o.circles) {
      if (ci.radius <= 0.0) {
        const Vec2 m = ci.center;
        pieces.push_back(
            {{m.x - half, m.y - half}, {m.x + half, m.y - half}, {m.x + half, m.y + half}, {m.x - half, m.y + half}});
      }
    }
  }
  c.fillPolygons(ax, pieces, fill);
  for (const auto& o : d.obstacles) {
    for (const auto& ci : o.circles)
      if (ci.radius > 0.0) c.fillDisc(ax, ci.center, ci.radius, fill, edge, 1.0);
    for (const auto& ring : o.outline) {
      if (ring.size() < 2) continue;
      std::vector<Vec2> closed = ring;
      closed.push_back(ring.front());
      c.drawPolyline(ax, closed, LineStyle{edge, 1.2, false});
    }
  }
}

// A dynamic obstacle drawn like a static one: known, not moving, there at the end (a door that appeared).
bool drawnPlain(const FigureData::DynamicObstacle& o) { return o.known && !o.moves && o.present_at_end; }

bool hasObstacles(const FigureData& d) {
  for (const auto& o : d.obstacles)
    if (!o.circles.empty() || !o.convex_pieces.empty() || !o.outline.empty()) return true;
  for (const auto& o : d.dynamic_obstacles)
    if (drawnPlain(o)) return true;
  return false;
}

// The edge of an obstacle as closed rings: its outline rings when it has them, else its convex pieces,
// and its circles as 48-gons (a point obstacle as a square of side `point`).
std::vector<std::vector<Vec2>> edgeRings(const collision::Obstacle& o, double point) {
  std::vector<std::vector<Vec2>> rings = o.outline;
  if (rings.empty())
    for (const auto& p : o.convex_pieces) rings.push_back(p.vertices);
  for (const auto& c : o.circles) {
    std::vector<Vec2> ring;
    if (c.radius <= 0.0) {
      const double h = point / 2.0;
      ring = {{c.center.x - h, c.center.y - h}, {c.center.x + h, c.center.y - h}, {c.center.x + h, c.center.y + h},
              {c.center.x - h, c.center.y + h}};
    } else {
      for (int k = 0; k < 48; ++k) {
        const double a = 2.0 * M_PI * k / 48.0;
        ring.push_back(c.center + Vec2{c.radius * std::cos(a), c.radius * std::sin(a)});
      }
    }
    rings.push_back(ring);
  }
  for (auto& r : rings)
    if (!r.empty()) r.push_back(r.front());
  return rings;
}

// The colours of a map figure's obstacles.
struct ObstacleColors {
  Color fill, edge;
  Color moving_fill, track;
};
const ObstacleColors kPathFigureObstacles{Color{0.08, 0.08, 0.08, 1.0}, colors::kBlack, Color{0.93, 0.55, 0.10, 1.0},
                                          Color{0.60, 0.33, 0.02, 0.9}};
const ObstacleColors kTrajectoryFigureObstacles{Color{0.85, 0.12, 0.10, 1.0}, Color{0.5, 0.0, 0.0, 1.0},
                                                Color{0.55, 0.25, 0.70, 1.0}, Color{0.35, 0.12, 0.45, 0.9}};
const Color kUnknownFill{0.55, 0.55, 0.55, 0.30};
const Color kDiscoveryColor{0.80, 0.05, 0.70, 1.0};

// The dynamic obstacles (FigureData::dynamic_obstacles): each moving one's track (a thin line) and the
// obstacle at its final pose; one gone at the end as a dashed outline at its last pose; an unknown one
// lightly filled with a dashed outline, and a diamond where the agent that discovered it was. With
// `legend`, appends the entries for what was drawn (nothing for a static run).
void drawDynamicObstacles(PlotCanvas& c, const Axes& ax, const FigureData& d, const ObstacleColors& col,
                          std::vector<LegendEntry>* legend) {
  if (d.dynamic_obstacles.empty()) return;
  const double point = pointSize(d, effectiveBounds(d));
  bool tracks = false, moving = false, gone = false, unknown = false;
  for (const auto& o : d.dynamic_obstacles) {
    if (o.moves && o.track.size() >= 2) {
      c.drawPolyline(ax, o.track, LineStyle{col.track, 1.0, false});
      tracks = true;
    }
  }
  for (const auto& o : d.dynamic_obstacles) {
    const std::vector<std::vector<Vec2>> rings = edgeRings(o.shape, point);
    if (!o.present_at_end) {
      for (const auto& r : rings) c.drawPolyline(ax, r, LineStyle{col.edge, 1.4, true});
      gone = true;
      continue;
    }
    if (!o.known) {
      for (const auto& r : rings) c.fillPolygon(ax, r, kUnknownFill);
      for (const auto& r : rings) c.drawPolyline(ax, r, LineStyle{col.edge, 1.6, true});
      unknown = true;
      continue;
    }
    if (o.moves) {
      for (const auto& r : rings) c.fillPolygon(ax, r, col.moving_fill, col.edge, 1.0);
      moving = true;
      continue;
    }
    FigureData one;
    one.bounds = d.bounds;
    one.point_obstacle_size = point;
    one.obstacles = {o.shape};
    drawObstacles(c, ax, one, col.fill, col.edge);
  }
  for (const auto& o : d.dynamic_obstacles)
    if (o.discovered_s) c.drawMarker(ax, o.discovered_at, Marker::kDiamond, 13.0, kDiscoveryColor, colors::kBlack, 1.0);
  if (!legend) return;
  if (moving)
    legend->push_back({.label = "moving obstacle (at the end)", .color = col.moving_fill, .has_fill = true,
                       .fill = col.moving_fill});
  if (tracks) legend->push_back({.label = "moving obstacle's track", .color = col.track, .line_width_px = 1.0});
  if (gone)
    legend->push_back({.label = "gone at the end (last pose)", .color = col.edge, .line_width_px = 1.4, .dashed = true});
  if (unknown)
    legend->push_back({.label = "unknown obstacle", .color = col.edge, .line_width_px = 1.6, .dashed = true,
                       .has_fill = true, .fill = kUnknownFill});
  for (const auto& o : d.dynamic_obstacles) {
    if (!o.discovered_s) continue;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s discovered at %.2f s", o.shape.name.empty() ? "obstacle" : o.shape.name.c_str(),
                  *o.discovered_s);
    legend->push_back({.label = buf, .color = kDiscoveryColor, .has_marker = true, .marker = Marker::kDiamond,
                       .marker_px = 11.0});
  }
}

double pathLength(const std::vector<Vec2>& p) {
  double s = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) s += core::distance(p[i - 1], p[i]);
  return s;
}

std::string fmt(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}
std::string fmt2(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string withTitle(const std::string& head, const std::string& title) {
  return title.empty() ? head : head + ": " + title;
}

// Evenly spread indices: all of them when n <= k, else k of them including the first and last.
std::vector<std::size_t> spread(std::size_t n, std::size_t k) {
  std::vector<std::size_t> idx;
  if (n <= k) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t j = 0; j < k; ++j) idx.push_back(j * (n - 1) / (k - 1));
  return idx;
}

std::vector<Vec2> decimate(const std::vector<Vec2>& t, std::size_t k) {
  if (t.size() <= k) return t;
  std::vector<Vec2> out;
  out.reserve(k);
  for (std::size_t i : spread(t.size(), k)) out.push_back(t[i]);
  return out;
}

const LineStyle kPathStyle{colors::kBlue, 2.8, false};
const LineStyle kEarlierPathStyle{Color{0.45, 0.62, 1.0, 0.55}, 1.4, false};

// Metrics figure, top panel: time range from the samples, rates on [-0.03, 1.05] so 0 and 1 stay
// clear of the frame.
Axes metricsRateAxes(const FigureData& d) {
  double t0 = 0.0, t1 = 1.0;
  if (!d.t.empty()) {
    t0 = std::numeric_limits<double>::infinity();
    t1 = -t0;
    for (double v : d.t) {
      if (std::isfinite(v)) {
        t0 = std::min(t0, v);
        t1 = std::max(t1, v);
      }
    }
    if (!(t1 > t0)) {
      t0 = std::isfinite(t0) ? t0 : 0.0;
      t1 = t0 + 1.0;
    }
  }
  const double left = 110.0, right = 40.0;
  return Axes(PixelRect{left, 100.0, kMetricsFigureWidth - left - right, 390.0}, t0, t1, -0.03, 1.05);
}

}  // namespace

Vec2 mapFigurePixel(const FigureData& data, Vec2 p) { return mapAxes(data).toPixel(p); }
Vec2 metricsFigurePixel(const FigureData& data, double t, double rate) {
  return metricsRateAxes(data).toPixel({t, rate});
}

void drawPathFigure(const FigureData& d, const std::string& png_path) {
  PlotCanvas c(kMapFigureWidth, kMapFigureHeight);
  const Axes ax = mapAxes(d);
  c.drawTitle(withTitle("Global path", d.title), d.subtitle);
  AxisOptions opt;
  opt.x_label = "x (m)";
  opt.y_label = "y (m)";
  c.drawAxes(ax, opt);
  const Color obstacle_fill{0.08, 0.08, 0.08, 1.0};
  drawObstacles(c, ax, d, obstacle_fill, colors::kBlack);
  std::vector<LegendEntry> legend;
  if (hasObstacles(d))
    legend.push_back({.label = "obstacles", .color = obstacle_fill, .has_fill = true, .fill = obstacle_fill});
  drawDynamicObstacles(c, ax, d, kPathFigureObstacles, &legend);
  for (const auto& p : d.earlier_paths) c.drawPolyline(ax, p, kEarlierPathStyle);
  if (!d.earlier_paths.empty())
    legend.push_back({.label = fmt("earlier plans (%.0f)", double(d.earlier_paths.size())),
                      .color = kEarlierPathStyle.color,
                      .line_width_px = kEarlierPathStyle.width_px});
  if (d.path.size() >= 2) {
    c.drawPolyline(ax, d.path, kPathStyle);
    for (const Vec2& v : d.path) c.drawMarker(ax, v, Marker::kCircle, 6.0, colors::kBlue, colors::kWhite, 0.8);
    legend.push_back({.label = (d.path_label.empty() ? std::string("planned path") : d.path_label) +
                                   fmt(" (%.1f m)", pathLength(d.path)),
                      .color = colors::kBlue,
                      .line_width_px = kPathStyle.width_px});
  } else {
    c.drawText(ax.area().x + ax.area().w / 2.0, ax.area().y + 30.0, "no path", 22.0, colors::kRed, TextAlign::kCenter,
               0.0, true);
  }
  if (d.has_start) {
    c.drawMarker(ax, d.start, Marker::kCircle, 16.0, colors::kGreen, colors::kBlack, 1.2);
    legend.push_back({.label = fmt2("start (%g, %g)", d.start.x, d.start.y),
                      .color = colors::kGreen,
                      .has_marker = true,
                      .marker_px = 14.0});
  }
  if (d.has_goal) {
    c.drawMarker(ax, d.goal, Marker::kCircle, 16.0, colors::kRed, colors::kBlack, 1.2);
    legend.push_back({.label = fmt2("goal (%g, %g)", d.goal.x, d.goal.y),
                      .color = colors::kRed,
                      .has_marker = true,
                      .marker_px = 14.0});
  }
  c.drawLegend(ax, legend, LegendPos::kOutsideRight);
  c.write(png_path);
}

void drawTrajectoriesFigure(const FigureData& d, const std::string& png_path) {
  PlotCanvas c(kMapFigureWidth, kMapFigureHeight);
  const Axes ax = mapAxes(d);
  c.drawTitle(withTitle("Agent trajectories and final formation", d.title), d.subtitle);
  AxisOptions opt;
  opt.x_label = "x (m)";
  opt.y_label = "y (m)";
  c.drawAxes(ax, opt);

  const Color cell_fill{0.80, 0.80, 0.80, 1.0};
  const Color obstacle_fill{0.85, 0.12, 0.10, 1.0};
  const Color path_color{0.12, 0.12, 0.20, 1.0};
  std::vector<std::vector<Vec2>> cells;
  cells.reserve(d.shape_cells.size());
  for (const auto& q : d.shape_cells) cells.push_back({q[0], q[1], q[2], q[3]});
  c.fillPolygons(ax, cells, cell_fill);
  drawObstacles(c, ax, d, obstacle_fill, Color{0.5, 0.0, 0.0, 1.0});
  std::vector<LegendEntry> dynamic_legend;
  drawDynamicObstacles(c, ax, d, kTrajectoryFigureObstacles, &dynamic_legend);
  const LineStyle path_style{path_color, 1.8, true};
  const LineStyle earlier_style{Color{path_color.r, path_color.g, path_color.b, 0.35}, 1.0, true};

  const std::size_t n_traj = d.trajectories.size();
  const std::vector<std::size_t> drawn = spread(n_traj, kMaxDrawnTrajectories);
  const double traj_width = n_traj > 100 ? 0.7 : 1.4;
  for (std::size_t i : drawn) {
    Color col = distinctColor(i, n_traj);
    col.a = n_traj > 100 ? 0.6 : 0.9;
    c.drawPolyline(ax, decimate(d.trajectories[i], kMaxTrajectoryPoints), LineStyle{col, traj_width, false});
  }

  const std::size_t n_fin = d.final_positions.size();
  const bool discs = n_fin <= kMaxDiscAgents;
  auto drawFinal = [&](const Axes& a) {
    if (discs) {
      for (std::size_t i = 0; i < n_fin; ++i) {
        const Color col = distinctColor(i, std::max(n_fin, n_traj));
        c.fillDisc(a, d.final_positions[i], d.body_radius, col, colors::kBlack, 0.8);
      }
    } else {
      const double r = std::clamp(d.body_radius * a.scaleX(), 0.6, 3.0);
      c.drawDots(a, d.final_positions, r, Color{0.1, 0.1, 0.1, 0.8});
    }
  };
  // The path on top of the trajectories, so one can judge how closely the swarm followed it.
  for (const auto& p : d.earlier_paths) c.drawPolyline(ax, p, earlier_style);
  if (d.path.size() >= 2) c.drawPolyline(ax, d.path, path_style);
  drawFinal(ax);
  if (d.has_start) c.drawMarker(ax, d.start, Marker::kCircle, 12.0, colors::kGreen, colors::kBlack, 1.0);
  if (d.has_goal) c.drawMarker(ax, d.goal, Marker::kCross, 12.0, colors::kBlack, colors::kBlack, 2.0);

  std::vector<LegendEntry> legend;
  if (hasObstacles(d))
    legend.push_back({.label = "obstacles", .color = obstacle_fill, .has_fill = true, .fill = obstacle_fill});
  legend.insert(legend.end(), dynamic_legend.begin(), dynamic_legend.end());
  if (!d.earlier_paths.empty())
    legend.push_back({.label = fmt("earlier plans (%.0f)", double(d.earlier_paths.size())),
                      .color = earlier_style.color,
                      .line_width_px = earlier_style.width_px,
                      .dashed = true});
  if (d.path.size() >= 2)
    legend.push_back({.label = d.path_label.empty() ? std::string("planned path") : d.path_label,
                      .color = path_color,
                      .line_width_px = 1.6,
                      .dashed = true});
  if (!cells.empty())
    legend.push_back({.label = "target shape cells", .color = cell_fill, .has_fill = true, .fill = cell_fill});
  if (n_traj > 0) {
    const std::string lab = drawn.size() < n_traj
                                ? fmt2("trajectories (%.0f of %.0f)", double(drawn.size()), double(n_traj))
                                : fmt("trajectories (%.0f agents)", double(n_traj));
    legend.push_back({.label = lab, .color = distinctColor(0, n_traj), .line_width_px = 1.6});
  }
  if (n_fin > 0)
    legend.push_back(
        {.label = "final positions", .color = Color{0.3, 0.3, 0.3, 1}, .has_marker = true, .marker_px = 10.0});
  if (d.has_start) legend.push_back({.label = "start", .color = colors::kGreen, .has_marker = true, .marker_px = 11.0});
  if (d.has_goal)
    legend.push_back(
        {.label = "goal", .color = colors::kBlack, .has_marker = true, .marker = Marker::kCross, .marker_px = 11.0});
  c.drawLegend(ax, legend, LegendPos::kOutsideRight);

  // Zoom inset on the final formation, when it is small on the map.
  Bounds z;
  bool any = false;
  for (const auto& q : d.shape_cells)
    for (const auto& v : q) grow(z, any, v);
  if (discs)
    for (const auto& v : d.final_positions) grow(z, any, v);
  const Bounds mb = effectiveBounds(d);
  if (any && std::max(z.width(), z.height()) < 0.4 * std::max(mb.width(), mb.height())) {
    const double side = std::max({z.width(), z.height(), 4.0 * d.body_radius, 1e-3}) * 1.12;
    const Vec2 mid{(z.min_x + z.max_x) / 2.0, (z.min_y + z.max_y) / 2.0};
    const Bounds zb{mid.x - side / 2, mid.y - side / 2, mid.x + side / 2, mid.y + side / 2};
    const double ix = kMapArea.x + kMapArea.w + 75.0;
    const double iw = kMapFigureWidth - ix - 20.0;
    const double iy = ax.area().y + ax.area().h - iw - 45.0;
    if (iw > 120.0 && iy > 340.0) {
      const Axes inset(PixelRect{ix, iy, iw, iw}, zb.min_x, zb.max_x, zb.min_y, zb.max_y, true);
      c.drawText(ix + iw / 2.0, iy - 16.0, "final formation (zoom)", 16.0, colors::kBlack, TextAlign::kCenter, 0.0,
                 true);
      AxisOptions io;
      io.x_ticks = 4;
      io.y_ticks = 4;
      io.grid = false;
      c.drawAxes(inset, io);
      c.fillPolygons(inset, cells, cell_fill);
      drawObstacles(c, inset, d, obstacle_fill, Color{0.5, 0.0, 0.0, 1.0});
      drawDynamicObstacles(c, inset, d, kTrajectoryFigureObstacles, nullptr);
      drawFinal(inset);
      // Mark the zoomed region on the map.
      c.drawPolyline(ax,
                     {{zb.min_x, zb.min_y},
                      {zb.max_x, zb.min_y},
                      {zb.max_x, zb.max_y},
                      {zb.min_x, zb.max_y},
                      {zb.min_x, zb.min_y}},
                     LineStyle{Color{0.35, 0.35, 0.35, 1.0}, 1.0, true});
    }
  }
  c.write(png_path);
}

std::optional<double> figureCrossing95(const FigureData& d, std::size_t metric) {
  if (metric >= sim::kStepMetricCount) return std::nullopt;
  if (d.crossings_given) return d.crossing95[metric];
  const std::vector<double>& ys = d.series[metric];
  const std::size_t m = std::min(d.t.size(), ys.size());
  for (std::size_t i = 0; i < m; ++i)
    if (ys[i] >= 0.95) return d.t[i];
  return std::nullopt;
}

std::string rateLegendLabel(const FigureData& d, std::size_t metric) {
  const std::optional<double> tc = figureCrossing95(d, metric);
  return std::string(sim::stepMetrics()[metric].label) + " rate" +
         (tc ? fmt(" (>= 0.95 at %.2f s)", *tc) : std::string(" (never >= 0.95)"));
}

void drawMetricsFigure(const FigureData& d, const std::string& png_path) {
  PlotCanvas c(kMetricsFigureWidth, kMetricsFigureHeight);
  c.drawTitle(withTitle("Formation metrics over time", d.title), d.subtitle);
  const std::size_t n = d.t.size();
  const Axes top = metricsRateAxes(d);
  const double t0 = top.x0(), t1 = top.x1();
  const Axes bottom(PixelRect{top.area().x, 590.0, top.area().w, 300.0}, t0, t1, 0.0, 1.0);

  // The panels' metrics in table order; colours follow that order over both panels.
  const auto& table = sim::stepMetrics();
  std::vector<std::size_t> rates, scaled;
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (table[k].panel == sim::Panel::kRates) rates.push_back(k);
    if (table[k].panel == sim::Panel::kOwnScale) scaled.push_back(k);
  }
  std::vector<std::string> rate_labels;
  for (std::size_t k : rates) rate_labels.push_back(table[k].label);

  AxisOptions to;
  to.y_label = core::joined(rate_labels, " / ") + " rate";
  to.y_ticks = 6;
  to.x_ticks = 9;
  c.drawAxes(top, to);
  c.drawPolyline(top, {{t0, 0.95}, {t1, 0.95}}, LineStyle{Color{0.55, 0.55, 0.55, 1.0}, 1.0, true});
  c.drawText(top.area().x + top.area().w - 6.0, top.toPixelY(0.95) + 12.0, "0.95", 14.0, Color{0.4, 0.4, 0.4, 1.0},
             TextAlign::kRight);

  auto series = [&](const std::vector<double>& ys) {
    std::vector<Vec2> pts;
    const std::size_t m = std::min(n, ys.size());
    pts.reserve(m);
    for (std::size_t i = 0; i < m; ++i) pts.push_back({d.t[i], ys[i]});
    return pts;
  };
  // Rates alternate solid and dashed lines, so two that coincide stay distinguishable.
  std::vector<std::vector<Vec2>> rate_pts;
  for (std::size_t j = 0; j < rates.size(); ++j) rate_pts.push_back(series(d.series[rates[j]]));
  // Thin verticals where each rate first reaches 0.95 (the t_cover95 / t_enter95 of summary.json).
  for (std::size_t j = 0; j < rates.size(); ++j) {
    const Color col = paletteColor(j);
    if (const std::optional<double> tc = figureCrossing95(d, rates[j]))
      c.drawPolyline(top, {{*tc, -0.03}, {*tc, 0.95}}, LineStyle{Color{col.r, col.g, col.b, 0.7}, 1.0, true});
  }
  for (std::size_t j = 0; j < rates.size(); ++j)
    c.drawPolyline(top, rate_pts[j], LineStyle{paletteColor(j), 2.6, j % 2 == 1});
  std::vector<LegendEntry> legend;
  for (std::size_t j = 0; j < rates.size(); ++j)
    if (!rate_pts[j].empty())
      legend.push_back({.label = rateLegendLabel(d, rates[j]),
                        .color = paletteColor(j),
                        .line_width_px = 2.6,
                        .dashed = j % 2 == 1});
  std::vector<Vec2> avoid;
  for (const auto& pts : rate_pts) avoid.insert(avoid.end(), pts.begin(), pts.end());
  c.drawLegend(top, legend, LegendPos::kBest, avoid);

  // The bottom panel: metrics on their own scale (uniformity's, m^2, is unrelated to the rates').
  std::vector<std::vector<Vec2>> scaled_pts;
  for (std::size_t k : scaled) scaled_pts.push_back(series(d.series[k]));
  double umax = 0.0;
  for (const auto& pts : scaled_pts)
    for (const Vec2& p : pts)
      if (std::isfinite(p.y)) umax = std::max(umax, p.y);
  double ulo = 0.0, uhi = umax > 0.0 ? umax * 1.05 : 1.0;
  niceRange(ulo, uhi, 6);
  const Axes ub(bottom.area(), t0, t1, ulo, uhi);
  std::vector<std::string> scaled_labels;
  for (std::size_t k : scaled) scaled_labels.push_back(table[k].label);
  AxisOptions bo;
  bo.x_label = "time t (s)";
  bo.y_label = core::joined(scaled_labels, " / ");
  if (!scaled.empty() && table[scaled.front()].unit[0] != '\0')
    bo.y_label += std::string(" (") + table[scaled.front()].unit + ")";
  bo.x_ticks = 9;
  c.drawAxes(ub, bo);
  std::vector<LegendEntry> scaled_legend;
  std::vector<Vec2> scaled_avoid;
  for (std::size_t j = 0; j < scaled.size(); ++j) {
    const sim::StepMetricInfo& m = table[scaled[j]];
    const Color col = paletteColor(rates.size() + j);
    const std::vector<Vec2>& pts = scaled_pts[j];
    c.drawPolyline(ub, pts, LineStyle{col, 2.4, false});
    if (pts.empty()) continue;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s, %s is better (final %.3g%s%s)", m.label,
                  m.better == sim::Better::kLower ? "lower" : "higher", pts.back().y, m.unit[0] ? " " : "", m.unit);
    scaled_legend.push_back({.label = buf, .color = col, .line_width_px = 2.4});
    scaled_avoid.insert(scaled_avoid.end(), pts.begin(), pts.end());
  }
  if (!scaled_legend.empty()) c.drawLegend(ub, scaled_legend, LegendPos::kBest, scaled_avoid);
  if (n == 0) {
    c.drawText(top.area().x + top.area().w / 2.0, top.area().y + top.area().h / 2.0, "no metric samples", 22.0,
               colors::kGray, TextAlign::kCenter);
  }
  c.write(png_path);
}

void drawRunFigures(const FigureData& data, const std::string& dir, const std::vector<std::string>& formats,
                    int threads) {
  const std::string base = dir.empty() ? std::string(".") : dir;
  const std::string stem = base + (base.back() == '/' ? "" : "/");
  for (const std::string& format : formats) {
    if (std::find(kFigureFormats.begin(), kFigureFormats.end(), format) == kFigureFormats.end())
      throw std::invalid_argument("unknown figure format '" + format + "' (expected png, svg or pdf)");
    const std::string ext = "." + format;
    const std::function<void()> draws[] = {
        [&] { drawPathFigure(data, stem + "fig_path" + ext); },
        [&] { drawTrajectoriesFigure(data, stem + "fig_trajectories" + ext); },
        [&] { drawMetricsFigure(data, stem + "fig_metrics" + ext); },
    };
    if (threads <= 1) {
      for (const auto& draw : draws) draw();
      continue;
    }
    // The figures share nothing but the const data: each draws on its own surface and writes its own
    // file. Every figure is waited for; the first failure (in figure order) is rethrown.
    std::future<void> side[2] = {std::async(std::launch::async, draws[0]), std::async(std::launch::async, draws[1])};
    std::exception_ptr failure[3];
    try {
      draws[2]();
    } catch (...) {
      failure[2] = std::current_exception();
    }
    for (int k = 0; k < 2; ++k) {
      try {
        side[k].get();
      } catch (...) {
        failure[k] = std::current_exception();
      }
    }
    for (const std::exception_ptr& f : failure)
      if (f) std::rethrow_exception(f);
  }
}

}  // namespace swarmform::report
