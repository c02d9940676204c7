#include "collision/motion.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>

#include "collision/entry_reader.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/param_spec.h"
#include "core/parse_number.h"
#include "core/text_input.h"

namespace swarmform::collision {

using core::InputError;
using core::Vec2;

namespace {

// Position and velocity of x0 + v t reflected into [lo, hi] (a triangle wave of period 2 (hi - lo)).
void bounce1d(double x0, double v, double t, double lo, double hi, double& x, double& vx) {
  const double len = hi - lo;
  if (!(len > 0.0)) {
    x = x0 + v * t;
    vx = v;
    return;
  }
  const double period = 2.0 * len;
  double u = std::fmod(x0 - lo + v * t, period);
  if (u < 0.0) u += period;
  if (u <= len) {
    x = lo + u;
    vx = v;
  } else {
    x = lo + period - u;
    vx = -v;
  }
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

Pose poseAt(const Motion& m, double t) {
  Pose p;
  p.present = t >= m.appear && t < m.disappear;
  switch (m.kind) {
    case Motion::Kind::kNone:
      break;
    case Motion::Kind::kVelocity: {
      const core::Bounds& b = m.bounce;
      const bool box = b.max_x > b.min_x && b.max_y > b.min_y;
      double x = m.anchor.x + m.velocity.x * t, y = m.anchor.y + m.velocity.y * t;
      double vx = m.velocity.x, vy = m.velocity.y;
      if (box) {
        bounce1d(m.anchor.x, m.velocity.x, t, b.min_x + m.half_extent.x, b.max_x - m.half_extent.x, x, vx);
        bounce1d(m.anchor.y, m.velocity.y, t, b.min_y + m.half_extent.y, b.max_y - m.half_extent.y, y, vy);
      }
      p.offset = Vec2{x, y} - m.anchor;
      p.velocity = {vx, vy};
      break;
    }
    case Motion::Kind::kWaypoints: {
      std::vector<Vec2> loop;
      loop.reserve(m.waypoints.size() + 1);
      loop.push_back(m.anchor);
      loop.insert(loop.end(), m.waypoints.begin(), m.waypoints.end());
      double total = 0.0;
      for (std::size_t i = 0; i < loop.size(); ++i) total += distance(loop[i], loop[(i + 1) % loop.size()]);
      if (!(total > 0.0) || !(m.speed > 0.0)) break;
      double s = std::fmod(std::max(0.0, t) * m.speed, total);
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec2 a = loop[i], c = loop[(i + 1) % loop.size()];
        const double len = distance(a, c);
        if (s <= len && len > 0.0) {
          const Vec2 dir = (c - a) * (1.0 / len);
          p.offset = a + dir * s - m.anchor;
          p.velocity = t >= 0.0 ? dir * m.speed : Vec2{};
          break;
        }
        s -= len;
      }
      break;
    }
    case Motion::Kind::kTrajectory: {
      const auto& S = m.samples;
      if (S.empty()) break;
      TrajectorySample q = S.front();
      if (t >= S.back().t) {
        q = S.back();
      } else if (t > S.front().t) {
        const auto it = std::upper_bound(S.begin(), S.end(), t,
                                         [](double v, const TrajectorySample& a) { return v < a.t; });
        const TrajectorySample& b = *it;
        const TrajectorySample& a = *(it - 1);
        const double f = (t - a.t) / (b.t - a.t);
        q = {t, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * (b.theta - a.theta), a.line};
        p.velocity = {(b.x - a.x) / (b.t - a.t), (b.y - a.y) / (b.t - a.t)};
      }
      p.offset = Vec2{q.x, q.y} - m.anchor;
      p.theta = q.theta;
      break;
    }
  }
  return p;
}

// Faster than any vehicle a swarm shares a map with; positions stay finite for any run length.
constexpr double kMaxObstacleSpeed = 1e5;  // m/s

Motion parseMotion(const EntryReader& e) {
  if (!e.isMapping()) e.fail("", "motion is not a mapping", "motion: {velocity: [vx, vy]} or {waypoints: ..., speed: s} or {trajectory: file.csv}, with optional appear/disappear");
  e.checkKeys({"velocity", "waypoints", "speed", "trajectory", "appear", "disappear"});
  Motion m;
  int kinds = 0;
  if (e.has("velocity")) {
    m.kind = Motion::Kind::kVelocity;
    m.velocity = e.point("velocity");
    // Finite is not enough: 1.7e308 m/s leaves every double after one step.
    if (!(std::hypot(m.velocity.x, m.velocity.y) <= kMaxObstacleSpeed))
      e.fail("velocity", "motion 'velocity' is faster than " + core::messageNumber(kMaxObstacleSpeed) + " m/s",
             "a velocity [vx, vy] in m/s below " + core::messageNumber(kMaxObstacleSpeed));
    ++kinds;
  }
  if (e.has("waypoints")) {
    m.kind = Motion::Kind::kWaypoints;
    m.waypoints = e.points("waypoints");
    if (m.waypoints.empty()) e.fail("waypoints", "motion 'waypoints' is empty", "at least one [x, y]");
    if (!e.has("speed")) e.fail("waypoints", "motion 'waypoints' needs 'speed'", "speed: a number > 0 (m/s)");
    m.speed = e.number("speed");
    if (!(m.speed > 0.0))
      e.fail("speed", "motion 'speed' " + *e.scalar("speed") + " is not positive", "a number > 0 (m/s)");
    if (!(m.speed <= kMaxObstacleSpeed))
      e.fail("speed", "motion 'speed' " + *e.scalar("speed") + " is faster than " +
                          core::messageNumber(kMaxObstacleSpeed) + " m/s",
             "a number > 0 (m/s) below " + core::messageNumber(kMaxObstacleSpeed));
    ++kinds;
  } else if (e.has("speed")) {
    e.fail("speed", "motion 'speed' without 'waypoints'", "waypoints: [[x, y], ...] with speed");
  }
  if (e.has("trajectory")) {
    m.kind = Motion::Kind::kTrajectory;
    const std::string path = e.resolve(e.text("trajectory"));
    try {
      m.samples = loadTrajectoryCsv(path);
    } catch (const InputError& err) {
      // A problem with the file as a whole: say which scenario line named it.
      if (err.line() > 0 || err.file() != path) throw;
      throw InputError(path, 0,
                       err.problem() + " (referenced from " + e.source().file + ":" + std::to_string(e.line("trajectory")) +
                           ")",
                       err.expected());
    }
    m.trajectory_file = path;
    ++kinds;
  }
  if (kinds > 1)
    e.fail("", "motion has more than one of 'velocity', 'waypoints', 'trajectory'", "exactly one of them (or none, with appear/disappear)");
  m.appear = e.number("appear", m.appear);
  m.disappear = e.number("disappear", m.disappear);
  if (!(m.appear < m.disappear))
    e.fail("disappear", "motion 'disappear' " + *e.scalar("disappear") + " is not after 'appear' " + *e.scalar("appear"),
           "disappear > appear (s)");
  if (kinds == 0 && !m.timed())
    e.fail("", "motion is empty", "one of velocity, waypoints (with speed), trajectory, appear, disappear");
  return m;
}

std::vector<TrajectorySample> parseTrajectoryCsv(std::istream& in, const std::string& file) {
  std::vector<TrajectorySample> out;
  std::string raw;
  int line = 0;
  bool first_row = true;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trimmed(raw);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(s);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(trimmed(f));
    if (!s.empty() && s.back() == ',') fields.push_back("");
    if (first_row && fields.size() == 4 && fields[0] == "t" && fields[1] == "x" && fields[2] == "y" &&
        fields[3] == "theta") {
      first_row = false;
      continue;
    }
    first_row = false;
    if (fields.size() != 4)
      throw InputError(file, line, "trajectory row has " + std::to_string(fields.size()) + " fields",
                       "4 fields: t,x,y,theta");
    double v[4];
    static const char* const kNames[4] = {"t", "x", "y", "theta"};
    for (int i = 0; i < 4; ++i)
      if (!core::parseFiniteNumber(fields[i], v[i]))
        throw InputError(file, line, std::string("trajectory field ") + kNames[i] + " '" + fields[i] + "' is not a number",
                         "a finite number");
    if (!out.empty() && !(v[0] > out.back().t))
      throw InputError(file, line,
                       "trajectory time " + fields[0] + " is not after the previous row's " +
                           std::to_string(out.back().t),
                       "t strictly increasing");
    out.push_back({v[0], v[1], v[2], v[3], line});
    if (out.size() > 10'000'000) throw InputError(file, line, "trajectory has more than 10000000 rows");
  }
  if (out.empty()) throw InputError(file, line, "trajectory has no rows", "rows t,x,y,theta");
  return out;
}

std::vector<TrajectorySample> loadTrajectoryCsv(const std::string& path) {
  core::checkInputFile(path, "the trajectory file", core::kMaxDataFileBytes);
  std::istringstream in(core::readTextInput(path, "trajectory file", "a CSV file of rows t,x,y,theta"));
  return parseTrajectoryCsv(in, path);
}

}  // namespace swarmform::collision
