// A geometry plugin: `arc_wall`, a wall of some width along a circular arc (a curved barrier or a
// round room with a door). Its keys are declared once; the registry checks their kinds, ranges and
// presence before the builder runs, so the builder only checks what a range cannot say.
#include <cmath>
#include <numbers>

#include "collision/geometry_registry.h"
#include "sim/plugin.h"

namespace {

using swarmform::core::ParamKind;
using swarmform::core::ParamSpec;
using swarmform::core::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTurn = 2.0 * std::numbers::pi;

Vec2 onCircle(Vec2 c, double r, double a) { return {c.x + r * std::cos(a), c.y + r * std::sin(a)}; }

void buildArcWall(const swarmform::collision::EntryReader& entry, std::vector<swarmform::collision::Obstacle>& out) {
  const Vec2 c = entry.point("center");
  const double r = entry.number("radius");
  const double w = entry.number("width", 0.5);
  const double from = entry.number("from", 0.0), to = entry.number("to", std::numbers::pi);
  if (!(to > from)) entry.fail("to", "to must be larger than from", "from < to (rad, counter-clockwise)");
  // The arc as chords of at most 5 degrees: each piece is the convex quadrilateral between the inner
  // and the outer chord (the outer chord cuts the true outer circle by at most r (1 - cos 2.5 deg)).
  const double inner = std::max(0.0, r - 0.5 * w), outer = r + 0.5 * w;
  const int n = std::max(1, static_cast<int>(std::ceil((to - from) / (std::numbers::pi / 36.0))));
  swarmform::collision::Obstacle ob;
  std::vector<Vec2> ring_out, ring_in;
  for (int k = 0; k <= n; ++k) {
    const double a = from + (to - from) * k / n;
    ring_out.push_back(onCircle(c, outer, a));
    ring_in.push_back(onCircle(c, inner, a));
  }
  for (int k = 0; k < n; ++k) {
    swarmform::collision::ConvexPolygon piece;
    piece.vertices = {ring_in[k], ring_out[k], ring_out[k + 1], ring_in[k + 1]};  // counter-clockwise
    if (inner == 0.0) piece.vertices = {ring_in[k], ring_out[k], ring_out[k + 1]};  // a fan around the centre
    ob.convex_pieces.push_back(std::move(piece));
  }
  // One outline ring for the figures: the outer arc, then the inner arc back.
  std::vector<Vec2> outline = ring_out;
  for (int k = n; k >= 0; --k)
    if (inner > 0.0 || k == 0) outline.push_back(ring_in[k]);
  ob.outline.push_back(std::move(outline));
  out.push_back(std::move(ob));
}

ParamSpec real(const char* name, const char* def, double lo, double hi, bool lo_open, const char* unit,
               const char* what) {
  ParamSpec p{name, ParamKind::kReal, def, lo, hi, {}, what, unit};
  p.min_exclusive = lo_open;
  return p;
}

}  // namespace

SWARMFORM_PLUGIN(registries) {
  registries.geometries.add(
      {"arc_wall",
       "example plugin: a wall of a given width along a circular arc (chords of <= 5 degrees)",
       {ParamSpec{"center", ParamKind::kPoint, "", 0, 0, {}, "centre of the arc", "m"},
        real("radius", "", 0.0, kInf, true, "m", "radius of the wall's centre line"),
        real("width", "0.5", 0.0, kInf, true, "m", "wall thickness"),
        real("from", "0", -kTurn, kTurn, false, "rad", "where the arc starts, counter-clockwise from +x"),
        real("to", "3.14159265", -kTurn, kTurn, false, "rad", "where it ends (> from)")},
       &buildArcWall});
  return 0;
}
