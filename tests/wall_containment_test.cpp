// The walls and the boxes hold in every room the scene check accepts: the footprint-intrusion
// measure by hand, the motion check's sweeps against the longest walls and boxes of the largest
// room, and a long random-controller run there checked at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/footprint_intrusion.hpp"
#include "aif/math.hpp"
#include "aif/scene.hpp"
#include "aif/scene_io.hpp"
#include "aif/world.hpp"

namespace aif {
namespace {

// A 4 m room with a 1 m x 1 m box at (2, 2).
Scene one_box(double yaw_deg) {
  Scene s;
  s.width = s.height = 4.0;
  s.obstacles = {{{2.0, 2.0}, {1.0, 1.0}, 0.6, yaw_deg}};
  return s;
}

TEST(FootprintIntrusion, MeasuresTheDepthIntoWallsAndBoxesByHand) {
  const Scene s = one_box(0.0);
  EXPECT_DOUBLE_EQ(footprint_intrusion(s, {1.0, 2.0}, 0.2), 0.0);   // 0.5 m from the face x = 1.5
  EXPECT_NEAR(footprint_intrusion(s, {1.3, 2.0}, 0.2), 0.0, 1e-12);  // touching it
  EXPECT_NEAR(footprint_intrusion(s, {1.4, 2.0}, 0.2), 0.1, 1e-12);
  EXPECT_NEAR(footprint_intrusion(s, {2.0, 2.1}, 0.2), 0.6, 1e-12);  // centre inside: 0.4 to y = 2.5
  // Beyond the corner (2.5, 2.5): sqrt(0.1^2 + 0.1^2) away.
  EXPECT_NEAR(footprint_intrusion(s, {2.6, 2.6}, 0.2), 0.2 - std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(footprint_intrusion(s, {0.1, 1.0}, 0.2), 0.1, 1e-12);  // the wall x = 0
  EXPECT_NEAR(footprint_intrusion(s, {3.0, 3.95}, 0.2), 0.15, 1e-12);  // the wall y = 4
  EXPECT_NEAR(footprint_intrusion(s, {-5.0, 1.0}, 0.2), 5.2, 1e-12);  // wholly beyond a wall
  // Turned by 45 deg the box is a diamond with a corner at (2 + sqrt(1/2), 2).
  EXPECT_NEAR(footprint_intrusion(one_box(45.0), {2.8, 2.0}, 0.2), 0.2 - (0.8 - std::sqrt(0.5)),
              1e-12);
  EXPECT_DOUBLE_EQ(footprint_intrusion(one_box(45.0), {2.6, 2.6}, 0.2), 0.0);
}

TEST(FootprintIntrusion, TheRayMotionCheckGuardsOnlyTheCentre) {
  Config c;
  EXPECT_EQ(guarded_radius(c), c.robot.radius);
  c.plant.collision = CollisionMode::kRay;
  EXPECT_EQ(guarded_radius(c), 0.0);
}

// The largest room the scene check accepts (100 m x 100 m, walls 0.1 m), with boxes of the
// largest accepted sizes: a 200 m x 200 m block whose face is the line x = 5, a 150 m wall 5 cm
// thick at 30 deg across the room, and a 90 m wall of the thinnest accepted thickness (home
// above it, the object below, the way round it at x < 10).
Scene largest_room() {
  Scene s;
  s.width = s.height = 100.0;
  s.home = {97.0, 97.0};
  s.object = {60.0, 60.0};
  s.obstacles = {
      {{-95.0, 50.0}, {200.0, 200.0}, 1.0, 0.0},
      {{50.0, 50.0}, {150.0, 0.05}, 0.5, 30.0},
      {{55.0, 80.0}, {90.0, 0.001}, 0.5, 0.0},
  };
  return s;
}

// A point beside one of the largest room's long faces (the footprint 0 to 0.3 m from it), as
// (centre, outward normal, along): the four walls, the block's face, both sides of the thin walls.
struct Face {
  Vec2 point, normal, along;
  double length;
};
std::vector<Face> long_faces() {
  const double c30 = std::cos(deg_to_rad(30.0)), s30 = std::sin(deg_to_rad(30.0));
  return {
      {{50.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}, 100.0},
      {{50.0, 100.0}, {0.0, -1.0}, {1.0, 0.0}, 100.0},
      {{0.0, 50.0}, {1.0, 0.0}, {0.0, 1.0}, 100.0},
      {{100.0, 50.0}, {-1.0, 0.0}, {0.0, 1.0}, 100.0},
      {{5.0, 50.0}, {1.0, 0.0}, {0.0, 1.0}, 100.0},
      {{50.0 - 0.025 * s30, 50.0 + 0.025 * c30}, {-s30, c30}, {c30, s30}, 100.0},
      {{50.0 + 0.025 * s30, 50.0 - 0.025 * c30}, {s30, -c30}, {c30, s30}, 100.0},
      {{55.0, 80.0005}, {0.0, 1.0}, {1.0, 0.0}, 90.0},
      {{55.0, 79.9995}, {0.0, -1.0}, {1.0, 0.0}, 90.0},
  };
}

// The deepest the footprint gets into a wall or a box on the straight path a -> b (sampled every
// 5 mm: a 0.4 m disc cannot cross even a 1 mm wall between two samples unseen).
double deepest_on_path(const Scene& s, Vec2 a, Vec2 b, double radius) {
  const int n = 1 + static_cast<int>(std::ceil(distance(a, b) / 0.005));
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double f = double(i) / n;
    worst = std::max(worst, footprint_intrusion(s, {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)},
                                                radius));
  }
  return worst;
}

TEST(WallContainment, TheLargestRoomIsOneTheSceneCheckAccepts) {
  EXPECT_NO_THROW(validate_scene(largest_room(), Config{}, "largest room"));
}

TEST(WallContainment, SweepsHoldAgainstTheLongestWallsAndBoxesOfTheLargestRoom) {
  const Scene s = largest_room();
  const Config c;
  const World w(s, c, {s.object[0], s.object[1]});
  const double r = c.robot.radius;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), angle(-kPi, kPi);
  int into = 0, blocked = 0, missed = 0, false_blocks = 0;
  double worst = 0.0;
  for (const Face& f : long_faces()) {
    for (int i = 0; i < 1500; ++i) {
      const double t = (unit(rng) - 0.5) * f.length, gap = 0.3 * unit(rng);
      const Vec2 a{f.point.x + t * f.along.x + (r + gap) * f.normal.x,
                   f.point.y + t * f.along.y + (r + gap) * f.normal.y};
      if (footprint_intrusion(s, {a.x, a.y}, r) > 0.0) continue;  // starts in another box
      const double heading = angle(rng), len = 0.3 * unit(rng);
      const Vec2 b{a.x + len * std::cos(heading), a.y + len * std::sin(heading)};
      const bool is_blocked = w.motion_blocked({a.x, a.y, 0.0}, {b.x, b.y, 0.0});
      const double deepest = deepest_on_path(s, a, b, r);
      into += deepest > 0.0;
      blocked += is_blocked;
      if (!is_blocked && deepest > kFootprintIntrusionTolerance) {
        ++missed;
        worst = std::max(worst, deepest);
      }
      // A block needs the path to come within Bullet's 1 mm stopping distance (2 mm here).
      if (is_blocked && deepest_on_path(s, a, b, r + 0.002) == 0.0) ++false_blocks;
    }
  }
  EXPECT_GT(into, 1500);  // the sample runs into the faces often
  EXPECT_GT(blocked, 1500);
  EXPECT_EQ(missed, 0) << "unblocked motions into a wall or a box, the deepest " << worst << " m";
  EXPECT_EQ(false_blocks, 0);
}

// The random controller drives for 20,000 steps from a corner of the largest room, where the
// walls' far ends are 50 m away; no step may leave the footprint in a wall or a box.
TEST(WallContainment, ARandomWalkStaysInTheLargestRoom) {
  Scene s = largest_room();
  Config c;
  c.controller.kind = ControllerKind::kRandom;
  c.task.max_steps = 20000;
  Episode e(c, s, 3);
  int steps = 0, blocked = 0;
  double worst = 0.0;
  while (!e.done()) {
    blocked += e.step().blocked ? 1 : 0;
    ++steps;
    const PlanarState& p = e.plant_state();
    const double depth = footprint_intrusion(s, {p.x, p.y}, c.robot.radius);
    worst = std::max(worst, depth);
    ASSERT_LE(depth, kFootprintIntrusionTolerance)
        << "step " << steps << " at (" << p.x << ", " << p.y << ")";
  }
  EXPECT_EQ(steps, 20000);
  EXPECT_GT(blocked, 100);  // it does reach the walls
  RecordProperty("deepest_m", std::to_string(worst));
}

}  // namespace
}  // namespace aif
