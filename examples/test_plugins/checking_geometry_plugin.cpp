// A geometry plugin whose builder would report an out-of-range `side` with its own message: the
// registry must check the declared range first, so that message never shows (issue 28).
#include "collision/geometry_registry.h"
#include "sim/plugin.h"

namespace {

using swarmform::core::ParamKind;
using swarmform::core::ParamSpec;
using swarmform::core::Vec2;

void build(const swarmform::collision::EntryReader& entry, std::vector<swarmform::collision::Obstacle>& out) {
  const Vec2 c = entry.point("center");
  const double side = entry.number("side", 1.0);
  if (!(side >= 0.5 && side <= 4.0)) entry.fail("side", "the plugin's own check saw side out of range");
  const double h = 0.5 * side;
  swarmform::collision::Obstacle ob;
  ob.convex_pieces.push_back({{c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}}});
  ob.outline.push_back(ob.convex_pieces.back().vertices);
  out.push_back(std::move(ob));
}

}  // namespace

SWARMFORM_PLUGIN(registries) {
  registries.geometries.add({"checked_square",
                             "test only: an axis-aligned square, side in [0.5, 4]",
                             {ParamSpec{"center", ParamKind::kPoint, "", 0, 0, {}, "centre", "m"},
                              ParamSpec{"side", ParamKind::kReal, "1", 0.5, 4.0, {}, "side length", "m"}},
                             &build});
  return 0;
}
