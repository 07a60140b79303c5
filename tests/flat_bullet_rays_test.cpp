// The Bullet ray backend (world.rays: bullet, the paper preset's, src/world/flat_bullet_rays.hpp)
// against Bullet's own ray test (btCollisionWorld::rayTestSingle, world.rays: bullet-api): equal
// to the last bit (==, not a tolerance) on 10^5 horizontal rays in rooms of every family and of random rotated
// boxes, the motion check and the line of sight on the same rays, whole fans, and random 3D
// segments (tops, bottoms and tilted boxes, which the world never casts but the class accepts).
#include "world/flat_bullet_rays.hpp"

#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/world.hpp"
#include "ray_cases.hpp"
#include "world/static_queries.hpp"

namespace aif {
namespace {

using namespace ray_cases;

// Bit equality of two doubles (== would also accept 0.0 against -0.0).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FlatBulletRays, EqualBulletsApiBitForBitOnRandomRays) {
  const std::vector<Scene> scenes = test_scenes();
  Config flat_config;
  flat_config.plant.collision = CollisionMode::kRay;  // check_motion is the centre ray
  flat_config.world.rays = RayBackend::kBullet;
  Config api_config = flat_config;
  api_config.world.rays = RayBackend::kBulletApi;
  const double z = flat_config.robot.sensor_height;

  RayRng rng(21);
  const int per_scene = 100000 / static_cast<int>(scenes.size()) + 1;
  long total = 0, hits = 0, differ = 0;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    const Scene& s = scenes[k];
    SCOPED_TRACE("scene " + std::to_string(k));
    const World flat(s, flat_config, {s.object[0], s.object[1]});
    const World api(s, api_config, {s.object[0], s.object[1]});
    const std::vector<Box> boxes = boxes_of(s);
    for (int i = 0; i < per_scene; ++i, ++total) {
      const Kind kind = static_cast<Kind>(i % kKinds);
      const Ray r = draw_ray(rng, s, boxes, kind);
      const double rf = cast(flat, r), ra = cast(api, r);
      hits += ra < r.length;
      if (!same_bits(rf, ra)) {
        ++differ;
        ADD_FAILURE() << kKindNames[kind] << " ray from (" << r.from.x << ", " << r.from.y
                      << ") heading " << r.heading << " length " << r.length << ": flat " << rf
                      << " api " << ra;
      }
      const Vec2 to = r.to();
      const World::MotionCheck mf = flat.check_motion({r.from.x, r.from.y, 0.0}, {to.x, to.y, 0.0});
      const World::MotionCheck ma = api.check_motion({r.from.x, r.from.y, 0.0}, {to.x, to.y, 0.0});
      EXPECT_EQ(mf.blocked, ma.blocked);
      EXPECT_TRUE(same_bits(mf.contact.x, ma.contact.x) && same_bits(mf.contact.y, ma.contact.y));
      EXPECT_EQ(flat.line_of_sight(r.from, to, z), api.line_of_sight(r.from, to, z));
    }
  }
  EXPECT_GE(total, 100000);
  EXPECT_EQ(differ, 0);
  // The rays are not trivial: a good share of them hit something.
  EXPECT_GT(hits, total / 3);
}

TEST(FlatBulletRays, FansEqualBulletsApi) {
  // A fan enters each box's frame once for all its rays (FlatBulletRays::fan_fractions): the
  // answers must still be Bullet's, from starts of every kind (anywhere, inside a box, on a
  // face, at an edge), in every test room and in one crowded past the fan's stack buffer.
  Config api_config;
  api_config.world.rays = RayBackend::kBulletApi;
  Config flat_config;
  flat_config.world.rays = RayBackend::kBullet;
  RayRng rng(22);
  std::vector<Scene> scenes = test_scenes();
  // Rooms of 48 boxes (more than the AABB pass's 32 candidates on the stack, fewer than the
  // fan's 64) and of 68 (past the fan's stack buffer: ray by ray).
  auto crowd = [&](std::size_t boxes) {
    Scene s = rotated_boxes_scene(rng, 12.0);
    while (s.obstacles.size() + 4 < boxes) {
      Obstacle o = s.obstacles[s.obstacles.size() % 6];
      o.center = {uniform(rng, 0.0, s.width), uniform(rng, 0.0, s.height)};
      o.yaw_deg = uniform(rng, 0.0, 360.0);
      s.obstacles.push_back(o);
    }
    return s;
  };
  const Scene crowded = crowd(world_detail::FlatBulletRays::kFanBoxes + 4);
  scenes.push_back(crowd(48));
  scenes.push_back(crowded);
  long rays = 0;
  for (const Scene& s : scenes) {
    const World flat(s, flat_config, {s.object[0], s.object[1]});
    const World api(s, api_config, {s.object[0], s.object[1]});
    const std::vector<Box> boxes = boxes_of(s);
    for (int i = 0; i < 60; ++i) {
      const Ray start = draw_ray(rng, s, boxes, static_cast<Kind>(i % kKinds));
      const Pose2 pose{start.from.x, start.from.y, start.heading};
      std::vector<double> angles(17);
      for (std::size_t j = 0; j < angles.size(); ++j) angles[j] = -kPi / 2 + kPi * double(j) / 16;
      std::vector<double> rf(17), ra(17);
      const double range = uniform(rng, 0.1, 6.0);
      flat.cast_rays(pose, angles, range, rf);
      api.cast_rays(pose, angles, range, ra);
      for (std::size_t j = 0; j < rf.size(); ++j, ++rays)
        EXPECT_TRUE(same_bits(rf[j], ra[j])) << "ray " << j << ": flat " << rf[j] << " api " << ra[j];
    }
  }
  EXPECT_GT(boxes_of(crowded).size(), world_detail::FlatBulletRays::kFanBoxes);
  EXPECT_GT(rays, 60000);
}

// Random boxes, any orientation, and segments in any direction: the class on its own against
// StaticQueries over the same triangle twins.
TEST(FlatBulletRays, EqualBulletsApiOnTiltedBoxesAnd3dSegments) {
  RayRng rng(23);
  std::vector<std::unique_ptr<btBoxShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> bodies;
  std::vector<std::unique_ptr<world_detail::BoxRayProxy>> proxies;
  world_detail::FlatBulletRays flat;
  world_detail::StaticQueries api;
  for (int i = 0; i < 12; ++i) {
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(
        btScalar(uniform(rng, 0.02, 1.5)), btScalar(uniform(rng, 0.02, 1.5)),
        btScalar(uniform(rng, 0.02, 1.5)))));
    bodies.push_back(std::make_unique<btCollisionObject>());
    bodies.back()->setCollisionShape(shapes.back().get());
    btQuaternion q(btScalar(uniform(rng, -kPi, kPi)), btScalar(uniform(rng, -1.5, 1.5)),
                   btScalar(uniform(rng, -kPi, kPi)));
    bodies.back()->setWorldTransform(btTransform(
        q, btVector3(btScalar(uniform(rng, 0.0, 6.0)), btScalar(uniform(rng, 0.0, 6.0)),
                     btScalar(uniform(rng, 0.0, 2.0)))));
    proxies.push_back(std::make_unique<world_detail::BoxRayProxy>(*bodies.back()));
    flat.add(*proxies.back());
    api.add(&proxies.back()->object);
  }
  const auto point = [&] {
    return btVector3(btScalar(uniform(rng, -0.5, 6.5)), btScalar(uniform(rng, -0.5, 6.5)),
                     btScalar(uniform(rng, -0.5, 2.5)));
  };
  long hits = 0;
  for (int i = 0; i < 20000; ++i) {
    btVector3 from = point(), to = point();
    if (i % 4 == 1) to.setZ(from.z());                        // horizontal
    if (i % 4 == 2) to = from + btVector3(0, 0, to.z() - from.z());  // vertical
    if (i % 4 == 3) to = from + (to - from) * btScalar(1e-6);       // very short
    const btScalar ff = flat.ray_fraction(from, to), fa = api.ray_fraction(from, to);
    hits += fa < btScalar(1);
    ASSERT_EQ(std::memcmp(&ff, &fa, sizeof ff), 0)
        << "segment " << i << ": flat " << ff << " api " << fa;
  }
  EXPECT_GT(hits, 2000);
}

}  // namespace
}  // namespace aif
