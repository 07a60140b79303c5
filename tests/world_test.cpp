// The Bullet world: rays, motion checks, the free object, pushing, holding, determinism.
#include "aif/world.hpp"

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "aif/observation.hpp"
#include "aif/rng.hpp"
#include "world/object_containment.hpp"
#include "box_room.hpp"
#include "world/static_queries.hpp"
#include "world/robot_geometry.hpp"

namespace aif {
namespace {

// The shared 4 m room with one 1 m x 1 m box, 0.6 m tall, in the middle: it covers
// [1.5, 2.5] x [1.5, 2.5].
Scene small_scene() { return testing_rooms::box_room({3.2, 0.8}); }

constexpr double kRayTol = 1e-4;  // (m); rays are exact to float precision

double cast_one(const World& w, const Pose2& p, double range = 4.0) {
  const double angle = 0.0;
  double out = -1.0;
  w.cast_rays(p, std::span<const double>(&angle, 1), range, std::span<double>(&out, 1));
  return out;
}

TEST(World, RaysHitWallsAndBoxAtKnownDistances) {
  const Config c;
  const World w(small_scene(), c, {3.2, 0.8});
  EXPECT_NEAR(cast_one(w, {1.0, 0.5, -kPi / 2}), 0.5, kRayTol);  // wall y = 0
  EXPECT_NEAR(cast_one(w, {0.5, 3.5, 0.0}), 3.5, kRayTol);       // wall x = 4
  EXPECT_NEAR(cast_one(w, {3.7, 3.5, kPi / 2}), 0.5, kRayTol);   // wall y = 4
  EXPECT_NEAR(cast_one(w, {0.3, 3.0, kPi}), 0.3, kRayTol);       // wall x = 0
  EXPECT_NEAR(cast_one(w, {0.5, 2.0, 0.0}), 1.0, kRayTol);       // box face x = 1.5
  EXPECT_NEAR(cast_one(w, {2.0, 0.4, kPi / 2}), 1.1, kRayTol);   // box face y = 1.5
  // Out of reach: the full range.
  EXPECT_EQ(cast_one(w, {0.5, 2.0, 0.0}, 0.9), 0.9);
  // Diagonal towards the corner (0, 0) from (1, 1): sqrt(2).
  EXPECT_NEAR(cast_one(w, {1.0, 1.0, -3.0 * kPi / 4}), std::sqrt(2.0), kRayTol);
}

TEST(World, RaysHitAYawedBox) {
  Scene s = small_scene();
  s.obstacles[0].yaw_deg = 45.0;  // a diamond |x - 2| + |y - 2| <= sqrt(1/2)
  const Config c;
  const World w(s, c, {3.2, 0.8});
  const double expected = (2.0 - (std::sqrt(0.5) - 0.2)) - 0.5;
  EXPECT_NEAR(cast_one(w, {0.5, 2.2, 0.0}), expected, kRayTol);
}

TEST(World, RayFanFillsEveryEntry) {
  const Config c;
  const World w(small_scene(), c, {3.2, 0.8});
  std::vector<double> angles(17), out(17, -1.0);
  for (int i = 0; i < 17; ++i) angles[i] = deg_to_rad(-45.0 + 90.0 * i / 16.0);
  w.cast_rays({0.5, 2.0, 0.0}, angles, 4.0, out);
  EXPECT_NEAR(out[8], 1.0, kRayTol);  // the centre ray hits the box face
  for (double d : out) {
    EXPECT_GT(d, 0.0);
    EXPECT_LE(d, 4.0);
  }
}

// world.fan_by_rotation: each ray along its fan direction turned by the heading (the map's
// directions, integrate_scan()), or along cos and sin of heading plus angle (the paper's). The
// two differ by a rounding of the direction; cast_rays and cast_fan agree with each other bit
// for bit in either setting, with every backend, and past one chunk of rays.
TEST(World, RaysTurnedWithTheFanOrPerAngle) {
  const Scene scene = small_scene();
  for (const RayBackend backend : {RayBackend::kExact, RayBackend::kBullet, RayBackend::kBulletApi})
    for (const int rays : {17, 70}) {
      Config turned, per_angle;
      turned.world.rays = per_angle.world.rays = backend;
      turned.sensing.rays = per_angle.sensing.rays = rays;
      turned.world.fan_by_rotation = true;
      per_angle.world.fan_by_rotation = false;
      const World wt(scene, turned, {3.2, 0.8}), wa(scene, per_angle, {3.2, 0.8});
      const RayFan fan = make_ray_fan(turned.sensing);
      const size_t n = fan.angles.size();
      Rng rng(5);
      int differ = 0;
      for (int k = 0; k < 300; ++k) {
        const Pose2 p{rng.uniform(0.3, 1.4), rng.uniform(0.3, 3.7), rng.uniform(-kPi, kPi)};
        std::vector<double> t_fan(n), t_angles(n), a_fan(n), a_angles(n);
        wt.cast_fan(p, fan, 4.0, t_fan);
        wt.cast_rays(p, fan.angles, 4.0, t_angles);
        wa.cast_fan(p, fan, 4.0, a_fan);
        wa.cast_rays(p, fan.angles, 4.0, a_angles);
        ASSERT_EQ(t_fan, t_angles) << to_string(backend) << " " << rays;
        ASSERT_EQ(a_fan, a_angles) << to_string(backend) << " " << rays;
        for (size_t i = 0; i < n; ++i) {
          EXPECT_NEAR(t_fan[i], a_fan[i], 1e-5) << to_string(backend) << " ray " << i;
          differ += t_fan[i] != a_fan[i];
        }
      }
      // The exact backend's ranges move with the direction's last bits (Bullet's float test
      // mostly does not see them).
      if (backend == RayBackend::kExact) EXPECT_GT(differ, 0) << rays;
    }
}

TEST(World, RaysSeeNeitherTheObjectNorTheRobot) {
  Config c;
  c.robot.sensor_height = 0.05;  // below the object's top and through the arm and fingers
  World w(small_scene(), c, {3.0, 3.5});
  const Pose2 p{2.0, 3.5, 0.0};
  w.set_robot(p, 0.3, 0.0);
  w.step_physics();
  EXPECT_NEAR(cast_one(w, p), 2.0, kRayTol);  // wall x = 4, through object and gripper
  // Looking back through its own base.
  EXPECT_NEAR(cast_one(w, {2.0, 3.5, kPi}), 2.0, kRayTol);
}

TEST(World, SweepBlocksAMoveIntoTheBox) {
  const Config c;
  const World w(small_scene(), c, {3.2, 0.8});
  EXPECT_TRUE(w.motion_blocked({1.0, 2.0, 0.0}, {1.4, 2.0, 0.0}));   // ends overlapping
  EXPECT_TRUE(w.motion_blocked({1.0, 2.0, 0.0}, {3.0, 2.0, 0.0}));   // passes through
  EXPECT_FALSE(w.motion_blocked({1.0, 2.0, 0.0}, {1.25, 2.0, 0.0}));  // stops 5 cm short
  EXPECT_FALSE(w.motion_blocked({1.0, 2.0, 0.0}, {0.8, 2.0, 0.0}));   // away
  EXPECT_FALSE(w.motion_blocked({1.0, 2.0, 0.0}, {1.0, 2.0, 0.0}));   // no motion
  EXPECT_TRUE(w.motion_blocked({1.0, 1.0, 0.0}, {0.1, 1.0, 0.0}));    // into the wall
}

TEST(World, SweepLetsATouchingRobotBackAwayAndSlide) {
  const Config c;
  const World w(small_scene(), c, {3.2, 0.8});
  // Exactly touching the box face x = 1.5.
  const Pose2 p0{1.3, 2.0, 0.0};
  EXPECT_FALSE(w.motion_blocked(p0, {p0.x - 0.05, p0.y, 0.0})) << "away";
  EXPECT_FALSE(w.motion_blocked(p0, {p0.x, p0.y + 0.05, 0.0})) << "along";
  EXPECT_FALSE(w.motion_blocked(p0, {p0.x, p0.y - 0.05, 0.0})) << "along";
  EXPECT_FALSE(w.motion_blocked(p0, {p0.x - 0.03, p0.y + 0.05, 0.0})) << "away and along";
  EXPECT_FALSE(w.motion_blocked(p0, {p0.x, p0.y + 0.8, 0.0})) << "along, past the corner";
  EXPECT_TRUE(w.motion_blocked(p0, {p0.x + 0.002, p0.y, 0.0})) << "in";
  EXPECT_TRUE(w.motion_blocked(p0, {p0.x + 0.01, p0.y + 0.05, 0.0})) << "in and along";
  // Touching the wall x = 0.
  const Pose2 at_wall{0.2, 1.0, 0.0};
  EXPECT_FALSE(w.motion_blocked(at_wall, {0.3, 1.0, 0.0}));
  EXPECT_FALSE(w.motion_blocked(at_wall, {0.2, 1.2, 0.0}));
  EXPECT_TRUE(w.motion_blocked(at_wall, {0.15, 1.0, 0.0}));

  // Approach in small unblocked steps until blocked, then leave and slide from there.
  Pose2 p{1.0, 2.0, 0.0};
  for (double step : {0.01, 0.001}) {
    for (int i = 0; i < 1000; ++i) {
      const Pose2 next{p.x + step, p.y, 0.0};
      if (w.motion_blocked(p, next)) break;
      p = next;
    }
  }
  EXPECT_LE(p.x, 1.3 + 1e-6);
  EXPECT_GT(p.x, 1.3 - 0.003);
  EXPECT_FALSE(w.motion_blocked(p, {p.x - 0.01, p.y, 0.0}));
  EXPECT_FALSE(w.motion_blocked(p, {p.x, p.y + 0.1, 0.0}));
  EXPECT_TRUE(w.motion_blocked(p, {p.x + 0.01, p.y, 0.0}));
}

// Signed clearance of a disc at (x, y) in the small scene (negative = overlap).
double clearance(double x, double y, double radius) {
  const double dx = std::max({1.5 - x, 0.0, x - 2.5});
  const double dy = std::max({1.5 - y, 0.0, y - 2.5});
  double box = std::hypot(dx, dy);
  if (dx == 0.0 && dy == 0.0) box = -std::min({x - 1.5, 2.5 - x, y - 1.5, 2.5 - y});
  const double walls = std::min({x, 4.0 - x, y, 4.0 - y});
  return std::min(box, walls) - radius;
}

TEST(World, UnblockedMotionsNeverOverlap) {
  const Config c;
  const World w(small_scene(), c, {3.2, 0.8});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), length(0.0, 0.3);
  Pose2 p{0.7, 0.7, 0.0};
  double worst = 1.0;
  int moved = 0, blocked = 0;
  for (int i = 0; i < 20000; ++i) {
    // Bias the walk towards the box so that contacts are frequent.
    const double a = (i % 3 == 0) ? std::atan2(2.0 - p.y, 2.0 - p.x) : angle(rng);
    const double l = length(rng);
    const Pose2 next{p.x + l * std::cos(a), p.y + l * std::sin(a), 0.0};
    if (w.motion_blocked(p, next)) {
      ++blocked;
      continue;
    }
    ++moved;
    p = next;
    worst = std::min(worst, clearance(p.x, p.y, c.robot.radius));
  }
  EXPECT_GT(moved, 1000);
  EXPECT_GT(blocked, 1000);
  // Bullet's 1 mm box margin rounds the box's corners: 0.4 mm there; nothing on faces and walls.
  EXPECT_GE(worst, -4.2e-4) << "deepest overlap after an unblocked move";
}

TEST(World, RayModePassesWhereTheSweepBlocks) {
  Config sweep;
  Config ray;
  ray.plant.collision = CollisionMode::kRay;
  const World ws(small_scene(), sweep, {3.2, 0.8});
  const World wr(small_scene(), ray, {3.2, 0.8});
  // The centre passes 15 cm below the box's corner (1.5, 1.5); the 20 cm footprint clips it.
  const Pose2 a{1.0, 1.35, 0.0}, b{1.4, 1.35, 0.0};
  EXPECT_TRUE(ws.motion_blocked(a, b));
  EXPECT_FALSE(wr.motion_blocked(a, b));
  // Both block a move straight through the box.
  EXPECT_TRUE(wr.motion_blocked({1.0, 2.0, 0.0}, {3.0, 2.0, 0.0}));
  EXPECT_FALSE(wr.motion_blocked({1.0, 2.0, 0.0}, {1.0, 2.0, 0.0}));
}

TEST(World, ObjectRestsOnTheFloor) {
  const Config c;
  World w(small_scene(), c, {3.2, 0.8});
  for (int i = 0; i < 90; ++i) w.step_physics();
  const ObjectPose o = w.object_pose();
  EXPECT_NEAR(o.z, 0.5 * c.object.size, 0.001);
  EXPECT_NEAR(o.x, 3.2, 1e-4);
  EXPECT_NEAR(o.y, 0.8, 1e-4);
  EXPECT_NEAR(o.yaw, 0.0, 1e-4);
  EXPECT_FALSE(w.object_held());
}

// world.object_starts_asleep: asleep, the object does not move at all until something touches
// it (awake, Bullet's settling turns it by a few 1e-5 rad in the same time), and the robot's
// push wakes it; a fault that moves it leaves it asleep where it lands, unless it reaches into
// a box there.
TEST(World, ObjectStartingAsleepStaysPutUntilTouched) {
  Config c;
  c.world.object_starts_asleep = true;
  World asleep(small_scene(), c, {2.0, 0.8});
  const ObjectPose start = asleep.object_pose();
  Pose2 p{1.0, 0.8, kPi};  // the base's back 0.75 m from the cube's centre
  asleep.set_robot(p, 0.0, c.grasp.finger_open_gap);
  Config awake = c;
  awake.world.object_starts_asleep = false;
  World settling(small_scene(), awake, {2.0, 0.8});
  settling.set_robot(p, 0.0, c.grasp.finger_open_gap);
  for (int i = 0; i < 30; ++i) {
    asleep.step_physics();
    settling.step_physics();
  }
  const ObjectPose still = asleep.object_pose();
  EXPECT_EQ(still.x, start.x);
  EXPECT_EQ(still.y, start.y);
  EXPECT_EQ(still.z, start.z);
  EXPECT_EQ(still.yaw, start.yaw);
  EXPECT_NE(settling.object_pose().yaw, start.yaw);  // awake, Bullet settles it
  // Reversing into it: the base's back meets it and pushes it along.
  for (int i = 0; i < 50; ++i) {
    p.x += 0.02;
    asleep.set_robot(p, 0.0, c.grasp.finger_open_gap);
    asleep.step_physics();
  }
  const ObjectPose pushed = asleep.object_pose();
  EXPECT_GT(pushed.x, 2.1);
  EXPECT_GT(pushed.x, p.x + c.robot.radius + 0.5 * c.object.size - 0.01);
  // Moved by a fault, it lands asleep: the robot far away, it stays exactly there.
  asleep.teleport_object({0.6, 3.4});
  const ObjectPose landed = asleep.object_pose();
  for (int i = 0; i < 10; ++i) asleep.step_physics();
  EXPECT_EQ(asleep.object_pose().x, landed.x);
  EXPECT_EQ(asleep.object_pose().z, landed.z);
  EXPECT_EQ(asleep.object_pose().yaw, landed.yaw);
  EXPECT_NEAR(landed.x, 0.6, 1e-6);
  // Put where it reaches 2 cm into the box (its face at x = 1.5), it is not left asleep there:
  // awake, it is pushed out as an awake object always was; the same for a start there.
  asleep.teleport_object({1.48, 2.0});
  for (int i = 0; i < 10; ++i) asleep.step_physics();
  EXPECT_LE(asleep.object_pose().x, 1.5 - 0.5 * c.object.size + 0.003);
  World inside(small_scene(), c, {1.48, 2.0});
  for (int i = 0; i < 10; ++i) inside.step_physics();
  EXPECT_LE(inside.object_pose().x, 1.5 - 0.5 * c.object.size + 0.003);
}

TEST(World, RobotBasePushesTheObject) {
  const Config c;
  World w(small_scene(), c, {2.0, 0.8});
  for (int i = 0; i < 90; ++i) w.step_physics();  // long enough for the object to sleep
  // Reversing into the object so that the back of the base, not the gripper, meets it.
  Pose2 p{1.4, 0.8, kPi};
  w.set_robot(p, 0.0, c.grasp.finger_open_gap);
  w.step_physics();
  for (int i = 0; i < 30; ++i) {
    p.x += 0.02;  // 0.6 m/s
    w.set_robot(p, 0.0, c.grasp.finger_open_gap);
    w.step_physics();
  }
  const ObjectPose o = w.object_pose();
  EXPECT_GT(o.x, 2.1);
  // In front of the base, not inside it.
  EXPECT_GT(o.x, p.x + c.robot.radius + 0.5 * c.object.size - 0.01);
  EXPECT_NEAR(o.z, 0.5 * c.object.size, 0.005);
}

TEST(World, ObjectPressedIntoAWallStaysInTheRoom) {
  // The sweep keeps the base out of the walls, but the arm reaches past the base: driven at the
  // right wall (x = 4), it presses the object into it. The object must end up back inside,
  // not pushed through to the outside.
  const Config c;
  for (double extension : {0.0, 0.15, 0.3}) {
    World w(small_scene(), c, {3.5, 0.8});
    for (int i = 0; i < 30; ++i) w.step_physics();
    Pose2 p{2.9, 0.8, 0.0};
    w.set_robot(p, extension, c.grasp.finger_open_gap);
    w.step_physics();
    for (int i = 0; i < 90; ++i) {
      p.x = std::min(p.x + 0.1, 4.0 - c.robot.radius);  // 3 m/s, up to the wall
      w.set_robot(p, extension, c.object.size);
      w.step_physics();
    }
    for (int i = 0; i < 60; ++i) w.step_physics();
    const ObjectPose o = w.object_pose();
    EXPECT_LE(o.x, 4.0 - 0.5 * c.object.size + 0.003) << "extension " << extension;
  }
}

TEST(ObjectContainment, PointsAreMovedOutOfWallsAndBoxesToTheNearestFace) {
  using world_detail::contain_point;
  const std::vector<Obstacle> boxes = small_scene().obstacles;  // [1.5, 2.5]^2
  // Free points stay where they are.
  EXPECT_EQ(contain_point({1.0, 1.0}, 0.04, 4.0, 4.0, boxes).x, 1.0);
  // In the right wall: back to 4 - 0.04.
  const Vec2 wall = contain_point({4.1, 1.0}, 0.04, 4.0, 4.0, boxes);
  EXPECT_DOUBLE_EQ(wall.x, 3.96);
  EXPECT_DOUBLE_EQ(wall.y, 1.0);
  // In the box, nearer its top face (y = 2.5) than its sides: to y = 2.54.
  const Vec2 top = contain_point({2.1, 2.4}, 0.04, 4.0, 4.0, boxes);
  EXPECT_NEAR(top.x, 2.1, 1e-12);
  EXPECT_NEAR(top.y, 2.54, 1e-12);
  // A box turned by 90 degrees is the same box.
  std::vector<Obstacle> turned = boxes;
  turned[0].yaw_deg = 90.0;
  const Vec2 t = contain_point({2.1, 2.4}, 0.04, 4.0, 4.0, turned);
  EXPECT_NEAR(t.x, 2.1, 1e-12);
  EXPECT_NEAR(t.y, 2.54, 1e-12);
}

TEST(World, HeldObjectFollowsTheTipAndDropsWhenReleased) {
  const Config c;
  World w(small_scene(), c, {3.2, 0.8});
  Pose2 p{2.8, 0.8, 0.0};
  w.set_robot(p, 0.1, c.object.size);
  w.step_physics();
  w.hold_object();
  EXPECT_TRUE(w.object_held());
  const ArmGeometry& arm = w.arm();
  auto expect_at_tip = [&](const Pose2& q, double ext) {
    const Vec2 tip = held_object_position(q, c.robot, arm, ext, c.grasp.tip_offset);
    const ObjectPose o = w.object_pose();
    EXPECT_NEAR(o.x, tip.x, 1e-5);
    EXPECT_NEAR(o.y, tip.y, 1e-5);
    EXPECT_GT(o.z, 0.5 * c.object.size);
    EXPECT_LT(o.z, 0.5 * c.object.size + 0.02);
    EXPECT_NEAR(wrap_angle(o.yaw - q.theta), 0.0, 1e-5);
  };
  expect_at_tip(p, 0.1);
  // Turn and drive on with the arm retracting (in free space); the object stays at the tip.
  for (int i = 0; i < 40; ++i) {
    p.theta = wrap_angle(p.theta + 0.05);
    p.x += 0.005;
    p.y += 0.01;
    const double ext = std::max(0.0, 0.1 - 0.005 * i);
    w.set_robot(p, ext, c.object.size);
    expect_at_tip(p, ext);
    w.step_physics();
    expect_at_tip(p, ext);
  }
  const ObjectPose before = w.object_pose();
  w.release_object();
  EXPECT_FALSE(w.object_held());
  for (int i = 0; i < 60; ++i) w.step_physics();
  const ObjectPose after = w.object_pose();
  EXPECT_NEAR(after.z, 0.5 * c.object.size, 0.002);
  EXPECT_NEAR(after.x, before.x, 0.05);
  EXPECT_NEAR(after.y, before.y, 0.05);
}

TEST(World, PlacingDropsTheObjectWhereItIs) {
  // The episode's place sequence: held with the fingers closed on the cube, arm half out,
  // released, fingers opened.
  const Config c;
  World w(small_scene(), c, {3.2, 0.8});
  const Pose2 p{1.0, 0.8, 0.3};
  const double ext = 0.5 * c.grasp.arm_max_extension;
  w.set_robot(p, 0.0, c.object.size);
  w.step_physics();
  w.hold_object();
  w.set_robot(p, ext, c.object.size);
  w.step_physics();
  const ObjectPose held = w.object_pose();
  w.release_object();
  for (int i = 0; i < 10; ++i) {
    w.set_robot(p, ext, c.grasp.finger_open_gap);
    w.step_physics();
  }
  for (int i = 0; i < 60; ++i) w.step_physics();
  const ObjectPose o = w.object_pose();
  EXPECT_NEAR(o.z, 0.5 * c.object.size, 0.002);
  EXPECT_NEAR(o.x, held.x, 0.01);
  EXPECT_NEAR(o.y, held.y, 0.01);
  // Afterwards the gripper pushes it again: drive forward into it.
  Pose2 q = p;
  for (int i = 0; i < 20; ++i) {
    q.x += 0.02 * std::cos(q.theta);
    q.y += 0.02 * std::sin(q.theta);
    w.set_robot(q, ext, c.grasp.finger_open_gap);
    w.step_physics();
  }
  const ObjectPose pushed = w.object_pose();
  EXPECT_GT(std::hypot(pushed.x - o.x, pushed.y - o.y), 0.1);
}

TEST(World, TeleportMovesTheFreeObject) {
  const Config c;
  World w(small_scene(), c, {3.2, 0.8});
  for (int i = 0; i < 90; ++i) w.step_physics();
  w.teleport_object({0.6, 3.4});
  for (int i = 0; i < 30; ++i) w.step_physics();
  const ObjectPose o = w.object_pose();
  EXPECT_NEAR(o.x, 0.6, 1e-4);
  EXPECT_NEAR(o.y, 3.4, 1e-4);
  EXPECT_NEAR(o.z, 0.5 * c.object.size, 0.001);
}

// Drives a world through pushing, holding and releasing; returns everything observable.
std::vector<double> scripted_run() {
  const Config c;
  World w(small_scene(), c, {2.0, 0.8});
  std::vector<double> trace;
  std::vector<double> angles(17), rays(17);
  for (int i = 0; i < 17; ++i) angles[i] = deg_to_rad(-45.0 + 90.0 * i / 16.0);
  Pose2 p{1.4, 0.75, 0.0};
  for (int i = 0; i < 120; ++i) {
    p.x += 0.02;
    p.theta += (i % 20 < 10) ? 0.01 : -0.01;
    const bool held = i >= 60 && i < 90;
    if (i == 60) w.hold_object();
    if (i == 90) w.release_object();
    w.set_robot(p, held ? 0.05 : 0.0, 0.1);
    w.step_physics();
    w.cast_rays(p, angles, 4.0, rays);
    const ObjectPose o = w.object_pose();
    trace.insert(trace.end(), {o.x, o.y, o.z, o.yaw});
    trace.insert(trace.end(), rays.begin(), rays.end());
    trace.push_back(w.motion_blocked(p, {p.x + 0.3, p.y + 0.3, 0.0}) ? 1.0 : 0.0);
  }
  return trace;
}

TEST(World, IdenticalRunsAreBitIdentical) {
  const std::vector<double> a = scripted_run();
  const std::vector<double> b = scripted_run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "entry " << i;
}

// Steps that skip Bullet (the object held) leave the robot's bodies to be placed when Bullet
// next runs. A twin world that places them at every such step (teleport_robot: what those steps
// did before) must push the released object along the same path, bit for bit; bodies left where
// they were would be driven from there in the first substep and push it otherwise.
TEST(World, BodiesLeftBehindByIdleStepsAreCaughtUpExactly) {
  const Config c;
  World lazy(small_scene(), c, {2.0, 0.8}), eager(small_scene(), c, {2.0, 0.8});
  Pose2 p{1.4, 0.8, 0.0};
  std::vector<double> a, b;
  auto record = [](const World& w, std::vector<double>& out) {
    const ObjectPose o = w.object_pose();
    out.insert(out.end(), {o.x, o.y, o.z, o.yaw});
  };
  for (World* w : {&lazy, &eager}) {
    w->set_robot(p, 0.05, 0.05);
    w->hold_object();
  }
  for (int i = 0; i < 40; ++i) {  // held: every step skips Bullet; the robot drives a loop
    p.x += 0.02 * std::cos(p.theta);
    p.y += 0.02 * std::sin(p.theta);
    p.theta += 0.08;
    for (World* w : {&lazy, &eager}) w->set_robot(p, 0.05, 0.05);
    lazy.step_physics();
    eager.step_physics();
    eager.teleport_robot(p, 0.05, 0.05);
  }
  for (World* w : {&lazy, &eager}) w->release_object();
  for (int i = 0; i < 40; ++i) {  // then drive on into the released object
    p.x += 0.02 * std::cos(p.theta);
    p.y += 0.02 * std::sin(p.theta);
    for (World* w : {&lazy, &eager}) {
      w->set_robot(p, 0.0, 0.1);
      w->step_physics();
    }
    record(lazy, a);
    record(eager, b);
  }
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "entry " << i;
  EXPECT_GT(std::hypot(a[a.size() - 4] - a[0], a[a.size() - 3] - a[1]), 0.05);  // it was pushed
}

// The flat static query lists give exactly the hits of btCollisionWorld's broadphase queries on
// the same objects: rays on the boxes' triangle twins, sweeps on the boxes.
TEST(World, StaticQueriesMatchBulletsCollisionWorld) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase ray_broadphase, sweep_broadphase;
  btCollisionWorld ray_reference(&dispatcher, &ray_broadphase, &config);
  btCollisionWorld sweep_reference(&dispatcher, &sweep_broadphase, &config);
  world_detail::StaticQueries rays, sweeps;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::unique_ptr<btBoxShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> boxes;
  std::vector<std::unique_ptr<world_detail::BoxRayProxy>> proxies;
  for (int i = 0; i < 12; ++i) {
    const btVector3 half(btScalar(0.1 + 0.6 * u(rng)), btScalar(0.1 + 0.6 * u(rng)),
                         btScalar(0.3));
    shapes.push_back(std::make_unique<btBoxShape>(half));
    shapes.back()->setMargin(btScalar(0.002));
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(btScalar(6.0 * u(rng)), btScalar(6.0 * u(rng)), btScalar(0.3)));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(kPi * u(rng))));
    boxes.push_back(std::make_unique<btCollisionObject>());
    boxes.back()->setCollisionShape(shapes.back().get());
    boxes.back()->setWorldTransform(t);
    sweep_reference.addCollisionObject(boxes.back().get());
    sweeps.add(boxes.back().get());
    proxies.push_back(std::make_unique<world_detail::BoxRayProxy>(*boxes.back()));
    ray_reference.addCollisionObject(&proxies.back()->object);
    rays.add(&proxies.back()->object);
  }
  ray_reference.updateAabbs();
  sweep_reference.updateAabbs();
  int ray_hits = 0, sweep_hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const double x = 6.0 * u(rng), y = 6.0 * u(rng), a = 2.0 * kPi * u(rng);
    const btVector3 from(btScalar(x), btScalar(y), btScalar(0.1));
    const btVector3 to(btScalar(x + 4.0 * std::cos(a)), btScalar(y + 4.0 * std::sin(a)),
                       btScalar(0.1));
    btCollisionWorld::ClosestRayResultCallback expected(from, to);
    ray_reference.rayTest(from, to, expected);
    const btScalar got = rays.ray_fraction(from, to);
    ASSERT_EQ(got, expected.hasHit() ? expected.m_closestHitFraction : btScalar(1)) << i;
    ray_hits += expected.hasHit() ? 1 : 0;

    btCylinderShapeZ disc(btVector3(0.2f, 0.2f, 0.07f));
    disc.setMargin(btScalar(0.002));
    btTransform ta, tb;
    ta.setIdentity();
    tb.setIdentity();
    ta.setOrigin(btVector3(btScalar(x), btScalar(y), btScalar(0.08)));
    tb.setOrigin(btVector3(btScalar(x + 0.3 * std::cos(a)), btScalar(y + 0.3 * std::sin(a)),
                           btScalar(0.08)));
    btCollisionWorld::ClosestConvexResultCallback sweep_expected(ta.getOrigin(), tb.getOrigin());
    btCollisionWorld::ClosestConvexResultCallback sweep_got(ta.getOrigin(), tb.getOrigin());
    sweep_reference.convexSweepTest(&disc, ta, tb, sweep_expected);
    sweeps.sweep(disc, ta, tb, sweep_got);
    ASSERT_EQ(sweep_got.hasHit(), sweep_expected.hasHit()) << i;
    ASSERT_EQ(sweep_got.m_closestHitFraction, sweep_expected.m_closestHitFraction) << i;
    sweep_hits += sweep_expected.hasHit() ? 1 : 0;
  }
  EXPECT_GT(ray_hits, 1000);
  EXPECT_GT(sweep_hits, 300);
}

// A ray through a rotated box's triangle twin lands on the face to float precision.
TEST(World, BoxRayProxyIsExactOnRotatedBoxes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double hx = 0.1 + 0.6 * u(rng), hy = 0.1 + 0.6 * u(rng), yaw = kPi * u(rng);
    btBoxShape box(btVector3(btScalar(hx), btScalar(hy), btScalar(0.3)));
    box.setMargin(btScalar(0.002));
    btCollisionObject body;
    body.setCollisionShape(&box);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(3.0f, 3.0f, 0.3f));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw)));
    body.setWorldTransform(t);
    world_detail::BoxRayProxy proxy(body);
    world_detail::StaticQueries q;
    q.add(&proxy.object);
    // Aim at a random point of the +x face (local), from 1-2 m outside it.
    const double fy = hy * (2.0 * u(rng) - 1.0) * 0.98, back = 1.0 + u(rng);
    const double tilt = 1.2 * (2.0 * u(rng) - 1.0);  // incidence angle within about 70 deg
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double px = 3.0 + c * hx - s * fy, py = 3.0 + s * hx + c * fy;  // face point (world)
    const double dir = yaw + tilt;  // outward direction from the face point
    const btVector3 from(btScalar(px + back * std::cos(dir)), btScalar(py + back * std::sin(dir)),
                         0.1f);
    const btVector3 to(btScalar(px - 3.0 * std::cos(dir)), btScalar(py - 3.0 * std::sin(dir)),
                       0.1f);
    const double d = double(q.ray_fraction(from, to)) * double((to - from).length());
    worst = std::max(worst, std::abs(d - back));
  }
  EXPECT_LT(worst, 1e-5);
}
}  // namespace
}  // namespace aif
