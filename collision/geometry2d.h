#pragma once
// Exact 2D narrow-phase helpers shared by the world, the rasteriser and the geometry builders.
// Internal to collision/ (no FCL here either); other folders should use world.h.
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "core/vec2.h"

namespace swarmform::collision::geom {

struct SignedResult {
  double distance = 0.0;  // signed: negative inside
  core::Vec2 point;             // nearest boundary point
};

// Closest point to p on the segment a-b.
core::Vec2 closestOnSegment(core::Vec2 a, core::Vec2 b, core::Vec2 p);
// Distance between segments a-b and c-d (0 when they intersect).
double segmentSegmentDistance(core::Vec2 a, core::Vec2 b, core::Vec2 c, core::Vec2 d);
// True when the closed segments a-b and c-d share a point.
bool segmentsIntersect(core::Vec2 a, core::Vec2 b, core::Vec2 c, core::Vec2 d);

SignedResult pointSigned(core::Vec2 p, const Circle& c);
// Polygon: CCW convex.
SignedResult pointSigned(core::Vec2 p, const std::vector<core::Vec2>& poly);

// Signed clearance between the segment a-b and a piece: the distance when disjoint, 0 when they only
// touch, negative when the segment enters the piece's interior (for a point piece: when it passes
// through the point, 0). The swept disc of radius r is free of the piece iff the value >= r.
double segmentSigned(core::Vec2 a, core::Vec2 b, const Circle& c);
double segmentSigned(core::Vec2 a, core::Vec2 b, const std::vector<core::Vec2>& poly);

// Rasterisation test: does the piece come within `inflation` of the closed axis-aligned square
// [x0,x1]x[y0,y1]? For inflation == 0 this means the interiors overlap (a point obstacle counts
// when it lies in the closed square).
bool squareWithin(double x0, double y0, double x1, double y1, const Circle& c, double inflation);
bool squareWithin(double x0, double y0, double x1, double y1, const std::vector<core::Vec2>& poly, double inflation);

// Twice the signed area (positive for CCW).
double signedArea2(const std::vector<core::Vec2>& ring);
// True when the closed ring has two non-adjacent edges that intersect (or adjacent edges that overlap).
bool selfIntersects(const std::vector<core::Vec2>& ring);
// Removes consecutive duplicate vertices (and a closing vertex equal to the first).
void dropRepeats(std::vector<core::Vec2>& ring);
// Validates a convex polygon and makes it CCW; throws std::invalid_argument with a readable message.
void normalizeConvex(std::vector<core::Vec2>& poly);
bool isConvexCcw(const std::vector<core::Vec2>& poly);

}  // namespace swarmform::collision::geom
