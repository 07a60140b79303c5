// The exact ray backend (world.rays: exact) against Bullet's ray test, the reference: the same
// rules on hand-made cases, the same answers on 10^5 random rays in rooms of every family and
// in rooms of random rotated boxes, and the sensor's fan equal to single rays.
//
// Agreement to 1e-6 m is not reachable for every ray, because Bullet works in float
// (docs/benchmarks.md, "Ray backends"). Each ray whose ranges differ by more than 1e-6 m must
// belong to one of three classes, each checked here on its own terms:
//   float     Bullet's hit point lies within three float spacings (of the room's size) of the
//             exact hit's face: Bullet's float geometry and arithmetic put its surfaces up to
//             ~1.7e-6 m off the true ones, and a ray meeting a face at incidence a shows that as
//             a range error / sin(a);
//   start     the ray starts that close to a face: which side of it the start lies is decided
//             by rounding, and the answers are "right here" and "the far side of the box";
//   corner    the ray passes a box's vertical edge within Bullet's edge tolerance (2e-4 of the
//             face's half extent) or float resolution: Bullet's quantised bounding-box tree cuts
//             its triangles' tolerance by an amount that depends on the box's size.
#include "world/exact_rays.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/observation.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene.hpp"
#include "aif/world.hpp"
#include "ray_cases.hpp"

namespace aif {
namespace {

using namespace ray_cases;

constexpr double kAgree = 1e-6;  // (m), what the issue asks for

// The spacing of floats at x: Bullet's resolution for coordinates of that size.
double float_ulp(double x) {
  const float f = static_cast<float>(std::abs(x));
  return double(std::nextafter(f, std::numeric_limits<float>::infinity())) - double(f);
}

// The face of any box nearest to p: its distance from p, and |sin| of the angle between it and
// the unit direction u.
struct NearFace {
  double distance = std::numeric_limits<double>::infinity();
  double sin = 0.0;
};

NearFace nearest_face(const std::vector<Box>& boxes, Vec2 p, Vec2 u) {
  NearFace best;
  for (const Box& b : boxes) {
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    const double ox = p.x - b.cx, oy = p.y - b.cy;
    const double lx = c * ox + s * oy, ly = c * oy - s * ox;
    const double ux = c * u.x + s * u.y, uy = c * u.y - s * u.x;
    const double to_x_face = std::hypot(std::abs(lx) - b.hx, std::max(0.0, std::abs(ly) - b.hy));
    const double to_y_face = std::hypot(std::abs(ly) - b.hy, std::max(0.0, std::abs(lx) - b.hx));
    if (to_x_face < best.distance) best = {to_x_face, std::abs(ux)};
    if (to_y_face < best.distance) best = {to_y_face, std::abs(uy)};
  }
  return best;
}

// Does the segment from + [0, m] u pass a box corner within `slack` plus Bullet's edge
// tolerance of that box (2e-4 of its larger half extent)?
bool passes_corner(const std::vector<Box>& boxes, Vec2 from, Vec2 u, double m, double slack) {
  for (const Box& b : boxes)
    for (double ex : {-b.hx, b.hx})
      for (double ey : {-b.hy, b.hy}) {
        const Vec2 k = b.at(ex, ey);
        const double t = std::clamp((k.x - from.x) * u.x + (k.y - from.y) * u.y, 0.0, m);
        const double d = std::hypot(k.x - from.x - t * u.x, k.y - from.y - t * u.y);
        if (d <= 1.01 * world_detail::kBulletEdgeTolerance * std::max(b.hx, b.hy) + slack)
          return true;
      }
  return false;
}

// The distance to where the centre-ray motion check stops the move from -> to (its length
// when it is not blocked), checked against line_of_sight on the same world.
double motion_stop(const World& w, const Ray& r, double sensor_height) {
  const Vec2 to = r.to();
  const World::MotionCheck m = w.check_motion({r.from.x, r.from.y, 0.0}, {to.x, to.y, 0.0});
  EXPECT_EQ(w.line_of_sight(r.from, to, sensor_height), !m.blocked);
  return m.blocked ? distance(r.from, m.contact) : r.length;
}

enum Verdict { kAgrees, kStart, kCorner, kFloat, kUnexplained, kVerdicts };
const char* const kVerdictNames[kVerdicts] = {"<= 1e-6", "start", "corner", "float",
                                              "unexplained"};

struct Tally {
  long count[kVerdicts] = {};
  double worst[kVerdicts] = {};
  double worst_perpendicular = 0.0;  // of Bullet's hit point from the exact face, class float
  double worst_steep = 0.0;          // |difference| in class float, incidence 30 deg or more
  void add(Verdict v, double d) {
    ++count[v];
    worst[v] = std::max(worst[v], d);
  }
};

// Which class explains the difference between Bullet's distance rb and the exact one re along
// the ray (each the ray's length when nothing is hit).
Verdict judge(const std::vector<Box>& boxes, const Ray& r, double rb, double re, double surface,
              Tally& tally, std::string* why) {
  const double d = std::abs(rb - re);
  if (d <= kAgree) return kAgrees;
  const Vec2 u{std::cos(r.heading), std::sin(r.heading)};
  if (nearest_face(boxes, r.from, u).distance <= surface) return kStart;
  if (passes_corner(boxes, r.from, u, std::max(rb, re), surface)) return kCorner;
  // The face the exact ray hits, or when it hits nothing, the face nearest Bullet's hit.
  const double at = re < r.length ? re : rb;
  const NearFace hit = nearest_face(boxes, {r.from.x + at * u.x, r.from.y + at * u.y}, u);
  const double perpendicular = d * hit.sin;
  if (perpendicular <= surface) {
    tally.worst_perpendicular = std::max(tally.worst_perpendicular, perpendicular);
    if (hit.sin >= 0.5) tally.worst_steep = std::max(tally.worst_steep, d);
    return kFloat;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "from (%.17g, %.17g) heading %.17g length %.17g: bullet %.9g exact %.9g", r.from.x,
                r.from.y, r.heading, r.length, rb, re);
  *why = buf;
  return kUnexplained;
}

TEST(ExactRays, AgreeWithBulletOnRandomRays) {
  const std::vector<Scene> scenes = test_scenes();
  Config bullet_config;
  bullet_config.plant.collision = CollisionMode::kRay;  // check_motion is the centre ray
  Config exact_config = bullet_config;
  exact_config.world.rays = RayBackend::kExact;
  const double z = bullet_config.robot.sensor_height;

  RayRng rng(12);
  Tally rays[kKinds], motion;
  const int per_scene = 100000 / static_cast<int>(scenes.size()) + 1;
  long total = 0;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const Scene& s = scenes[k];
    SCOPED_TRACE("scene " + std::to_string(k));
    const World bullet(s, bullet_config, {s.object[0], s.object[1]});
    const World exact(s, exact_config, {s.object[0], s.object[1]});
    const std::vector<Box> boxes = boxes_of(s);
    // Three float spacings of the room's largest coordinate: Bullet's surfaces were measured
    // up to 1.17e-6 m off in rooms up to 8 m (3 x 4.8e-7 m), 1.67e-6 m in rooms of 9-12 m
    // (3 x 9.5e-7 m).
    const double surface = 3.0 * float_ulp(std::max(s.width, s.height) + s.wall_thickness);
    for (int i = 0; i < per_scene; ++i, ++total) {
      const Kind kind = static_cast<Kind>(i % kKinds);
      const Ray r = draw_ray(rng, s, boxes, kind);
      std::string why;
      const double rb = cast(bullet, r), re = cast(exact, r);
      const Verdict v = judge(boxes, r, rb, re, surface, rays[kind], &why);
      rays[kind].add(v, std::abs(rb - re));
      EXPECT_NE(v, kUnexplained) << kKindNames[kind] << " ray " << why;
      const double mb = motion_stop(bullet, r, z), me = motion_stop(exact, r, z);
      const Verdict vm = judge(boxes, r, mb, me, surface, motion, &why);
      motion.add(vm, std::abs(mb - me));
      EXPECT_NE(vm, kUnexplained) << kKindNames[kind] << " motion " << why;
    }
  }
  EXPECT_GE(total, 100000);

  // The report: rays per class and the largest difference in each.
  std::printf("%-12s", "rays");
  for (const char* name : kVerdictNames) std::printf(" %22s", name);
  std::printf("   float: worst perpendicular, worst at >= 30 deg\n");
  const auto print = [](const char* name, const Tally& t) {
    std::printf("%-12s", name);
    for (int v = 0; v < kVerdicts; ++v)
      std::printf(" %9ld (max %8.2e)", t.count[v], t.worst[v]);
    std::printf("   %.2e m, %.2e m\n", t.worst_perpendicular, t.worst_steep);
  };
  for (int kind = 0; kind < kKinds; ++kind) print(kKindNames[kind], rays[kind]);
  print("motion", motion);

  // Rays from anywhere in the room are almost all within 1e-6 m; the rest are float.
  const Tally& room = rays[kRoom];
  EXPECT_GE(room.count[kAgrees], 0.98 * (room.count[kAgrees] + room.count[kFloat]));
  EXPECT_EQ(room.count[kStart] + room.count[kCorner], 0);
  for (const Tally& t : rays) EXPECT_LE(t.worst_steep, 4e-6);
}

// Hand-made cases in a 4 m room with a 1 m box at (2, 2) (faces at 1.5 and 2.5): Bullet's rules,
// which the exact backend follows.
TEST(ExactRays, FollowBulletsRules) {
  Scene s;
  s.width = 4.0;
  s.height = 4.0;
  s.obstacles = {{{2.0, 2.0}, {1.0, 1.0}, 0.6, 0.0}};
  Config bullet_config;
  Config exact_config;
  exact_config.world.rays = RayBackend::kExact;
  const World bullet(s, bullet_config, {0.5, 3.5});
  const World exact(s, exact_config, {0.5, 3.5});
  const double tol = world_detail::kBulletEdgeTolerance * 0.5;  // at a corner of the box (m)
  // A ray of length 3 m that reaches `p` after 1 m, heading `a`.
  const auto toward = [](Vec2 p, double a) {
    return Ray{{p.x - std::cos(a), p.y - std::sin(a)}, a, 3.0};
  };
  struct Case {
    const char* what;
    Ray ray;
    double expected;
  };
  const Case cases[] = {
      {"a face from outside", {{0.5, 2.2}, 0.0, 3.0}, 1.0},
      {"out of reach", {{0.5, 2.2}, 0.0, 0.9}, 0.9},
      {"inside: where it leaves", {{1.8, 2.2}, 0.0, 3.0}, 0.7},
      {"inside, out the back", {{1.8, 2.2}, kPi, 3.0}, 0.3},
      {"just outside a face, leaving it", {{1.4999, 2.2}, kPi, 3.0}, 1.4999},
      {"just inside a face, leaving it", {{1.5001, 2.2}, kPi, 3.0}, 0.0001},
      {"along a face: hits the end face's edge", {{0.5, 1.5}, 0.0, 3.0}, 1.0},
      {"at a corner", {{1.0, 1.0}, kPi / 4, 3.0}, std::sqrt(0.5)},
      // Crossing the plane x = 1.5 just beyond the corner (1.5, 2.5), coming down at 0.2 rad:
      // within the tolerance the face counts; beyond it the ray goes on to the top face.
      {"beside a corner, in the tolerance", toward({1.5, 2.5 + 0.5 * tol}, -0.2), 1.0},
      {"beside a corner, beyond the tolerance", toward({1.5, 2.5 + 2.0 * tol}, -0.2),
       1.0 + 2.0 * tol / std::sin(0.2)},
      {"level, beyond the tolerance", {{0.5, 2.5 + 2.0 * tol}, 0.0, 3.0}, 3.0},
      {"a wall", {{1.0, 3.0}, kPi / 2, 3.0}, 1.0},
      {"shorter than a float epsilon, inside the box", {{2.0, 2.0}, 0.0, 1e-8}, 1e-8},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(cast(exact, c.ray), c.expected, 1e-12) << c.what;
    EXPECT_NEAR(cast(bullet, c.ray), c.expected, 1e-6) << c.what;
  }
  // Exactly on a face (both backends skip the face the ray starts on; only the exact backend
  // has the face where the double says).
  EXPECT_NEAR(cast(exact, {{1.5, 2.2}, kPi, 3.0}), 1.5, 1e-12);  // leaving: the wall
  EXPECT_NEAR(cast(exact, {{1.5, 2.2}, 0.0, 3.0}), 1.0, 1e-12);  // entering: the far face

  // Above the box, at the height of the walls' tops and beyond.
  for (const double h : {0.61, 2.0}) {
    Config high_bullet = bullet_config, high_exact = exact_config;
    high_bullet.robot.sensor_height = high_exact.robot.sensor_height = h;
    const World wb(s, high_bullet, {0.5, 3.5}), we(s, high_exact, {0.5, 3.5});
    EXPECT_EQ(cast(we, {{0.5, 2.2}, 0.0, 3.0}), 3.0) << h;
    EXPECT_EQ(cast(wb, {{0.5, 2.2}, 0.0, 3.0}), 3.0) << h;
  }
  // A range of zero gives zero, as before.
  EXPECT_EQ(cast(exact, {{0.5, 2.2}, 0.0, 0.0}), 0.0);
  EXPECT_EQ(cast(bullet, {{0.5, 2.2}, 0.0, 0.0}), 0.0);
}

// The fan (cast_rays) gives exactly the single rays' answers, fans of every size.
TEST(ExactRays, FanEqualsSingleRays) {
  RayRng rng(5);
  for (const Scene& s : test_scenes()) {
    world_detail::ExactRayTargets targets;
    for (const Box& b : boxes_of(s))
      targets.add_box(b.cx, b.cy, 0.0, 2.0 * b.hx, 2.0 * b.hy, 0.5, b.yaw);
    for (int fan = 0; fan < 20; ++fan) {
      const Vec2 from{uniform(rng, 0.0, s.width), uniform(rng, 0.0, s.height)};
      std::vector<Vec2> to(1 + static_cast<std::size_t>(uniform(rng, 0.0, 70.0)));
      for (Vec2& p : to) {
        const double a = uniform(rng, -kPi, kPi), r = coin(rng) ? uniform(rng, 0.0, 5.0) : 1e-8;
        p = {from.x + r * std::cos(a), from.y + r * std::sin(a)};
      }
      std::vector<double> got(to.size());
      targets.fan_fractions(from, to, 0.1, got);
      for (std::size_t i = 0; i < to.size(); ++i)
        ASSERT_EQ(got[i], targets.ray_fraction(from, to[i], 0.1)) << i;
    }
  }
}

// Fans shaped like the sensor's (rays over a wedge, in order) skip the boxes wholly outside
// their wedge: still exactly the single rays' answers, from starts of every kind (inside boxes,
// on faces, beside edges), for wedges up to and past 180 degrees and for rays out of order.
TEST(ExactRays, WedgeFansEqualSingleRays) {
  RayRng rng(6);
  const double spreads[] = {kPi / 2, 0.5, 1e-8, 2.5, 3.0, kPi - 1e-3, kPi, 1.2 * kPi, 2.0 * kPi};
  long rays = 0;
  for (const Scene& s : test_scenes()) {
    const std::vector<Box> boxes = boxes_of(s);
    world_detail::ExactRayTargets targets;
    for (const Box& b : boxes) targets.add_box(b.cx, b.cy, 0.0, 2.0 * b.hx, 2.0 * b.hy, 0.5, b.yaw);
    for (int fan = 0; fan < 60; ++fan) {
      const Ray centre = draw_ray(rng, s, boxes, static_cast<Kind>(fan % kKinds));
      const double spread = spreads[static_cast<std::size_t>(fan / kKinds) % std::size(spreads)];
      // Mostly sensor-sized fans; some past the 32 rays of a chunk (a wedge per chunk).
      const std::size_t n = 2 + static_cast<std::size_t>(uniform(rng, 0.0, fan % 7 == 6 ? 70.0 : 30.0));
      const bool shuffled = fan % 11 == 10;
      std::vector<Vec2> to(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double k = shuffled ? uniform(rng, 0.0, 1.0) : double(i) / double(n - 1);
        const double a = centre.heading - 0.5 * spread + k * spread;
        const double r = fan % 3 == 0 ? uniform(rng, 0.01, 6.0) : centre.length;
        to[i] = {centre.from.x + r * std::cos(a), centre.from.y + r * std::sin(a)};
      }
      std::vector<double> got(n);
      targets.fan_fractions(centre.from, to, 0.1, got);
      for (std::size_t i = 0; i < n; ++i, ++rays)
        ASSERT_EQ(got[i], targets.ray_fraction(centre.from, to[i], 0.1))
            << kKindNames[fan % kKinds] << " spread " << spread << " ray " << i;
    }
  }
  EXPECT_GT(rays, 30000);
}

// Fans that once fooled the wedge (found by review): first and last rays a rounding apart with a
// ray pointing back between them; rays too long and too short for their squares; a room far
// from the origin; and, through the world, a 360-degree fan of three rays. Each ray as the
// single ray answers it.
TEST(ExactRays, WedgeFansAtTheEdgesEqualSingleRays) {
  struct Case {
    Vec2 from;
    std::vector<Vec2> to;
    Vec2 box_centre;
    double half, yaw;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0},
       {{1.7620294373546139, -1.4937850456559498}, {-0.78549175269132565, 0.66591159533519317},
        {1.7620294373546139, -1.4937850456559496}},
       {-0.39274587634566283, 0.33295579766759659}, 0.05, 0.0},
      {{0.0, 0.0}, {{2e154, -2e153}, {0.0, 5.0}}, {10.0, -1.0}, 0.2, 0.0},
      {{0.0, 0.0},
       {{2.646e-162 * std::cos(-87.0 * kPi / 180), 2.646e-162 * std::sin(-87.0 * kPi / 180)},
        {5.0 * std::cos(87.0 * kPi / 180), 5.0 * std::sin(87.0 * kPi / 180)}},
       {0.157, 2.996}, 0.1, 0.0},
      {{-38393202795.350693, -31192264649.93512},
       {{54979904147.887268, 52626159568.721191}, {-94588853222.314331, 80995587686.324921}},
       {-9800347899.5517025, -5525259238.2852201}, 0.50186, 0.74634},
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Case& k = cases[c];
    world_detail::ExactRayTargets targets;
    targets.add_box(k.box_centre.x, k.box_centre.y, 0.0, 2.0 * k.half, 2.0 * k.half, 0.5, k.yaw);
    std::vector<double> got(k.to.size());
    targets.fan_fractions(k.from, k.to, 0.1, got);
    for (std::size_t i = 0; i < k.to.size(); ++i)
      EXPECT_EQ(got[i], targets.ray_fraction(k.from, k.to[i], 0.1)) << "case " << c << " ray " << i;
  }
  // The 360-degree fan of three rays (sensing.fov_deg allows 360): the forward ray's answer
  // from the fan and alone.
  Config config;
  config.sensing.rays = 3;
  config.sensing.fov_deg = 360.0;
  config.world.fan_by_rotation = false;  // the fan's rays along heading plus angle, as cast() casts
  const Scene scene = default_scene();
  const World world(scene, config, {scene.object[0], scene.object[1]});
  const std::vector<double> angles = ray_angles(config.sensing);
  const Pose2 pose{0.7143200787560422, 0.87429767458543739, -1.2450226423186137};
  std::vector<double> fan(angles.size());
  world.cast_rays(pose, angles, config.sensing.range, fan);
  for (std::size_t i = 0; i < angles.size(); ++i)
    EXPECT_EQ(fan[i], cast(world, {{pose.x, pose.y}, pose.theta + angles[i], config.sensing.range}))
        << "ray " << i;
}

}  // namespace
}  // namespace aif
