#pragma once
// How far from the map a scenario may reach (issue 32). FCL's bounding-volume tree squares
// coordinates, so an obstacle near |x| = 1e154 overflowed to inf and crashed it; no sane world is
// anywhere near that. Every position a scenario gives (obstacle geometry, waypoints, trajectory rows,
// the placement and a placement file's rows) must lie in the map bounds grown by a margin, and
// speeds, lengths and trajectory times are capped too, all checked at load, before the world exists.
#include <cstddef>
#include <string>
#include <vector>

#include "collision/obstacle.h"
#include "core/vec2.h"

namespace swarmform::sim {

inline constexpr double kMaxMapCoordinate = 1e9;     // m: |map.bounds[i]|
inline constexpr double kMinReachMargin = 1000.0;    // m: the margin is at least this
inline constexpr double kMaxSpeed = 1e6;             // m/s: any speed (agents' v_max, obstacles' motions, noise)
inline constexpr double kMaxTrajectoryTime = 1e9;    // s: |t| of a trajectory row
inline constexpr double kMaxTrajectoryTheta = 1e6;   // rad: |theta| of a trajectory row

// The margin around `map`: max(its larger side, kMinReachMargin).
double reachMargin(const core::Bounds& map);
// The map bounds grown by reachMargin on every side: where every position must lie.
core::Bounds reachRegion(const core::Bounds& map);

// The larger side of reachRegion(map): the cap on every length (radii, ranges, noise, spacing).
double reachSpan(const core::Bounds& map);

// "" when `map` is acceptable (each |bound| <= kMaxMapCoordinate), else what is wrong.
std::string mapBoundsProblem(const core::Bounds& map);

// A position, speed or time of one obstacle that is out of range.
struct ReachProblem {
  std::string file;  // where it was written: empty for the scenario, else a trajectory file
  int line = 0;      // its line in that file (trajectory rows), 0 when unknown
  std::string what;  // "obstacles[2] vertex (-1e+200, 4) is 1e+200 m outside the map ..."
};
// The first problem of `o` (named by its `label`) against `map`; empty `what` when there is none.
ReachProblem obstacleReachProblem(const collision::Obstacle& o, const std::string& label, const core::Bounds& map);

// "" when p lies in reachRegion(map), else "<what> (x, y) is far outside the map ...".
std::string pointReachProblem(core::Vec2 p, const std::string& what, const core::Bounds& map);

// The expected-part of the messages: "positions within D m of map.bounds [..] (docs/reliability.md)".
std::string reachExpected(const core::Bounds& map);

}  // namespace swarmform::sim
