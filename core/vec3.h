#pragma once
// A plain 3D vector and box, the 3D counterparts of core/vec2.h (SI units: metres). A separate small
// type rather than a template over Vec2: every 2D caller, and so every 2D output byte, stays as it is
// (docs/3d.md, "How 3D is built").
#include <cmath>

#include "core/vec2.h"

namespace swarmform::core {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  // A plane point at height z.
  constexpr Vec3(Vec2 p, double z_) : x(p.x), y(p.y), z(z_) {}

  constexpr Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3& operator+=(Vec3 o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(Vec3 o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr bool operator==(const Vec3&) const = default;

  constexpr double dot(Vec3 o) const { return x * o.x + y * o.y + z * o.z; }
  constexpr Vec3 cross(Vec3 o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  constexpr double squaredNorm() const { return x * x + y * y + z * z; }
  double norm() const { return std::sqrt(squaredNorm()); }
  // Unit vector; the zero vector stays zero (no NaN from 0/0).
  Vec3 normalized() const {
    const double n = norm();
    return n > 0.0 ? Vec3{x / n, y / n, z / n} : Vec3{};
  }
  constexpr Vec2 xy() const { return {x, y}; }
};

constexpr Vec3 operator*(double s, Vec3 v) { return v * s; }
inline double distance(Vec3 a, Vec3 b) { return (a - b).norm(); }

// An axis-aligned box of space (the bounds of a 3D map).
struct Bounds3 {
  double min_x = 0.0, min_y = 0.0, min_z = 0.0, max_x = 0.0, max_y = 0.0, max_z = 0.0;
  constexpr Bounds xy() const { return {min_x, min_y, max_x, max_y}; }
  constexpr bool contains(Vec3 p) const {
    return p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y && p.z >= min_z && p.z <= max_z;
  }
};

}  // namespace swarmform::core
