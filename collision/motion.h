#pragma once
// Moving obstacles (issue 14): a motion moves an obstacle's whole geometry rigidly over time.
// Kinds: constant velocity bouncing at the map edge, a closed waypoint loop at a speed, a trajectory
// of (t, x, y, theta) samples interpolated linearly, and for any of them (or none) an appear and a
// disappear time (a door that closes appears at its time). Positions are those of the obstacle's
// anchor, the centre of its bounding box as written; theta turns the geometry about the anchor.
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "core/vec2.h"

namespace swarmform::collision {

class EntryReader;

struct TrajectorySample {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // rad
  int line = 0;        // the row's line in its file, for messages (0: made in code)
};

struct Motion {
  enum class Kind { kNone, kVelocity, kWaypoints, kTrajectory };
  Kind kind = Kind::kNone;
  core::Vec2 velocity;                  // kVelocity, m/s
  std::vector<core::Vec2> waypoints;    // kWaypoints: the loop anchor -> w0 -> ... -> anchor
  double speed = 0.0;                   // kWaypoints, m/s
  std::vector<TrajectorySample> samples;  // kTrajectory, t strictly increasing
  std::string trajectory_file;            // kTrajectory: where the samples came from (messages)
  double appear = -std::numeric_limits<double>::infinity();     // s: absent before
  double disappear = std::numeric_limits<double>::infinity();   // s: absent from then on
  // Set when the obstacle is known: its anchor and half size, and the box the anchor bounces in.
  core::Vec2 anchor;
  core::Vec2 half_extent;
  core::Bounds bounce;  // kVelocity: the map bounds (an empty box: no bounce)

  bool moves() const { return kind != Kind::kNone; }
  bool timed() const { return appear > -std::numeric_limits<double>::infinity() || disappear < std::numeric_limits<double>::infinity(); }
  bool active() const { return moves() || timed(); }
};

// Where the motion puts the obstacle at time t: an offset of its anchor from the written position,
// a rotation about the anchor, whether it is there at all, and its velocity (m/s) then.
struct Pose {
  core::Vec2 offset;
  double theta = 0.0;
  bool present = true;
  core::Vec2 velocity;
};
Pose poseAt(const Motion& motion, double t);

// The `motion:` mapping of an obstacle entry: velocity: [vx, vy] | waypoints: [[x, y], ...] with
// speed: s | trajectory: file.csv, plus appear: t and disappear: t. One-line InputErrors naming the
// key (unknown keys, two kinds at once, speed <= 0, appear >= disappear, a bad trajectory file).
Motion parseMotion(const EntryReader& motion);

// A trajectory file: CSV rows `t,x,y,theta` (an optional header row `t,x,y,theta`, blank lines and
// lines starting with '#' skipped), t strictly increasing. InputError "file:line: ..." otherwise.
std::vector<TrajectorySample> parseTrajectoryCsv(std::istream& in, const std::string& file);
std::vector<TrajectorySample> loadTrajectoryCsv(const std::string& path);

}  // namespace swarmform::collision
