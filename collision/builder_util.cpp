#include "collision/builder_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "collision/geometry2d.h"

namespace swarmform::collision::build {

using core::AlphaRule;
using core::GrayImage;
using core::GrayRule;
using core::readImageFile;
using core::Vec2;

core::ParamSpec key(std::string name, core::ParamKind kind, std::string default_value, std::string unit,
                    std::string description) {
  core::ParamSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.default_value = std::move(default_value);
  p.unit = std::move(unit);
  p.description = std::move(description);
  return p;
}

core::ParamSpec realKey(std::string name, std::string default_value, double lo, double hi, std::string unit,
                        std::string description, bool lo_exclusive) {
  core::ParamSpec p =
      key(std::move(name), core::ParamKind::kReal, std::move(default_value), std::move(unit), std::move(description));
  p.min = lo;
  p.max = hi;
  p.min_exclusive = lo_exclusive;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Polygons

namespace {

bool pointInRing(Vec2 p, const std::vector<Vec2>& ring) {
  bool in = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

void checkRing(std::vector<Vec2>& ring, const std::string& what) {
  for (const Vec2& v : ring)
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      throw std::invalid_argument(what + " has a vertex that is not a finite number");
  geom::dropRepeats(ring);
  if (ring.size() < 3)
    throw std::invalid_argument(what + " has " + std::to_string(ring.size()) + " distinct vertices (needs at least 3)");
  if (geom::selfIntersects(ring)) throw std::invalid_argument(what + " is self-intersecting");
  if (!(std::abs(geom::signedArea2(ring)) > 0.0)) throw std::invalid_argument(what + " has zero area");
}

bool ringsCross(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (geom::segmentsIntersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}

double yAt(Vec2 a, Vec2 b, double x) {
  if (x == a.x) return a.y;
  if (x == b.x) return b.y;
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

// Drops repeated and collinear vertices of a CCW ring.
std::vector<Vec2> simplify(std::vector<Vec2> ring) {
  geom::dropRepeats(ring);
  bool changed = true;
  while (changed && ring.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() > 3; ++i) {
      const Vec2 p = ring[(i + ring.size() - 1) % ring.size()], c = ring[i], n = ring[(i + 1) % ring.size()];
      const Vec2 e1 = c - p, e2 = n - c;
      if (std::abs(e1.cross(e2)) <= 1e-14 * e1.norm() * e2.norm() && e1.dot(e2) > 0.0) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  return ring;
}

struct OpenPiece {
  std::vector<Vec2> bottom, top;  // left to right
  double y_lo, y_hi;              // right side at the current slab boundary
  bool open = true;
};

std::vector<Vec2> ringOf(const OpenPiece& p) {
  std::vector<Vec2> ring = p.bottom;
  for (auto it = p.top.rbegin(); it != p.top.rend(); ++it) ring.push_back(*it);
  return simplify(ring);
}

}  // namespace

void validatePolygon(const std::vector<Vec2>& outer_in, const std::vector<std::vector<Vec2>>& holes_in) {
  std::vector<Vec2> outer = outer_in;
  checkRing(outer, "outer ring");
  std::vector<std::vector<Vec2>> holes = holes_in;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const std::string what = "hole " + std::to_string(h);
    checkRing(holes[h], what);
    if (ringsCross(outer, holes[h])) throw std::invalid_argument(what + " touches or crosses the outer ring");
    if (!pointInRing(holes[h][0], outer)) throw std::invalid_argument(what + " lies outside the outer ring");
    for (std::size_t k = 0; k < h; ++k) {
      if (ringsCross(holes[k], holes[h]))
        throw std::invalid_argument(what + " touches or crosses hole " + std::to_string(k));
      if (pointInRing(holes[h][0], holes[k]) || pointInRing(holes[k][0], holes[h]))
        throw std::invalid_argument(what + " and hole " + std::to_string(k) + " are nested");
    }
  }
}

std::vector<ConvexPolygon> decomposePolygon(const std::vector<Vec2>& outer_in,
                                            const std::vector<std::vector<Vec2>>& holes_in) {
  validatePolygon(outer_in, holes_in);
  std::vector<Vec2> outer = outer_in;
  geom::dropRepeats(outer);
  if (holes_in.empty()) {
    std::vector<Vec2> ccw = outer;
    if (geom::signedArea2(ccw) < 0.0) std::reverse(ccw.begin(), ccw.end());
    ccw = simplify(ccw);
    if (geom::isConvexCcw(ccw)) return {ConvexPolygon{ccw}};
  }
  // Vertical slab decomposition: between consecutive vertex x-coordinates the polygon (even-odd
  // over all rings) is a stack of trapezoids; neighbouring trapezoids merge while convex.
  struct Edge {
    Vec2 a, b;
  };
  std::vector<Edge> edges;
  std::vector<double> xs;
  auto addRing = [&](std::vector<Vec2> ring) {
    geom::dropRepeats(ring);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      xs.push_back(a.x);
      if (a.x == b.x) continue;
      if (a.x > b.x) std::swap(a, b);
      edges.push_back({a, b});
    }
  };
  addRing(outer);
  for (const auto& h : holes_in) addRing(h);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

  std::vector<OpenPiece> pieces;
  std::vector<std::size_t> open;  // indices of pieces open at the previous boundary
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double xa = xs[k], xb = xs[k + 1], xm = 0.5 * (xa + xb);
    struct Cut {
      double ya, yb, ym;
    };
    std::vector<Cut> cuts;
    for (const Edge& e : edges)
      if (e.a.x <= xa && e.b.x >= xb) cuts.push_back({yAt(e.a, e.b, xa), yAt(e.a, e.b, xb), yAt(e.a, e.b, xm)});
    std::sort(cuts.begin(), cuts.end(), [](const Cut& l, const Cut& r) { return l.ym < r.ym; });
    if (cuts.size() % 2 != 0) throw std::invalid_argument("polygon is not simple (odd crossing count)");
    std::vector<std::size_t> next_open;
    for (std::size_t c = 0; c + 1 < cuts.size(); c += 2) {
      const Cut lo = cuts[c], hi = cuts[c + 1];
      bool merged = false;
      if (lo.ya < hi.ya) {
        for (std::size_t oi : open) {
          OpenPiece& p = pieces[oi];
          if (!p.open || p.y_lo != lo.ya || p.y_hi != hi.ya) continue;
          OpenPiece trial = p;
          trial.bottom.push_back({xb, lo.yb});
          trial.top.push_back({xb, hi.yb});
          const std::vector<Vec2> ring = ringOf(trial);
          if (ring.size() >= 3 && geom::isConvexCcw(ring)) {
            p.bottom = std::move(trial.bottom);
            p.top = std::move(trial.top);
            p.y_lo = lo.yb;
            p.y_hi = hi.yb;
            p.open = false;  // consumed for this slab; reopened below
            next_open.push_back(oi);
            merged = true;
          }
          break;
        }
      }
      if (!merged) {
        OpenPiece p;
        p.bottom = {{xa, lo.ya}, {xb, lo.yb}};
        p.top = {{xa, hi.ya}, {xb, hi.yb}};
        p.y_lo = lo.yb;
        p.y_hi = hi.yb;
        p.open = false;
        pieces.push_back(std::move(p));
        next_open.push_back(pieces.size() - 1);
      }
    }
    for (std::size_t oi : next_open) pieces[oi].open = pieces[oi].y_lo < pieces[oi].y_hi;
    open = std::move(next_open);
  }
  std::vector<ConvexPolygon> out;
  for (const OpenPiece& p : pieces) {
    std::vector<Vec2> ring = ringOf(p);
    if (ring.size() < 3 || !(geom::signedArea2(ring) > 0.0)) continue;  // a sliver of zero area
    out.push_back({std::move(ring)});
  }
  if (out.empty()) throw std::invalid_argument("polygon has zero area");
  return out;
}

void thickPolyline(const std::vector<Vec2>& pts_in, double width, Obstacle& out) {
  if (!std::isfinite(width) || !(width > 0.0)) throw std::invalid_argument("width must be a finite number > 0");
  std::vector<Vec2> pts;
  for (const Vec2& v : pts_in) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw std::invalid_argument("a point is not a finite number");
    if (pts.empty() || !(pts.back() == v)) pts.push_back(v);
  }
  if (pts.size() < 2) throw std::invalid_argument("needs at least 2 distinct points");
  const double h = 0.5 * width;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], b = pts[i + 1];
    const Vec2 u = (b - a).normalized();
    const Vec2 n{-u.y * h, u.x * h};
    ConvexPolygon quad{{a - n, b - n, b + n, a + n}};
    out.outline.push_back(quad.vertices);
    out.convex_pieces.push_back(std::move(quad));
    if (i > 0) out.circles.push_back({a, h});
  }
}

// ---------------------------------------------------------------------------------------------
// Rasters

std::vector<CellRect> mergeCells(const std::vector<std::uint8_t>& occ, int w, int h) {
  std::vector<std::uint8_t> used(occ.size(), 0);
  auto free = [&](int c, int r) {
    const std::size_t i = static_cast<std::size_t>(r) * w + c;
    return occ[i] && !used[i];
  };
  std::vector<CellRect> rects;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!free(c, r)) continue;
      int c1 = c;
      while (c1 < w && free(c1, r)) ++c1;
      int r1 = r + 1;
      while (r1 < h) {
        bool all = true;
        for (int x = c; x < c1 && all; ++x) all = free(x, r1);
        if (!all) break;
        ++r1;
      }
      for (int y = r; y < r1; ++y)
        for (int x = c; x < c1; ++x) used[static_cast<std::size_t>(y) * w + x] = 1;
      rects.push_back({c, r, c1, r1});
    }
  }
  return rects;
}

std::vector<CellRing> cellBoundaryRings(const std::vector<std::uint8_t>& occ, int w, int h) {
  // Directed unit edges between an occupied cell and a free one (or the raster's edge), interior on
  // the left, in lattice coordinates x = col, y = h - row (y up). Cells touching only at a corner
  // are in one 8-connected component, so a chain never leaves its component.
  struct Edge {
    std::int64_t from, to;
    std::size_t cell;
  };
  const std::int64_t stride = static_cast<std::int64_t>(w) + 1;
  auto key = [stride](std::int64_t x, std::int64_t y) { return y * stride + x; };
  auto occupied = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < w && r < h && occ[static_cast<std::size_t>(r) * w + c] != 0;
  };
  std::vector<Edge> edges;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!occupied(c, r)) continue;
      const std::size_t cell = static_cast<std::size_t>(r) * w + c;
      const std::int64_t x0 = c, x1 = c + 1, y0 = h - 1 - r, y1 = h - r;
      if (!occupied(c, r + 1)) edges.push_back({key(x0, y0), key(x1, y0), cell});  // bottom, +x
      if (!occupied(c + 1, r)) edges.push_back({key(x1, y0), key(x1, y1), cell});  // right, +y
      if (!occupied(c, r - 1)) edges.push_back({key(x1, y1), key(x0, y1), cell});  // top, -x
      if (!occupied(c - 1, r)) edges.push_back({key(x0, y1), key(x0, y0), cell});  // left, -y
    }
  // Edges by start vertex (sorted), each used once.
  std::vector<std::size_t> order(edges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return edges[a].from != edges[b].from ? edges[a].from < edges[b].from : a < b;
  });
  std::vector<std::uint8_t> used(edges.size(), 0);
  auto nextFrom = [&](std::int64_t vertex) -> std::size_t {
    auto it = std::lower_bound(order.begin(), order.end(), vertex,
                               [&](std::size_t e, std::int64_t v) { return edges[e].from < v; });
    for (; it != order.end() && edges[*it].from == vertex; ++it)
      if (!used[*it]) return *it;
    return edges.size();
  };
  std::vector<CellRing> rings;
  for (std::size_t first : order) {
    if (used[first]) continue;
    CellRing ring;
    ring.cell = edges[first].cell;
    std::size_t e = first;
    while (e < edges.size() && !used[e]) {
      used[e] = 1;
      ring.corners.push_back({static_cast<int>(edges[e].from % stride), static_cast<int>(edges[e].from / stride)});
      e = nextFrom(edges[e].to);
    }
    // Keep only the corners where the direction changes.
    std::vector<CellCorner> kept;
    const std::size_t n = ring.corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const CellCorner a = ring.corners[(i + n - 1) % n], b = ring.corners[i], c = ring.corners[(i + 1) % n];
      const long cross = static_cast<long>(b.x - a.x) * (c.y - b.y) - static_cast<long>(b.y - a.y) * (c.x - b.x);
      if (cross != 0) kept.push_back(b);
    }
    ring.corners = std::move(kept);
    if (ring.corners.size() >= 4) rings.push_back(std::move(ring));
  }
  return rings;
}

void rasterObstacles(const std::vector<std::uint8_t>& occ, int w, int h, double res, Vec2 origin, double yaw,
                     const std::string& type, const std::string& name, std::vector<Obstacle>& out) {
  // 8-connected component labels.
  std::vector<int> label(occ.size(), -1);
  int components = 0;
  std::vector<int> stack;
  for (int start = 0; start < w * h; ++start) {
    if (!occ[start] || label[start] >= 0) continue;
    label[start] = components;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int cx = i % w, cy = i / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int j = ny * w + nx;
          if (occ[j] && label[j] < 0) {
            label[j] = components;
            stack.push_back(j);
          }
        }
    }
    ++components;
  }
  std::vector<Obstacle> obs(static_cast<std::size_t>(components));
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto world = [&](double lx, double ly) { return Vec2{origin.x + c * lx - s * ly, origin.y + s * lx + c * ly}; };
  for (const CellRect& r : mergeCells(occ, w, h)) {
    Obstacle& ob = obs[static_cast<std::size_t>(label[static_cast<std::size_t>(r.row0) * w + r.col0])];
    const double x0 = r.col0 * res, x1 = r.col1 * res, y0 = (h - r.row1) * res, y1 = (h - r.row0) * res;
    ob.convex_pieces.push_back({{world(x0, y0), world(x1, y0), world(x1, y1), world(x0, y1)}});
  }
  // The figures draw each component's outline: the boundary of its cells' union (outer rings and
  // holes), not the merged rectangles, which would show a seam between every two of them.
  for (const CellRing& ring : cellBoundaryRings(occ, w, h)) {
    std::vector<Vec2> pts;
    for (const CellCorner& k : ring.corners) pts.push_back(world(k.x * res, k.y * res));
    obs[static_cast<std::size_t>(label[ring.cell])].outline.push_back(std::move(pts));
  }
  for (int k = 0; k < components; ++k) {
    obs[k].type = type;
    obs[k].name = name + "#" + std::to_string(k);
    out.push_back(std::move(obs[k]));
  }
}

Pose3 readPose(const EntryReader& entry, const std::string& origin_key) {
  Pose3 pose;
  if (entry.has(origin_key)) pose.position = entry.point3(origin_key);
  if (entry.has("rpy")) {
    const core::Vec3 r = entry.point3("rpy");
    pose.rpy = {r.x, r.y, r.z};
  }
  return pose;
}

void pushSolid(Solid solid, std::vector<Obstacle>& out) {
  Obstacle ob;
  ob.solids.push_back(std::move(solid));
  out.push_back(std::move(ob));
}

GrayImage readGrayImage(const std::string& path) {
  return readImageFile(path, {GrayRule::kMeanRgb, AlphaRule::kIgnore});
}

}  // namespace swarmform::collision::build
