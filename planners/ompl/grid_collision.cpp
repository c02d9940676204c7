#include "planners/ompl/grid_collision.h"

#include <algorithm>
#include <cmath>

namespace swarmform::ompl_planners {

using collision::OccupancyGrid;
using core::Vec2;

namespace {

double pointBoxDistance(Vec2 p, Vec2 lo, Vec2 hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return std::sqrt(dx * dx + dy * dy);
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + d * t);
}

// Liang-Barsky: does the closed segment meet the closed box?
bool segmentHitsBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double p0[2] = {a.x, a.y};
  const double l[2] = {lo.x, lo.y};
  const double h[2] = {hi.x, hi.y};
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0.0) {
      if (p0[i] < l[i] || p0[i] > h[i]) return false;
      continue;
    }
    double ta = (l[i] - p0[i]) / d[i];
    double tb = (h[i] - p0[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Calls visit(cx, cy) for every cell whose closed square the segment (in cell units) touches, column by
// column; stops and returns false as soon as visit returns false. Columns/rows are clamped to
// [lo_clamp, hi_clamp] ranges so a far-away point cannot make the loop huge (cells out there are
// blocked anyway and the caller sees them through the clamped border).
template <class Visit>
bool forEachTouchedCell(Vec2 ua, Vec2 ub, int max_x, int max_y, Visit visit) {
  const double x0 = std::min(ua.x, ub.x), x1 = std::max(ua.x, ub.x);
  const double fx0 = std::floor(x0);
  long col_begin = static_cast<long>(fx0) - (x0 == fx0 ? 1 : 0);
  long col_end = static_cast<long>(std::floor(x1));
  col_begin = std::clamp<long>(col_begin, -1, max_x + 1);
  col_end = std::clamp<long>(col_end, -1, max_x + 1);
  const double dx = ub.x - ua.x, dy = ub.y - ua.y;
  for (long cx = col_begin; cx <= col_end; ++cx) {
    const double xl = std::max(x0, static_cast<double>(cx));
    const double xh = std::min(x1, static_cast<double>(cx + 1));
    if (xl > xh) continue;
    double ylo, yhi;
    if (dx == 0.0) {
      ylo = std::min(ua.y, ub.y);
      yhi = std::max(ua.y, ub.y);
    } else {
      const double ya = ua.y + (xl - ua.x) * dy / dx;
      const double yb = ua.y + (xh - ua.x) * dy / dx;
      ylo = std::min(ya, yb);
      yhi = std::max(ya, yb);
    }
    const double fy0 = std::floor(ylo);
    long row_begin = static_cast<long>(fy0) - (ylo == fy0 ? 1 : 0);
    long row_end = static_cast<long>(std::floor(yhi));
    row_begin = std::clamp<long>(row_begin, -1, max_y + 1);
    row_end = std::clamp<long>(row_end, -1, max_y + 1);
    for (long cy = row_begin; cy <= row_end; ++cy)
      if (!visit(static_cast<int>(cx), static_cast<int>(cy))) return false;
  }
  return true;
}

}  // namespace

double segmentBoxDistance(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  if (segmentHitsBox(a, b, lo, hi)) return 0.0;
  // Disjoint convex sets: the minimum is attained at a segment endpoint or at a box corner.
  double d = std::min(pointBoxDistance(a, lo, hi), pointBoxDistance(b, lo, hi));
  const Vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (const Vec2& c : corners) d = std::min(d, pointSegmentDistance(c, a, b));
  return d;
}

bool gridSegmentFree(const OccupancyGrid& grid, Vec2 a, Vec2 b, double clearance) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution > 0.0)) return false;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return false;
  const double res = grid.resolution;
  const Vec2 ua = (a - grid.origin) / res, ub = (b - grid.origin) / res;
  const double r = std::max(0.0, clearance) / res;
  if (r == 0.0) {
    return forEachTouchedCell(ua, ub, grid.width, grid.height, [&](int cx, int cy) { return !grid.isBlocked(cx, cy); });
  }
  const int k = static_cast<int>(std::ceil(r));
  // A blocked square within r of the segment lies within k cells of a cell the segment touches.
  return forEachTouchedCell(ua, ub, grid.width, grid.height, [&](int cx, int cy) {
    for (int ny = cy - k; ny <= cy + k; ++ny)
      for (int nx = cx - k; nx <= cx + k; ++nx) {
        if (!grid.isBlocked(nx, ny)) continue;
        const Vec2 lo{static_cast<double>(nx), static_cast<double>(ny)};
        if (segmentBoxDistance(ua, ub, lo, lo + Vec2{1.0, 1.0}) < r) return false;
      }
    return true;
  });
}

bool gridDiscFree(const OccupancyGrid& grid, Vec2 p, double clearance) {
  return gridSegmentFree(grid, p, p, clearance);
}

}  // namespace swarmform::ompl_planners
