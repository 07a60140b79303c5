// Small planar helpers shared by every stage.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aif {

constexpr double kPi = std::numbers::pi;

// Wraps an angle to [-pi, pi).
inline double wrap_angle(double a) {
  if (a >= -kPi && a < kPi) return a;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

inline double clip(double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); }

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Planar pose of the robot base.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // heading (rad)
};

}  // namespace aif
