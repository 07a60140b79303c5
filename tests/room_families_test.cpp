// The room families (random_scene.family, src/world/families/): every family gives valid rooms
// for many seeds, reachable for the robot, each with the property that defines it (measured on
// the scene, not taken from the generator); a seed gives one room; the knobs a family does not
// read are refused; and the furnished family still gives, byte for byte, the rooms of the
// generator before families existed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/oracle.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene_io.hpp"
#include "scene_checks.hpp"
#include "world/families/family.hpp"

namespace aif {
namespace {

constexpr int kSeeds = 50;
constexpr double kTol = 1e-6;

Config family_config(RoomFamily f) {
  Config c;
  c.random_scene.family = f;
  return c;
}

// Thin interior walls (at most 0.14 m across; furniture is 0.2 m or more) and the rest.
bool is_wall(const Obstacle& o) { return std::min(o.size[0], o.size[1]) <= 0.14 + kTol; }
std::vector<Obstacle> walls_of(const Scene& s) {
  std::vector<Obstacle> out;
  for (const Obstacle& o : s.obstacles)
    if (is_wall(o)) out.push_back(o);
  return out;
}

Vec2 home_of(const Scene& s) { return {s.home[0], s.home[1]}; }
Vec2 object_of(const Scene& s) { return {s.object[0], s.object[1]}; }

bool line_clear_of(const std::vector<Obstacle>& boxes, Vec2 a, Vec2 b) {
  Scene s;
  s.obstacles = boxes;
  return line_clear_of_furniture(s, a, b);
}

// An axis-aligned wall piece as an interval along its length, at `at` across it.
struct Piece {
  double at = 0.0, lo = 0.0, hi = 0.0, thickness = 0.0;
};
// The axis-aligned pieces that run along y (vertical) or x, grouped by their centre line.
std::map<double, std::vector<Piece>> lines_of(const std::vector<Obstacle>& walls, bool vertical) {
  std::map<double, std::vector<Piece>> out;
  for (const Obstacle& o : walls) {
    if (o.yaw_deg != 0.0) continue;
    const bool runs_y = o.size[1] > o.size[0];
    if (runs_y != vertical) continue;
    const double at = vertical ? o.center[0] : o.center[1];
    const double c = vertical ? o.center[1] : o.center[0], len = vertical ? o.size[1] : o.size[0];
    out[at].push_back({at, c - 0.5 * len, c + 0.5 * len, vertical ? o.size[0] : o.size[1]});
  }
  for (auto& [at, pieces] : out)
    std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.lo < b.lo; });
  return out;
}

// The gaps between consecutive pieces of a line (its doors), as [lo, hi].
std::vector<std::array<double, 2>> doors_of(const std::vector<Piece>& pieces) {
  std::vector<std::array<double, 2>> out;
  for (size_t k = 1; k < pieces.size(); ++k) out.push_back({pieces[k - 1].hi, pieces[k].lo});
  return out;
}

// What every family's rooms share: valid, home and object apart and free, joined by a path for
// the robot grown by the margin the generator promises, the YAML round trip exact.
void expect_valid(const Config& c, const Scene& s) {
  EXPECT_NO_THROW(validate_scene(s, c, "random"));
  const Vec2 home = home_of(s), object = object_of(s);
  EXPECT_GE(distance(home, object), c.random_scene.min_separation);
  // The clearance (0.1 m), or less through narrow doors: a quarter of what the narrowest door
  // leaves the 0.4 m robot.
  const double margin = families::path_margin(c);
  const RoomFamily f = c.random_scene.family;
  EXPECT_DOUBLE_EQ(margin, f == RoomFamily::kNarrowDoor ? 0.25 * (0.6 - 0.4)
                           : f == RoomFamily::kHouse    ? 0.25 * (0.75 - 0.4)
                                                        : 0.1);
  testing_checks::expect_reachable_from_jitter_corners(c, s, margin);
  // Furniture keeps min_gap from every wall piece and every other box unless flush.
  for (size_t a = 0; a < s.obstacles.size(); ++a) {
    if (is_wall(s.obstacles[a])) continue;
    for (double d : footprint_wall_distances(s.obstacles[a], s.width, s.height)) EXPECT_GE(d, -1e-9);
    for (size_t b = 0; b < s.obstacles.size(); ++b)
      if (b != a && (is_wall(s.obstacles[b]) || b > a))
        EXPECT_GE(footprint_distance(s.obstacles[a], s.obstacles[b]), c.random_scene.min_gap - 1e-9);
  }
  testing_checks::expect_exact_yaml_round_trip(s);
}

// A wall with one door across the room: divider and narrow-door.
void expect_one_door(const Scene& s, families::DoorRange range) {
  const std::vector<Obstacle> walls = walls_of(s);
  ASSERT_EQ(walls.size(), 2u);
  const bool vertical = walls[0].size[1] > walls[0].size[0];
  const auto lines = lines_of(walls, vertical);
  ASSERT_EQ(lines.size(), 1u) << "the two pieces share one centre line";
  const std::vector<Piece>& pieces = lines.begin()->second;
  const double extent = vertical ? s.height : s.width;
  EXPECT_LE(pieces.front().lo, 0.0);   // from wall to wall
  EXPECT_GE(pieces.back().hi, extent);
  const auto doors = doors_of(pieces);
  ASSERT_EQ(doors.size(), 1u);
  const double door = doors[0][1] - doors[0][0];
  EXPECT_GE(door, range.min - kTol);
  EXPECT_LE(door, range.max + kTol);
  // Home and the object on opposite sides, the straight line between them blocked by the wall.
  const double at = lines.begin()->first;
  const double h = vertical ? s.home[0] : s.home[1], o = vertical ? s.object[0] : s.object[1];
  EXPECT_LT((h - at) * (o - at), 0.0);
  EXPECT_FALSE(line_clear_of(walls, home_of(s), object_of(s)));
}

TEST(RandomSceneFamily, EveryFamilyGivesValidReachableRooms) {
  for (RoomFamily f : {RoomFamily::kFurnished, RoomFamily::kDivider, RoomFamily::kZigzag, RoomFamily::kUtrap,
                       RoomFamily::kCorridor, RoomFamily::kNarrowDoor, RoomFamily::kHouse}) {
    const Config c = family_config(f);
    for (uint64_t seed = 0; seed < kSeeds; ++seed) {
      SCOPED_TRACE(std::string(to_string(f)) + " seed " + std::to_string(seed));
      expect_valid(c, random_scene(c, seed).scene);
    }
  }
}

TEST(RandomSceneFamily, SameSeedSameRoomOtherSeedOrFamilyOtherRoom) {
  std::set<std::string> rooms;
  for (RoomFamily f : {RoomFamily::kDivider, RoomFamily::kZigzag, RoomFamily::kUtrap, RoomFamily::kCorridor,
                       RoomFamily::kNarrowDoor, RoomFamily::kHouse}) {
    const Config c = family_config(f);
    for (uint64_t seed : {3u, 4u}) {
      const std::string a = scene_to_yaml(random_scene(c, seed).scene);
      EXPECT_EQ(a, scene_to_yaml(random_scene(c, seed).scene)) << to_string(f);
      rooms.insert(a);
    }
  }
  EXPECT_EQ(rooms.size(), 12u);
}

TEST(RandomSceneFamily, DividerHasOneDoorOfItsWidthBetweenHomeAndObject) {
  const Config c = family_config(RoomFamily::kDivider);
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    expect_one_door(s, families::kDividerDoor);
    // A little furniture on each side: two to four boxes in all.
    const size_t boxes = s.obstacles.size() - walls_of(s).size();
    EXPECT_GE(boxes, 1u);
    EXPECT_LE(boxes, 4u);
  }
}

TEST(RandomSceneFamily, NarrowDoorIsSixToSevenTenthsOfAMetre) {
  const Config c = family_config(RoomFamily::kNarrowDoor);
  double narrowest = 1.0, widest = 0.0;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    expect_one_door(s, families::kNarrowDoor);
    const auto lines = lines_of(walls_of(s), walls_of(s)[0].size[1] > walls_of(s)[0].size[0]);
    const auto door = doors_of(lines.begin()->second)[0];
    narrowest = std::min(narrowest, door[1] - door[0]);
    widest = std::max(widest, door[1] - door[0]);
  }
  EXPECT_GE(narrowest, 0.6 - kTol);
  EXPECT_LE(widest, 0.7 + kTol);
  EXPECT_LT(narrowest, 0.63);  // the whole range is drawn
  EXPECT_GT(widest, 0.67);
}

TEST(RandomSceneFamily, ZigzagDoorsAlternateEnds) {
  const Config c = family_config(RoomFamily::kZigzag);
  std::set<size_t> counts;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    const std::vector<Obstacle> walls = walls_of(s);
    ASSERT_GE(walls.size(), 2u);
    EXPECT_EQ(walls.size(), s.obstacles.size()) << "no furniture";
    const bool vertical = walls[0].size[1] > walls[0].size[0];
    const auto lines = lines_of(walls, vertical);
    ASSERT_EQ(lines.size(), walls.size()) << "parallel walls, one piece each";
    counts.insert(lines.size());
    const double extent = vertical ? s.height : s.width;
    int previous = -1;  // 0: door at the low end, 1: at the high end
    for (const auto& [at, pieces] : lines) {
      const Piece& p = pieces.front();
      const bool low_door = p.lo > 0.0;
      EXPECT_NE(low_door, p.hi < extent) << "exactly one end open";
      const double door = low_door ? p.lo : extent - p.hi;
      EXPECT_GE(door, families::kZigzagDoor.min - kTol);
      EXPECT_LE(door, families::kZigzagDoor.max + kTol);
      const int end = low_door ? 0 : 1;
      if (previous >= 0) EXPECT_NE(end, previous) << "doors alternate ends";
      previous = end;
    }
    // Home before the first wall and the object after the last, or the other way round.
    const double first = lines.begin()->first, last = lines.rbegin()->first;
    const double h = vertical ? s.home[0] : s.home[1], o = vertical ? s.object[0] : s.object[1];
    EXPECT_TRUE((h < first && o > last) || (o < first && h > last));
    EXPECT_FALSE(line_clear_of(walls, home_of(s), object_of(s)));
  }
  EXPECT_EQ(counts, (std::set<size_t>{2, 3})) << "two and three walls in a 6 m room";
}

TEST(RandomSceneFamily, UtrapOpensTowardHomeWithTheObjectBehindIt) {
  const Config c = family_config(RoomFamily::kUtrap);
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    const std::vector<Obstacle> walls = walls_of(s);
    ASSERT_EQ(walls.size(), 3u);
    // The back wall is thin along its own x; the two arms along their own y.
    std::vector<Obstacle> back, arms;
    for (const Obstacle& o : walls) (o.size[0] < o.size[1] ? back : arms).push_back(o);
    ASSERT_EQ(back.size(), 1u);
    ASSERT_EQ(arms.size(), 2u);
    for (const Obstacle& o : walls) EXPECT_EQ(o.yaw_deg, back[0].yaw_deg);
    const double yaw = deg_to_rad(back[0].yaw_deg);
    const Vec2 axis{std::cos(yaw), std::sin(yaw)};  // out of the opening
    const auto along = [&](Vec2 p) { return (p.x - back[0].center[0]) * axis.x + (p.y - back[0].center[1]) * axis.y; };
    const Vec2 arm_mid{0.5 * (arms[0].center[0] + arms[1].center[0]), 0.5 * (arms[0].center[1] + arms[1].center[1])};
    const double tips = along(arm_mid) + 0.5 * arms[0].size[0];
    EXPECT_GT(along(arm_mid), 0.0);
    EXPECT_GT(along(home_of(s)), tips) << "home in front of the opening";
    EXPECT_LT(along(object_of(s)), 0.0) << "the object behind the back wall";
    EXPECT_FALSE(line_clear_of(back, home_of(s), object_of(s))) << "the line runs into the back wall";
    const double inner = footprint_distance(arms[0], arms[1]);
    EXPECT_GE(inner, 1.6 - 0.01);
    EXPECT_LE(inner, 2.4 + 0.01);
  }
}

TEST(RandomSceneFamily, CorridorRunsFromHomeToTheObjectWithAlcoves) {
  const Config c = family_config(RoomFamily::kCorridor);
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    const bool along_x = s.width > s.height;
    const double length = along_x ? s.width : s.height, depth = along_x ? s.height : s.width;
    EXPECT_GE(length, 8.0 - kTol);
    EXPECT_LE(length, 10.0 + kTol);
    EXPECT_GE(depth, 2.96 - kTol);
    EXPECT_LE(depth, 4.24 + kTol);
    const std::vector<Obstacle> walls = walls_of(s);
    EXPECT_EQ(walls.size(), s.obstacles.size()) << "no furniture";
    // The two side walls: the lines along the corridor; between their faces the corridor.
    const auto sides = lines_of(walls, !along_x);
    ASSERT_EQ(sides.size(), 2u);
    const Piece& a = sides.begin()->second.front();
    const Piece& b = sides.rbegin()->second.front();
    const double lo = a.at + 0.5 * a.thickness, hi = b.at - 0.5 * b.thickness;
    EXPECT_GE(hi - lo, 1.0 - kTol);
    EXPECT_LE(hi - lo, 1.4 + kTol);
    // The cross walls between alcoves run across the corridor's direction, each on one side.
    const auto cross = lines_of(walls, along_x);
    EXPECT_GE(cross.size(), 4u);
    for (const auto& [at, pieces] : sides) {
      EXPECT_GE(pieces.size(), 4u) << "alcoves along each side";
      for (const auto& door : doors_of(pieces)) {
        EXPECT_GE(door[1] - door[0], families::kAlcoveDoor.min - kTol);
        EXPECT_LE(door[1] - door[0], families::kAlcoveDoor.max + kTol);
        // Each door opens into one alcove: no cross wall of its side runs into it.
        for (const auto& [c, cross_pieces] : cross)
          for (const Piece& p : cross_pieces)
            if (p.lo <= at && at <= p.hi) EXPECT_TRUE(c + 0.07 < door[0] || c - 0.07 > door[1]) << c;
      }
    }
    // Home and the object in the corridor, at its two ends.
    const double hv = along_x ? s.home[1] : s.home[0], ov = along_x ? s.object[1] : s.object[0];
    EXPECT_TRUE(hv > lo && hv < hi && ov > lo && ov < hi);
    const double hu = along_x ? s.home[0] : s.home[1], ou = along_x ? s.object[0] : s.object[1];
    EXPECT_GE(std::abs(hu - ou), length - 2.0 - kTol);
    EXPECT_TRUE(line_clear_of(walls, home_of(s), object_of(s))) << "the corridor is straight";
  }
}

TEST(RandomSceneFamily, HouseIsAGridOfRoomsJoinedByDoorsWithLoops) {
  const Config c = family_config(RoomFamily::kHouse);
  std::set<int> grids;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = random_scene(c, seed).scene;
    EXPECT_GE(std::min(s.width, s.height), 9.0 - kTol);
    EXPECT_LE(std::max(s.width, s.height), 12.0 + kTol);
    const std::vector<Obstacle> walls = walls_of(s);
    const auto vertical = lines_of(walls, true), horizontal = lines_of(walls, false);
    const int cols = static_cast<int>(vertical.size()) + 1, rows = static_cast<int>(horizontal.size()) + 1;
    EXPECT_TRUE(cols == 3 || cols == 4);
    EXPECT_TRUE(rows == 3 || rows == 4);
    grids.insert(rows * 10 + cols);
    std::vector<double> xs{0.0}, ys{0.0};
    for (const auto& [at, pieces] : vertical) xs.push_back(at);
    for (const auto& [at, pieces] : horizontal) ys.push_back(at);
    xs.push_back(s.width);
    ys.push_back(s.height);
    for (size_t k = 1; k < xs.size(); ++k) EXPECT_GE(xs[k] - xs[k - 1], 2.8 * 0.8 - kTol);
    for (size_t k = 1; k < ys.size(); ++k) EXPECT_GE(ys[k] - ys[k - 1], 2.8 * 0.8 - kTol);
    // Doors in range, each joining the two rooms beside it.
    const auto cell = [&](const std::vector<double>& lines, double x) {
      return static_cast<int>(std::upper_bound(lines.begin(), lines.end(), x) - lines.begin()) - 1;
    };
    std::vector<std::vector<int>> next(static_cast<size_t>(rows * cols));
    int doors = 0;
    for (bool vert : {true, false})
      for (const auto& [at, pieces] : vert ? vertical : horizontal) {
        EXPECT_LE(pieces.front().lo, 0.0);
        EXPECT_GE(pieces.back().hi, vert ? s.height : s.width);
        const int line = cell(vert ? xs : ys, at);
        for (const auto& d : doors_of(pieces)) {
          EXPECT_GE(d[1] - d[0], families::kHouseDoor.min - kTol);
          EXPECT_LE(d[1] - d[0], families::kHouseDoor.max + kTol);
          const int across = cell(vert ? ys : xs, 0.5 * (d[0] + d[1]));
          const int a = vert ? across * cols + line - 1 : (line - 1) * cols + across;
          const int b = vert ? a + 1 : a + cols;
          next[static_cast<size_t>(a)].push_back(b);
          next[static_cast<size_t>(b)].push_back(a);
          ++doors;
        }
      }
    EXPECT_GT(doors, rows * cols - 1) << "a spanning tree and at least one loop";
    // Every room reachable from home's room; the object's two doors or more away.
    const int home = cell(ys, s.home[1]) * cols + cell(xs, s.home[0]);
    const int object = cell(ys, s.object[1]) * cols + cell(xs, s.object[0]);
    std::vector<int> hops(static_cast<size_t>(rows * cols), -1);
    std::queue<int> todo;
    hops[static_cast<size_t>(home)] = 0;
    todo.push(home);
    while (!todo.empty()) {
      const int i = todo.front();
      todo.pop();
      for (int j : next[static_cast<size_t>(i)])
        if (hops[static_cast<size_t>(j)] < 0) {
          hops[static_cast<size_t>(j)] = hops[static_cast<size_t>(i)] + 1;
          todo.push(j);
        }
    }
    for (int h : hops) EXPECT_GE(h, 0);
    EXPECT_GE(hops[static_cast<size_t>(object)], 2);
    EXPECT_GT(s.obstacles.size(), walls.size()) << "furniture in the rooms";
  }
  EXPECT_GT(grids.size(), 1u) << "3 x 3 and larger grids";
}

TEST(RandomSceneFamily, KnobsAFamilyDoesNotReadAreRefused) {
  struct Case {
    RoomFamily family;
    void (*change)(Config&);
    std::string expected;
  };
  const std::vector<Case> cases = {
      {RoomFamily::kDivider, [](Config& c) { c.random_scene.obstacles = 3; },
       "random scene: random_scene.obstacles: the divider family draws its own furniture (one or two boxes a "
       "side); leave this knob at its default"},
      {RoomFamily::kZigzag, [](Config& c) { c.random_scene.dead_ends = 1; },
       "random scene: random_scene.dead_ends: the zigzag family draws its own walls and no furniture; leave "
       "this knob at its default"},
      {RoomFamily::kHouse, [](Config& c) { c.random_scene.width = 10.0; },
       "random scene: random_scene.width: the house family draws its own room size (9-12 m a side); leave "
       "width and height at 6"},
      {RoomFamily::kCorridor, [](Config& c) { c.random_scene.height = 3.0; },
       "random scene: random_scene.height: the corridor family draws its own room size (8-10 m long, "
       "2.96-4.24 m deep); leave width and height at 6"},
      {RoomFamily::kZigzag, [](Config& c) { c.random_scene.width = c.random_scene.height = 4.0; },
       "random scene: random_scene.width: the zigzag family needs a room at least 4.5 m along one side, got "
       "4 x 4"},
      {RoomFamily::kUtrap, [](Config& c) { c.random_scene.height = 4.0; },
       "random scene: random_scene.height: the utrap family needs a room at least 5 m along its shorter "
       "side, got 6 x 4"},
      {RoomFamily::kNarrowDoor, [](Config& c) { c.robot.radius = 0.31; },
       "random scene: robot.radius: the narrow-door family's doors are 0.6 m wide at the narrowest; a robot "
       "0.62 m across does not fit through"},
  };
  for (const Case& k : cases) {
    Config c = family_config(k.family);
    k.change(c);
    std::string message;
    try {
      random_scene(c, 0);
    } catch (const InputError& e) {
      message = e.what();
    }
    EXPECT_EQ(message, k.expected);
  }
  // The keys every family reads still work: a larger divided room.
  Config c = family_config(RoomFamily::kDivider);
  c.random_scene.width = 9.0;
  c.random_scene.min_separation = 4.0;
  const Scene s = random_scene(c, 1).scene;
  EXPECT_EQ(s.width, 9.0);
  expect_valid(c, s);
}

TEST(RandomSceneFamily, FamilyIsAConfigKeyWithItsWords) {
  Config c;
  EXPECT_EQ(std::get<std::string>(config_value(c, "random_scene.family")), "furnished");
  set_config_entry("random_scene.family", "narrow-door", "--family", c);
  EXPECT_EQ(c.random_scene.family, RoomFamily::kNarrowDoor);
  std::string message;
  try {
    set_config_entry("random_scene.family", "maze", "--family", c);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_EQ(message,
            "--family: random_scene.family: expected one of "
            "furnished|divider|zigzag|utrap|corridor|narrow-door|house, got maze");
}

// The rooms of the generator before families existed, as FNV-1a 64 of their YAML for seeds
// 0-49 (default knobs) and 0-39 (the hard knobs of random_scene_test.cpp): computed with the
// binary of the commit before this family work, so furnished rooms cannot drift unnoticed.
constexpr const char* kDefaultRoomsDigest = "c013bc58eaf92f34";
constexpr const char* kHardRoomsDigest = "638840d6264a23ba";

TEST(RandomSceneFamily, FurnishedRoomsAreTheRoomsOfBefore) {
  Config c;
  std::string all;
  for (uint64_t seed = 0; seed < 50; ++seed) all += scene_to_yaml(random_scene(c, seed).scene);
  EXPECT_EQ(fnv1a64_hex(all), kDefaultRoomsDigest);
  RandomSceneConfig& p = c.random_scene;
  p.obstacles = 8;
  p.clutter = 0.2;
  p.clutter_max = 0.3;
  p.min_gap = 0.6;
  p.narrow_gaps = 2;
  p.dead_ends = 1;
  all.clear();
  for (uint64_t seed = 0; seed < 40; ++seed) all += scene_to_yaml(random_scene(c, seed).scene);
  EXPECT_EQ(fnv1a64_hex(all), kHardRoomsDigest);
}

}  // namespace
}  // namespace aif
