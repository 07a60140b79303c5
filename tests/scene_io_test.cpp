// Scenes: the default room's layout promises (blocked straight line, clear home and object, wide
// corridors, a reachable object), the footprint test, YAML round trip and the error messages.
#include "aif/scene_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <fstream>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/math.hpp"
#include "aif/rng.hpp"
#include "aif/scene.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

using P = std::array<double, 2>;

using aif::testing::error_of;

// Exact distance from p to the box footprint (0 inside).
double distance_to(const Obstacle& o, P p) {
  const double yaw = deg_to_rad(o.yaw_deg);
  const double dx = p[0] - o.center[0];
  const double dy = p[1] - o.center[1];
  const double x = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double y = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  return std::hypot(std::max(std::abs(x) - 0.5 * o.size[0], 0.0),
                    std::max(std::abs(y) - 0.5 * o.size[1], 0.0));
}

std::array<P, 4> corners(const Obstacle& o) {
  const double yaw = deg_to_rad(o.yaw_deg);
  std::array<P, 4> out{};
  const double sx[] = {1, 1, -1, -1};
  const double sy[] = {1, -1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    const double x = 0.5 * o.size[0] * sx[i];
    const double y = 0.5 * o.size[1] * sy[i];
    out[i] = {o.center[0] + std::cos(yaw) * x - std::sin(yaw) * y,
              o.center[1] + std::sin(yaw) * x + std::cos(yaw) * y};
  }
  return out;
}

// Distance between two box footprints: 0 when they overlap or touch, else the smallest
// corner-to-box distance (for two disjoint convex polygons a closest pair has a corner in it).
double gap(const Obstacle& a, const Obstacle& b) {
  double d = INFINITY;
  for (const P& c : corners(a)) d = std::min(d, distance_to(b, c));
  for (const P& c : corners(b)) d = std::min(d, distance_to(a, c));
  return d;
}

// The four walls as boxes just outside the room.
std::vector<Obstacle> walls(const Scene& s) {
  const double t = 1.0;
  return {{{-0.5 * t, 0.5 * s.height}, {t, s.height + 2 * t}, 1.0, 0.0},
          {{s.width + 0.5 * t, 0.5 * s.height}, {t, s.height + 2 * t}, 1.0, 0.0},
          {{0.5 * s.width, -0.5 * t}, {s.width + 2 * t, t}, 1.0, 0.0},
          {{0.5 * s.width, s.height + 0.5 * t}, {s.width + 2 * t, t}, 1.0, 0.0}};
}

// Whether a disc of `clearance` can travel from `from` to `to` (4-connected BFS on a 5 cm grid).
bool reachable(const Scene& s, P from, P to, double clearance) {
  const double h = 0.05;
  const int nx = static_cast<int>(s.width / h);
  const int ny = static_cast<int>(s.height / h);
  const auto free = [&](int i, int j) {
    const P p{(i + 0.5) * h, (j + 0.5) * h};
    if (p[0] < clearance || p[0] > s.width - clearance || p[1] < clearance ||
        p[1] > s.height - clearance)
      return false;
    return std::all_of(s.obstacles.begin(), s.obstacles.end(),
                       [&](const Obstacle& o) { return distance_to(o, p) >= clearance; });
  };
  const auto cell = [&](P p) {
    return std::array<int, 2>{static_cast<int>(p[0] / h), static_cast<int>(p[1] / h)};
  };
  const auto start = cell(from);
  const auto goal = cell(to);
  if (!free(start[0], start[1]) || !free(goal[0], goal[1])) return false;
  std::vector<char> seen(static_cast<std::size_t>(nx * ny), 0);
  std::deque<std::array<int, 2>> queue{start};
  seen[static_cast<std::size_t>(start[1] * nx + start[0])] = 1;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    if (i == goal[0] && j == goal[1]) return true;
    for (const auto [di, dj] : {std::array<int, 2>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int a = i + di;
      const int b = j + dj;
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      char& mark = seen[static_cast<std::size_t>(b * nx + a)];
      if (mark || !free(a, b)) continue;
      mark = 1;
      queue.push_back({a, b});
    }
  }
  return false;
}

// ---- the default scene ----

TEST(DefaultScene, IsValidAndFurnished) {
  const Scene s = default_scene();
  EXPECT_NO_THROW(validate_scene(s, Config{}, "default"));
  EXPECT_EQ(s.width, 6.0);
  EXPECT_EQ(s.height, 6.0);
  EXPECT_EQ(s.home, (P{0.8, 0.8}));
  EXPECT_EQ(s.object, (P{4.8, 4.8}));
  ASSERT_EQ(s.obstacles.size(), 5u);
  for (const Obstacle& o : s.obstacles) {
    EXPECT_GE(o.height, 0.4);
    EXPECT_LE(o.height, 0.9);
  }
}

TEST(DefaultScene, StraightLineHomeToObjectIsBlocked) {
  const Scene s = default_scene();
  bool blocked = false;
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    const P p{s.home[0] + t * (s.object[0] - s.home[0]), s.home[1] + t * (s.object[1] - s.home[1])};
    for (const Obstacle& o : s.obstacles) blocked = blocked || obstacle_contains(o, p);
  }
  EXPECT_TRUE(blocked);
}

TEST(DefaultScene, HomeAndObjectAreClearEvenWhenJittered) {
  const Scene s = default_scene();
  for (const Obstacle& o : s.obstacles) {
    EXPECT_FALSE(obstacle_contains(o, s.home, 0.5));
    EXPECT_FALSE(obstacle_contains(o, s.object, 0.5));
  }
  // Every corner of the +/-0.2 m jitter square still passes validation.
  const double j = Config{}.task.jitter;
  for (double dx : {-j, 0.0, j}) {
    for (double dy : {-j, 0.0, j}) {
      Scene moved = s;
      moved.home = {s.home[0] + dx, s.home[1] + dy};
      moved.object = {s.object[0] + dx, s.object[1] + dy};
      EXPECT_NO_THROW(validate_scene(moved, Config{}, "jittered")) << dx << ", " << dy;
    }
  }
}

TEST(DefaultScene, GapsAreClosedOrAtLeast70cm) {
  const Scene s = default_scene();
  std::vector<Obstacle> all = s.obstacles;
  const std::vector<Obstacle> w = walls(s);
  all.insert(all.end(), w.begin(), w.end());
  for (std::size_t a = 0; a < s.obstacles.size(); ++a) {
    for (std::size_t b = a + 1; b < all.size(); ++b) {
      const double d = gap(all[a], all[b]);
      EXPECT_TRUE(d < 1e-9 || d >= 0.7) << "obstacles " << a << " and " << b << ": gap " << d;
    }
  }
}

TEST(DefaultScene, ObjectReachableThroughA70cmCorridor) {
  const Scene s = default_scene();
  EXPECT_TRUE(reachable(s, s.home, s.object, 0.35));
  // Sanity check of the search itself: a wall of furniture across the room blocks it.
  Scene closed = s;
  closed.obstacles.push_back({{3.0, 3.0}, {9.0, 0.2}, 0.6, -45.0});
  EXPECT_FALSE(reachable(closed, s.home, s.object, 0.2));
}

// ---- obstacle_contains ----

TEST(ObstacleContains, AxisAlignedYawedAndGrown) {
  const Obstacle box{{1.0, 1.0}, {2.0, 1.0}, 0.6, 0.0};
  EXPECT_TRUE(obstacle_contains(box, {1.9, 1.4}));
  EXPECT_FALSE(obstacle_contains(box, {2.1, 1.0}));
  EXPECT_TRUE(obstacle_contains(box, {2.1, 1.0}, 0.2));
  EXPECT_FALSE(obstacle_contains(box, {1.0, 1.8}, 0.2));
  const Obstacle turned{{1.0, 1.0}, {2.0, 1.0}, 0.6, 90.0};
  EXPECT_TRUE(obstacle_contains(turned, {1.4, 1.9}));
  EXPECT_FALSE(obstacle_contains(turned, {1.9, 1.4}));
}

// ---- YAML ----

TEST(SceneIo, RoundTrip) {
  Scene s = default_scene();
  s.width = 7.25;
  s.wall_height = 1.0 / 3.0;
  s.obstacles[0].yaw_deg = -12.345;
  const std::string text = scene_to_yaml(s);
  const Scene back = parse_scene_yaml(text, "text");
  EXPECT_EQ(scene_to_yaml(back), text);
  EXPECT_EQ(back.wall_height, 1.0 / 3.0);
  EXPECT_EQ(back.obstacles.size(), s.obstacles.size());
  EXPECT_EQ(back.obstacles[0].yaw_deg, -12.345);

  Scene empty = s;
  empty.obstacles.clear();
  EXPECT_TRUE(parse_scene_yaml(scene_to_yaml(empty), "text").obstacles.empty());
}

TEST(SceneIo, ObjectPriorRoundTripsAndIsOptional) {
  const Scene s = parse_scene_yaml(
      "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\nobject_prior:\n"
      "  background: 0.5\n  regions:\n    - {center: [4.5, 4.5], size: [2, 1], weight: 9}\n"
      "    - {center: [1, 5], size: [1, 1], weight: 0, yaw_deg: 30}\n",
      "prior.yaml");
  ASSERT_TRUE(s.object_prior.has_value());
  EXPECT_EQ(s.object_prior->background, 0.5);
  ASSERT_EQ(s.object_prior->regions.size(), 2u);
  EXPECT_EQ(s.object_prior->regions[0].weight, 9.0);
  EXPECT_EQ(s.object_prior->regions[0].yaw_deg, 0.0);  // absent: 0
  EXPECT_EQ(s.object_prior->regions[1].yaw_deg, 30.0);
  EXPECT_NO_THROW(validate_scene(s, Config{}, "prior.yaml"));
  const std::string text = scene_to_yaml(s);
  EXPECT_EQ(scene_to_yaml(parse_scene_yaml(text, "text")), text);
  // Background alone (1 when absent), and no prior at all: nothing printed for it.
  const Scene bare = parse_scene_yaml(
      "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\nobject_prior: {}\n", "x");
  ASSERT_TRUE(bare.object_prior.has_value());
  EXPECT_EQ(bare.object_prior->background, 1.0);
  EXPECT_TRUE(bare.object_prior->regions.empty());
  EXPECT_EQ(scene_to_yaml(default_scene()).find("object_prior"), std::string::npos);
  EXPECT_FALSE(default_scene().object_prior.has_value());
}

TEST(SceneIo, BadObjectPriorsGiveOneLineNamingTheKey) {
  const std::string head = "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "object_prior: 3\n", "scene.yaml: object_prior: expected a map {background, regions}, got 3"},
      {head + "object_prior: {weight: 2}\n", "scene.yaml: object_prior.weight: unknown key"},
      {head + "object_prior: {background: -1}\n",
       "scene.yaml: object_prior.background: expected a number >= 0, got -1"},
      {head + "object_prior: {regions: 2}\n",
       "scene.yaml: object_prior.regions: expected a list of regions, got 2"},
      {head + "object_prior: {regions: [{center: [1, 1], size: [1, 1]}]}\n",
       "scene.yaml: object_prior.regions[0].weight: missing"},
      {head + "object_prior: {regions: [{center: [1, 1], size: [1, 0], weight: 1}]}\n",
       "scene.yaml: object_prior.regions[0].size: expected two positive numbers, got [1, 0]"},
      {head + "object_prior: {regions: [{center: [1, 1], size: [1, 1], weight: -3}]}\n",
       "scene.yaml: object_prior.regions[0].weight: expected a number >= 0, got -3"},
      {head + "object_prior: {regions: [[1, 1]]}\n",
       "scene.yaml: object_prior.regions[0]: expected a map {center, size, weight, yaw_deg}"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = error_of([&] { parse_scene_yaml(yaml, "scene.yaml"); });
    EXPECT_EQ(message.rfind(expected, 0), 0u) << yaml << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // A prior that weighs no cell: background 0 and the only region too small to hold a centre
  // of the 72 x 72 grid (cells 1/12 m, centres at odd multiples of 1/24 m).
  const Scene none = parse_scene_yaml(
      head + "object_prior: {background: 0, regions: [{center: [3, 3], size: [0.01, 0.01], weight: 5}]}\n",
      "scene.yaml");
  EXPECT_EQ(error_of([&] { validate_scene(none, Config{}, "scene.yaml"); }),
            "scene.yaml: object_prior: no cell of the 72 x 72 map weighs more than 0 (background "
            "0, and no region with a weight holds a cell centre)");
  const auto refused = [&](const std::string& prior) {
    return error_of([&] { validate_scene(parse_scene_yaml(head + prior, "scene.yaml"), Config{}, "scene.yaml"); });
  };
  EXPECT_EQ(refused("object_prior: {regions: [{center: [9, 3], size: [1, 1], weight: 2}]}\n"),
            "scene.yaml: object_prior.regions[0].center: (9, 3) puts the region wholly outside the 6 x 6 room");
  EXPECT_EQ(refused("object_prior: {regions: [{center: [3, 3], size: [1, 1e300], weight: 2}]}\n"),
            "scene.yaml: object_prior.regions[0].size: expected two lengths from 0.001 to 200 m, got (1, 1e+300)");
  EXPECT_EQ(refused("object_prior: {regions: [{center: [3, 3], size: [1, 1], weight: 2, yaw_deg: 400}]}\n"),
            "scene.yaml: object_prior.regions[0].yaw_deg: expected an angle from -360 to 360 degrees, got 400");
  // The object's place (4.8, 4.8) outside every region with background 0: never findable.
  EXPECT_EQ(refused("object_prior: {background: 0, regions: [{center: [2, 2], size: [1, 1], weight: 2}]}\n"),
            "scene.yaml: object_prior: the object's place (4.8, 4.8) weighs 0, so a search could never "
            "find it there (give the background or a region holding it a weight)");
  EXPECT_EQ(refused("object_prior: {background: 0, regions: [{center: [4.8, 4.8], size: [1, 1], weight: 2}]}\n"), "");
  Scene coded = default_scene();
  coded.object_prior = ObjectPrior{.background = std::nan(""), .regions = {}};
  EXPECT_EQ(error_of([&] { validate_scene(coded, Config{}, "code"); }).rfind(
                "code: object_prior.background: expected a weight from 0 to", 0),
            0u);
}

TEST(SceneIo, OptionalFieldsKeepTheirDefaults) {
  const Scene s = parse_scene_yaml(
      "room: {width: 5, height: 4}\nhome: [1, 1]\nobject: [4, 3]\nobstacles:\n  - {center: [2.5, "
      "2], size: [1, 0.5]}\n",
      "mini.yaml");
  EXPECT_EQ(s.width, 5.0);
  EXPECT_EQ(s.height, 4.0);
  EXPECT_EQ(s.wall_thickness, Scene{}.wall_thickness);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].height, 0.6);
  EXPECT_EQ(s.obstacles[0].yaw_deg, 0.0);
  EXPECT_NO_THROW(validate_scene(s, Config{}, "mini.yaml"));
  EXPECT_TRUE(parse_scene_yaml("room: {width: 5, height: 4}\nhome: [1, 1]\nobject: [4, 3]\n", "x")
                  .obstacles.empty());
}

TEST(SceneIo, LoadsFile) {
  const std::string path = ::testing::TempDir() + "scene_io_test_default.yaml";
  std::ofstream(path) << scene_to_yaml(default_scene());
  EXPECT_EQ(scene_to_yaml(load_scene_file(path)), scene_to_yaml(default_scene()));
  const std::string missing = ::testing::TempDir() + "scene_io_test_missing.yaml";
  EXPECT_EQ(error_of([&] { load_scene_file(missing); }), missing + ": cannot open file");
}

TEST(SceneIo, BadScenesGiveOneLineNamingTheKey) {
  const std::string head = "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n";
  const std::string box = "  - {center: [2, 2], size: [1, 1]}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {head + "colour: red\n", "scene.yaml: colour: unknown key"},
      {head + "obstacles:\n" + box + "  - {center: [3, 3], size: [1, 1], colour: red}\n",
       "scene.yaml: obstacles[1].colour: unknown key"},
      {head + "obstacles:\n" + box + box + "  - {center: [3, 3], size: [1, -2]}\n",
       "scene.yaml: obstacles[2].size: expected two positive numbers, got [1, -2]"},
      {head + "obstacles:\n  - {center: [3, 3], size: [1, 1, 1]}\n",
       "scene.yaml: obstacles[0].size: expected two positive numbers, got [1, 1, 1]"},
      {head + "obstacles:\n  - {size: [1, 1]}\n", "scene.yaml: obstacles[0].center: missing"},
      {head + "obstacles:\n  - {center: [3, x], size: [1, 1]}\n",
       "scene.yaml: obstacles[0].center: expected two numbers [x, y], got [3, \"x\"]"},
      {head + "obstacles:\n  - {center: [3, 3], size: [1, 1], height: 0}\n",
       "scene.yaml: obstacles[0].height: expected a positive number, got 0"},
      {head + "obstacles:\n  - {center: [3, 3], size: [1, 1], yaw_deg: .nan}\n",
       "scene.yaml: obstacles[0].yaw_deg: expected a number, got .nan"},
      {head + "obstacles:\n  - [3, 3]\n", "scene.yaml: obstacles[0]: expected a map"},
      {head + "obstacles: 3\n", "scene.yaml: obstacles: expected a list of boxes, got 3"},
      {head + "home: [1, 1]\n", "scene.yaml: home: given twice"},
      {"room: {width: 6, height: 6}\nobject: [4.8, 4.8]\n", "scene.yaml: home: missing"},
      {"room: {width: 6}\nhome: [1, 1]\nobject: [4.8, 4.8]\n", "scene.yaml: room.height: missing"},
      {"room: {width: -6, height: 6}\nhome: [1, 1]\nobject: [4.8, 4.8]\n",
       "scene.yaml: room.width: expected a positive number, got -6"},
      {"room: {width: 6, height: 6, depth: 1}\nhome: [1, 1]\nobject: [4.8, 4.8]\n",
       "scene.yaml: room.depth: unknown key"},
      {"room: 6\nhome: [1, 1]\nobject: [4.8, 4.8]\n", "scene.yaml: room: expected a map"},
      {"room: {width: 6, height: 6}\nhome: 1\nobject: [4.8, 4.8]\n",
       "scene.yaml: home: expected two numbers [x, y], got 1"},
      {"", "scene.yaml: expected a scene map"},
      {"room: {width: 6, height: 6\nhome: [1, 1]\n", "scene.yaml: malformed YAML at line"},
      {head + "obstacles:\n" + [&] {
         std::string many;
         for (int i = 0; i < 1001; ++i) many += box;
         return many;
       }(),
       "scene.yaml: obstacles: 1001 boxes; a scene holds at most 1000"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = error_of([&] { parse_scene_yaml(yaml, "scene.yaml"); });
    EXPECT_EQ(message.rfind(expected, 0), 0u) << yaml << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneIo, ValidateChecksGeometry) {
  const Obstacle box{{2.0, 2.0}, {1.0, 1.0}, 0.6, 0.0};
  const std::vector<std::pair<void (*)(Scene&), std::string>> cases = {
      {[](Scene& s) {
         s.home = {0.1, 0.8};
       },
       "scene.yaml: home: (0.1, 0.8) is not inside the 6 x 6 room with robot.radius (0.2) "
       "clearance"},
      {[](Scene& s) {
         s.object = {4.8, 5.9};
       },
       "scene.yaml: object: (4.8, 5.9) is not inside the 6 x 6 room"},
      {[](Scene& s) {
         s.home = {2.0, 1.35};
       },
       "scene.yaml: home: (2, 1.35) lies inside obstacles[1] grown by robot.radius (0.2)"},
      {[](Scene& s) {
         s.object = {2.0, 2.53};
       },
       "scene.yaml: object: (2, 2.53) lies inside obstacles[1] grown by half of object.size "
       "(0.04)"},
      {[](Scene& s) { s.width = 0.0; },
       "scene.yaml: room.width: expected a positive number, got 0"},
      {[](Scene& s) {
         s.obstacles[0].size = {0.0, 1.0};
       },
       "scene.yaml: obstacles[0].size: expected two positive numbers"},
      {[](Scene& s) {
         s.obstacles[1].center = {1e12, 2.0};
       },
       "scene.yaml: obstacles[1].center: (1e+12, 2) is far outside the 6 x 6 room (expected "
       "within 6 m of it)"},
      {[](Scene& s) {
         s.obstacles[0].center = {3.0, -6.5};
       },
       "scene.yaml: obstacles[0].center: (3, -6.5) is far outside the 6 x 6 room"},
      {[](Scene& s) {
         s.obstacles[1].height = 0.1;  // = robot.sensor_height: the rays pass over it
       },
       "scene.yaml: obstacles[1].height: 0.1 is not above robot.sensor_height (0.1): the rays "
       "would not see it"},
      // Every size and coordinate within SceneLimits (docs/scenes.md, "Limits").
      {[](Scene& s) { s.width = 1e12; },
       "scene.yaml: room.width: expected a length from 0.001 to 100 m, got 1e+12"},
      {[](Scene& s) { s.height = 100.5; },
       "scene.yaml: room.height: expected a length from 0.001 to 100 m, got 100.5"},
      {[](Scene& s) { s.wall_thickness = 1e-9; },
       "scene.yaml: room.wall_thickness: expected a length from 0.001 to 10 m, got 1e-09"},
      {[](Scene& s) { s.wall_height = 1e300; },
       "scene.yaml: room.wall_height: expected a length from 0.001 to 10 m, got 1e+300"},
      {[](Scene& s) { s.wall_height = 0.08; },
       "scene.yaml: room.wall_height: 0.08 is not above robot.sensor_height (0.1): the rays "
       "would not see the walls"},
      {[](Scene& s) { s.obstacles[0].size = {1e12, 0.5}; },
       "scene.yaml: obstacles[0].size: expected two lengths from 0.001 to 200 m, got (1e+12, 0.5)"},
      {[](Scene& s) { s.obstacles[1].size = {0.5, 1e-6}; },
       "scene.yaml: obstacles[1].size: expected two lengths from 0.001 to 200 m, got (0.5, 1e-06)"},
      {[](Scene& s) { s.obstacles[1].height = 1e6; },
       "scene.yaml: obstacles[1].height: expected a length from 0.001 to 10 m, got 1e+06"},
      {[](Scene& s) { s.obstacles[0].yaw_deg = 1e300; },
       "scene.yaml: obstacles[0].yaw_deg: expected an angle from -360 to 360 degrees, got 1e+300"},
      {[](Scene& s) { s.obstacles.resize(1001, s.obstacles[0]); },
       "scene.yaml: obstacles: 1001 boxes; a scene holds at most 1000"},
  };
  for (const auto& [change, expected] : cases) {
    Scene s;
    s.obstacles = {{{4.0, 2.0}, {0.5, 0.5}, 0.6, 0.0}, box};
    ASSERT_NO_THROW(validate_scene(s, Config{}, "scene.yaml"));
    change(s);
    const std::string message = error_of([&] { validate_scene(s, Config{}, "scene.yaml"); });
    EXPECT_EQ(message.rfind(expected, 0), 0u) << "message: " << message;
  }
  // Just outside the grown box is fine: the object needs only its half-size.
  Scene s;
  s.obstacles = {box};
  s.object = {2.0, 2.55};
  EXPECT_NO_THROW(validate_scene(s, Config{}, "scene.yaml"));
}

// The checks must not grow with the square of the boxes: 1000 (the limit) stacked on one spot
// (no vertex strictly inside another: the worst case of the oracle's vertex test, 2.2 s before
// it skipped repeated boxes) and 1000 spread over a large room each validate in well under 2 s.
// The most boxes a scene may hold, stacked in one place and spread over a 40 m room: both valid.
// (How long validation takes is BM_ValidateScene's, bench/world_bench.cpp.)
TEST(SceneIo, AThousandBoxesValidate) {
  Rng rng(5);
  Scene stacked, spread;
  stacked.obstacles.assign(SceneLimits::kMaxObstacles, Obstacle{{3.0, 3.0}, {0.5, 0.5}, 0.6, 0.0});
  spread.width = spread.height = 40.0;
  spread.object = {39.0, 39.0};
  while (spread.obstacles.size() < static_cast<size_t>(SceneLimits::kMaxObstacles)) {
    const Obstacle o{{rng.uniform(2.0, 38.0), rng.uniform(2.0, 38.0)},
                     {rng.uniform(0.1, 0.6), rng.uniform(0.1, 0.6)}, 0.6, rng.uniform(-90.0, 90.0)};
    spread.obstacles.push_back(o);
  }
  for (const Scene* s : {&stacked, &spread})
    EXPECT_NO_THROW(validate_scene(*s, Config{}, "many.yaml")) << (s == &stacked ? "stacked" : "spread");
}

// The scenes of the review (tests/data/scenes): valid ones must pass, closed ones must not.
std::string data_scene(const std::string& name) {
  return std::string(AIF_SOURCE_DIR) + "/tests/data/scenes/" + name;
}

TEST(SceneIo, ObjectInTheInnerCornerOfTwoBoxesIsReachable) {
  // The robot's centre gets to 0.14 m of the object, where the two grown edges cross.
  const Scene s = load_scene_file(data_scene("L.yaml"));
  EXPECT_NO_THROW(validate_scene(s, Config{}, "L.yaml"));
}

TEST(SceneIo, ObjectCagedInThinWallsIsUnreachable) {
  // Four thin walls round the object: the robot comes within grasp range, but through a wall.
  const Scene s = load_scene_file(data_scene("cage.yaml"));
  const std::string message = error_of([&] { validate_scene(s, Config{}, "cage.yaml"); });
  EXPECT_EQ(message.rfind("cage.yaml: object: (3, 3) cannot be reached from home", 0), 0u) << message;
  // Without the left wall the robot can look in between the other two: reachable again.
  Scene open = s;
  ASSERT_EQ(open.obstacles.size(), 4u);
  open.obstacles.pop_back();
  EXPECT_NO_THROW(validate_scene(open, Config{}, "open cage"));
}

}  // namespace
}  // namespace aif
