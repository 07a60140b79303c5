// The room generator: every seed gives a valid scene whose home and object are apart and joined
// by a collision-free path, the knobs do what they say, a seed always gives the same room, and
// the YAML it prints reads back bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/oracle.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene_io.hpp"
#include "scene_checks.hpp"

namespace aif {
namespace {

void expect_valid(const Config& c, uint64_t seed) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  const RandomSceneConfig& p = c.random_scene;
  const RandomSceneResult r = random_scene(c, seed);
  const Scene& s = r.scene;
  EXPECT_NO_THROW(validate_scene(s, c, "random"));
  const Vec2 home{s.home[0], s.home[1]}, object{s.object[0], s.object[1]};
  EXPECT_GE(distance(home, object), p.min_separation);
  // Reachable for the robot grown by the clearance, from every corner of the jitter squares.
  testing_checks::expect_reachable_from_jitter_corners(c, s, p.clearance);
  // Every box inside the room; every opening at least min_gap unless flush (or a dead end's own
  // touching walls, or a deliberate narrow gap).
  for (const Obstacle& o : s.obstacles)
    for (double d : footprint_wall_distances(o, s.width, s.height)) EXPECT_GE(d, -1e-9);
  if (p.narrow_gaps == 0 && p.dead_ends == 0)
    for (size_t a = 0; a < s.obstacles.size(); ++a)
      for (size_t b = a + 1; b < s.obstacles.size(); ++b)
        EXPECT_GE(footprint_distance(s.obstacles[a], s.obstacles[b]), p.min_gap - 1e-9);
  // The YAML round trip is exact.
  testing_checks::expect_exact_yaml_round_trip(s);
}

TEST(RandomScene, DefaultKnobsAlwaysGiveValidReachableRooms) {
  const Config c;
  for (uint64_t seed = 0; seed < 200; ++seed) expect_valid(c, seed);
}

TEST(RandomScene, HardKnobsAlwaysGiveValidReachableRooms) {
  Config c;
  RandomSceneConfig& p = c.random_scene;
  p.obstacles = 8;
  p.clutter = 0.2;
  p.clutter_max = 0.3;
  p.min_gap = 0.6;
  p.narrow_gaps = 2;
  p.dead_ends = 1;
  for (uint64_t seed = 0; seed < 40; ++seed) expect_valid(c, seed);
}

TEST(RandomScene, SameSeedSameRoomOtherSeedOtherRoom) {
  const Config c;
  EXPECT_EQ(scene_to_yaml(random_scene(c, 7).scene), scene_to_yaml(random_scene(c, 7).scene));
  EXPECT_NE(scene_to_yaml(random_scene(c, 7).scene), scene_to_yaml(random_scene(c, 8).scene));
}

TEST(RandomScene, ClutterSetsTheCoveredFloor) {
  Config c;
  RandomSceneConfig& p = c.random_scene;
  for (double clutter : {0.05, 0.15, 0.25}) {
    p.clutter = clutter;
    double sum = 0.0;
    for (uint64_t seed = 0; seed < 10; ++seed) sum += floor_coverage(random_scene(c, seed).scene);
    EXPECT_NEAR(sum / 10.0, clutter, 0.2 * clutter + 0.005) << clutter;
  }
  p.clutter = 0.1;
  p.clutter_max = 0.2;
  const RandomSceneResult r = random_scene(c, 3);
  EXPECT_GE(r.clutter, 0.1);
  EXPECT_LE(r.clutter, 0.2);
}

TEST(RandomScene, DeadEndsAndNarrowGapsAreBuilt) {
  Config c;
  RandomSceneConfig& p = c.random_scene;
  p.obstacles = 4;
  p.dead_ends = 1;
  p.narrow_gaps = 1;
  const Scene s = random_scene(c, 11).scene;
  EXPECT_EQ(s.obstacles.size(), 3u + 4u);
  // The dead end's three walls touch; the narrow box stands narrow_gap from a box or a wall.
  EXPECT_EQ(footprint_distance(s.obstacles[0], s.obstacles[1]), 0.0);
  EXPECT_EQ(footprint_distance(s.obstacles[0], s.obstacles[2]), 0.0);
  const Obstacle& narrow = s.obstacles[3];
  double nearest = 1e9;
  for (size_t k = 0; k < s.obstacles.size(); ++k)
    if (k != 3) nearest = std::min(nearest, footprint_distance(narrow, s.obstacles[k]));
  for (double d : footprint_wall_distances(narrow, s.width, s.height))
    if (d > 1e-9) nearest = std::min(nearest, d);
  EXPECT_NEAR(nearest, p.narrow_gap, 0.003);
}

TEST(RandomScene, ImpossibleKnobsAreInputErrors) {
  // One line naming the key, from the key's range or from a check against the robot.
  const std::vector<std::pair<void (*)(RandomSceneConfig&), std::string>> cases = {
      {[](RandomSceneConfig& p) { p.clutter = 0.7; },
       "random scene: random_scene.clutter: expected a number in [0, 0.6], got 0.7"},
      {[](RandomSceneConfig& p) { p.dead_ends = 5; },
       "random scene: random_scene.dead_ends: expected an integer in [0, 4], got 5"},
      {[](RandomSceneConfig& p) { p.narrow_gap = 0.3; },  // below the robot's diameter
       "random scene: random_scene.narrow_gap: expected more than 2 x robot.radius (0.4 m), got "
       "0.3"},
      {[](RandomSceneConfig& p) { p.min_separation = 50.0; },
       "random scene: random_scene.min_separation: expected a distance in [0, "},
      {[](RandomSceneConfig& p) { p.clutter_max = 0.05; },
       "random scene: random_scene.clutter_max: expected at least random_scene.clutter (0.12) or "
       "-1 (no range), got 0.05"},
      {[](RandomSceneConfig& p) { p.narrow_gaps = 7; },
       "random scene: random_scene.narrow_gaps: expected at most random_scene.obstacles (6), got 7"},
      {[](RandomSceneConfig& p) { p.obstacles = 0; },
       "random scene: random_scene.obstacles: clutter > 0 needs at least one box"},
  };
  for (const auto& [change, expected] : cases) {
    Config c;
    change(c.random_scene);
    std::string message;
    try {
      random_scene(c, 0);
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_EQ(message.rfind(expected, 0), 0u) << message;
  }
  Config c;
  RandomSceneConfig& p = c.random_scene;
  p.width = 2.5;
  p.height = 2.5;
  p.obstacles = 20;
  p.clutter = 0.5;
  p.min_separation = 1.0;
  EXPECT_THROW(random_scene(c, 0), InputError);  // 2000 draws fail
}

TEST(RandomScene, KnobsAreConfigKeys) {
  // `--set random_scene.obstacles=3` and a config file shape the room like the fields do.
  Config a;
  apply_config_override("random_scene.obstacles=3", a);
  parse_config_yaml("random_scene: {clutter: 0.05, dead_ends: 1}\n", "room.yaml", a);
  Config b;
  b.random_scene.obstacles = 3;
  b.random_scene.clutter = 0.05;
  b.random_scene.dead_ends = 1;
  EXPECT_EQ(scene_to_yaml(random_scene(a, 4).scene), scene_to_yaml(random_scene(b, 4).scene));
  EXPECT_NE(scene_to_yaml(random_scene(a, 4).scene), scene_to_yaml(random_scene(Config{}, 4).scene));
}

}  // namespace
}  // namespace aif
