#include "collision/geometry2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace swarmform::collision::geom {

using core::Vec2;

namespace {

// Orientation of c relative to a->b: > 0 left, < 0 right, 0 collinear.
double orient(Vec2 a, Vec2 b, Vec2 c) { return (b - a).cross(c - a); }

bool onSegment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// Projections of a polygon on an axis.
void project(const std::vector<Vec2>& poly, Vec2 axis, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Vec2& v : poly) {
    const double s = v.dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

// Separating-axis test between two convex polygons. strict = true: true when the interiors overlap;
// strict = false: true when the closed sets intersect.
bool satOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, bool strict) {
  for (const auto* poly : {&a, &b}) {
    const std::size_t n = poly->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = (*poly)[(i + 1) % n] - (*poly)[i];
      const Vec2 axis{e.y, -e.x};
      double alo, ahi, blo, bhi;
      project(a, axis, alo, ahi);
      project(b, axis, blo, bhi);
      if (strict ? (ahi <= blo || bhi <= alo) : (ahi < blo || bhi < alo)) return false;
    }
  }
  return true;
}

double polygonPolygonDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (satOverlap(a, b, false)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      best = std::min(best, segmentSegmentDistance(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]));
  return best;
}

}  // namespace

Vec2 closestOnSegment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  if (l2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
  return a + d * t;
}

bool segmentsIntersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  const int s1 = sign(d1), s2 = sign(d2), s3 = sign(d3), s4 = sign(d4);
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  if (s1 == 0 && onSegment(c, d, a)) return true;
  if (s2 == 0 && onSegment(c, d, b)) return true;
  if (s3 == 0 && onSegment(a, b, c)) return true;
  if (s4 == 0 && onSegment(a, b, d)) return true;
  return false;
}

double segmentSegmentDistance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({distance(closestOnSegment(c, d, a), a), distance(closestOnSegment(c, d, b), b),
                   distance(closestOnSegment(a, b, c), c), distance(closestOnSegment(a, b, d), d)});
}

SignedResult pointSigned(Vec2 p, const Circle& c) {
  const Vec2 v = p - c.center;
  const double n = v.norm();
  SignedResult r;
  r.distance = n - c.radius;
  // At the centre every boundary point is nearest; pick +x so the answer is deterministic.
  r.point = n > 0.0 ? c.center + v * (c.radius / n) : c.center + Vec2{c.radius, 0.0};
  return r;
}

SignedResult pointSigned(Vec2 p, const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  bool inside = true;
  double best2 = std::numeric_limits<double>::infinity();
  Vec2 best_point;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    if ((b - a).cross(p - a) < 0.0) inside = false;
    const Vec2 q = closestOnSegment(a, b, p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best_point = q;
    }
  }
  const double d = std::sqrt(best2);
  return {inside ? -d : d, best_point};
}

double segmentSigned(Vec2 a, Vec2 b, const Circle& c) {
  return distance(closestOnSegment(a, b, c.center), c.center) - c.radius;
}

double segmentSigned(Vec2 a, Vec2 b, const std::vector<Vec2>& poly) {
  if (a == b) return pointSigned(a, poly).distance;
  // Cyrus-Beck clip of the segment against the polygon's half-planes.
  const std::size_t n = poly.size();
  const Vec2 dir = b - a;
  double t0 = 0.0, t1 = 1.0;
  bool empty = false;
  for (std::size_t i = 0; i < n && !empty; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    const Vec2 nrm{e.y, -e.x};  // outward for CCW
    const double num = nrm.dot(a - poly[i]);
    const double den = nrm.dot(dir);
    if (den == 0.0) {
      if (num > 0.0) empty = true;
    } else {
      const double t = -num / den;
      if (den > 0.0)
        t1 = std::min(t1, t);
      else
        t0 = std::max(t0, t);
      if (t0 > t1) empty = true;
    }
  }
  if (empty) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) best = std::min(best, segmentSegmentDistance(a, b, poly[i], poly[(i + 1) % n]));
    return best;
  }
  // The segment meets the closed polygon; how deep is the middle of the clipped part?
  const Vec2 m = a + dir * (0.5 * (t0 + t1));
  return std::min(0.0, pointSigned(m, poly).distance);
}

bool squareWithin(double x0, double y0, double x1, double y1, const Circle& c, double inflation) {
  const double dx = std::max({x0 - c.center.x, 0.0, c.center.x - x1});
  const double dy = std::max({y0 - c.center.y, 0.0, c.center.y - y1});
  const double d = std::sqrt(dx * dx + dy * dy);
  const double threshold = c.radius + inflation;
  return d < threshold || (threshold == 0.0 && d == 0.0);
}

bool squareWithin(double x0, double y0, double x1, double y1, const std::vector<Vec2>& poly, double inflation) {
  const std::vector<Vec2> sq{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (inflation <= 0.0) return satOverlap(sq, poly, true);
  return polygonPolygonDistance(sq, poly) < inflation;
}

double signedArea2(const std::vector<Vec2>& ring) {
  double s = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) s += ring[i].cross(ring[(i + 1) % n]);
  return s;
}

bool selfIntersects(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    // Adjacent edge folding back on this one.
    const Vec2 c = ring[(i + 2) % n];
    if (orient(a, b, c) == 0.0 && (b - a).dot(c - b) < 0.0) return true;
    const double ax0 = std::min(a.x, b.x), ax1 = std::max(a.x, b.x), ay0 = std::min(a.y, b.y), ay1 = std::max(a.y, b.y);
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing vertex
      const Vec2 p = ring[j], q = ring[(j + 1) % n];
      if (std::max(p.x, q.x) < ax0 || std::min(p.x, q.x) > ax1 || std::max(p.y, q.y) < ay0 || std::min(p.y, q.y) > ay1)
        continue;
      if (segmentsIntersect(a, b, p, q)) return true;
    }
  }
  return false;
}

void dropRepeats(std::vector<Vec2>& ring) {
  std::vector<Vec2> out;
  out.reserve(ring.size());
  for (const Vec2& v : ring)
    if (out.empty() || !(out.back() == v)) out.push_back(v);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  ring = std::move(out);
}

bool isConvexCcw(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  if (n < 3 || signedArea2(poly) <= 0.0) return false;
  double scale = 0.0;
  for (const Vec2& v : poly) scale = std::max({scale, std::abs(v.x), std::abs(v.y)});
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = poly[(i + 1) % n] - poly[i];
    const Vec2 e2 = poly[(i + 2) % n] - poly[(i + 1) % n];
    const double cr = e1.cross(e2);
    // Tolerate collinear vertices up to rounding; a reflex vertex fails.
    if (cr < -1e-12 * std::max(1.0, scale * scale)) return false;
    turning += std::atan2(cr, e1.dot(e2));
  }
  // A star polygon turns 4 pi with every vertex convex; a simple convex polygon turns exactly 2 pi.
  return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

void normalizeConvex(std::vector<Vec2>& poly) {
  for (const Vec2& v : poly)
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      throw std::invalid_argument("polygon vertex is not a finite number");
  dropRepeats(poly);
  if (poly.size() < 3)
    throw std::invalid_argument("polygon has " + std::to_string(poly.size()) + " distinct vertices, needs at least 3");
  const double a2 = signedArea2(poly);
  if (!(std::abs(a2) > 0.0)) throw std::invalid_argument("polygon has zero area");
  if (a2 < 0.0) std::reverse(poly.begin(), poly.end());
  if (!isConvexCcw(poly)) throw std::invalid_argument("polygon piece is not convex");
}

}  // namespace swarmform::collision::geom
