// Rooms and rays that exercise a ray backend: every family, the default room and rooms of
// random rotated boxes; rays from anywhere, from inside boxes, from faces, along faces, at and
// beside vertical edges. Shared by the tests that compare the backends (exact_rays_test.cpp,
// flat_bullet_rays_test.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene.hpp"
#include "aif/world.hpp"

namespace aif::ray_cases {

using RayRng = std::mt19937_64;

inline double uniform(RayRng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline bool coin(RayRng& rng) { return uniform(rng, 0.0, 1.0) < 0.5; }

// A static box as the world builds it (walls included), and the geometry the checks need.
struct Box {
  double cx, cy, hx, hy, yaw;
  Vec2 at(double lx, double ly) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {cx + c * lx - s * ly, cy + s * lx + c * ly};
  }
};

inline std::vector<Box> boxes_of(const Scene& s) {
  const double t = s.wall_thickness, w = s.width, h = s.height;
  std::vector<Box> out{{0.5 * w, -0.5 * t, 0.5 * w + t, 0.5 * t, 0.0},
                       {0.5 * w, h + 0.5 * t, 0.5 * w + t, 0.5 * t, 0.0},
                       {-0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h, 0.0},
                       {w + 0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h, 0.0}};
  for (const Obstacle& o : s.obstacles)
    out.push_back({o.center[0], o.center[1], 0.5 * o.size[0], 0.5 * o.size[1],
                   deg_to_rad(o.yaw_deg)});
  return out;
}

// A room of random rotated boxes, overlapping each other and the walls.
inline Scene rotated_boxes_scene(RayRng& rng, double side) {
  Scene s;
  s.width = side;
  s.height = side * uniform(rng, 0.7, 1.0);
  const int n = 6 + static_cast<int>(uniform(rng, 0.0, 10.0));
  for (int i = 0; i < n; ++i) {
    Obstacle o;
    o.center = {uniform(rng, 0.0, s.width), uniform(rng, 0.0, s.height)};
    o.size = {uniform(rng, 0.05, 2.0), uniform(rng, 0.05, 2.0)};
    o.height = uniform(rng, 0.3, 1.0);
    o.yaw_deg = uniform(rng, 0.0, 360.0);
    s.obstacles.push_back(o);
  }
  return s;
}

// Every family (six rooms each), the default room, and rooms of rotated boxes 6 m and 12 m
// across.
inline std::vector<Scene> test_scenes() {
  std::vector<Scene> scenes{default_scene()};
  for (std::size_t f = 0; f < kRoomFamilyWords.size(); ++f) {
    Config c;
    c.random_scene.family = static_cast<RoomFamily>(f);
    for (uint64_t seed = 0; seed < 6; ++seed) scenes.push_back(random_scene(c, seed).scene);
  }
  RayRng rng(12);
  for (int i = 0; i < 16; ++i) scenes.push_back(rotated_boxes_scene(rng, i < 12 ? 6.0 : 12.0));
  return scenes;
}

struct Ray {
  Vec2 from;
  double heading, length;
  Vec2 to() const {
    return {from.x + length * std::cos(heading), from.y + length * std::sin(heading)};
  }
};

enum Kind { kRoom, kInside, kOnFace, kAlongFace, kAtEdge, kBesideEdge, kKinds };
inline const char* const kKindNames[kKinds] = {"room",     "inside",  "on-face",
                                               "along-face", "at-edge", "beside-edge"};

inline Ray draw_ray(RayRng& rng, const Scene& s, const std::vector<Box>& boxes, Kind kind) {
  const Box& b = boxes[static_cast<std::size_t>(uniform(rng, 0.0, double(boxes.size())))];
  const double a = uniform(rng, -kPi, kPi);
  switch (kind) {
    case kRoom:  // anywhere in the room (some start inside furniture), any way
      return {{uniform(rng, 0.0, s.width), uniform(rng, 0.0, s.height)}, a,
              uniform(rng, 0.01, 6.0)};
    case kInside:
      return {b.at(uniform(rng, -b.hx, b.hx), uniform(rng, -b.hy, b.hy)), a,
              uniform(rng, 0.01, 4.0)};
    case kOnFace: {
      const double sign = coin(rng) ? -1.0 : 1.0;
      const Vec2 p = coin(rng) ? b.at(sign * b.hx, uniform(rng, -b.hy, b.hy))
                               : b.at(uniform(rng, -b.hx, b.hx), sign * b.hy);
      return {p, a, uniform(rng, 0.01, 4.0)};
    }
    case kAlongFace: {  // in a face's plane, from outside the box, toward it
      const bool x_face = coin(rng);
      const double sign = coin(rng) ? -1.0 : 1.0, end = coin(rng) ? -1.0 : 1.0;
      const double back = uniform(rng, 0.05, 3.0);
      const Vec2 p = x_face ? b.at(sign * b.hx, end * (b.hy + back))
                            : b.at(end * (b.hx + back), sign * b.hy);
      const Vec2 q = x_face ? b.at(sign * b.hx, 0.0) : b.at(0.0, sign * b.hy);
      return {p, std::atan2(q.y - p.y, q.x - p.x), uniform(rng, 0.01, 6.0)};
    }
    default: {  // at a vertical edge, or beside it by 1e-7 .. 1e-2 m either side
      const Vec2 corner = b.at(coin(rng) ? -b.hx : b.hx, coin(rng) ? -b.hy : b.hy);
      const double r = uniform(rng, 0.2, 4.0);
      const Vec2 p{corner.x + r * std::cos(a), corner.y + r * std::sin(a)};
      double heading = std::atan2(corner.y - p.y, corner.x - p.x);
      if (kind == kBesideEdge)
        heading += std::pow(10.0, uniform(rng, -7.0, -2.0)) * (coin(rng) ? -1.0 : 1.0) / r;
      return {p, heading, r * uniform(rng, 0.5, 2.0)};
    }
  }
}

inline double cast(const World& w, const Ray& r) {
  const double zero = 0.0;
  double out = -1.0;
  w.cast_rays({r.from.x, r.from.y, r.heading}, std::span<const double>(&zero, 1), r.length,
              std::span<double>(&out, 1));
  return out;
}

}  // namespace aif::ray_cases
