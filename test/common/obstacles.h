#pragma once
// Obstacles written by hand in tests: a circle and an axis-aligned box, as the builders make them.
#include "collision/obstacle.h"

namespace swarmform::test {

inline collision::Obstacle circleObstacle(double x, double y, double r) {
  collision::Obstacle o;
  o.type = "circle";
  o.circles.push_back(collision::Circle{{x, y}, r});
  return o;
}

inline collision::Obstacle boxObstacle(double x0, double y0, double x1, double y1) {
  collision::Obstacle o;
  o.type = "box";
  o.convex_pieces.push_back(collision::ConvexPolygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}});
  return o;
}

}  // namespace swarmform::test
