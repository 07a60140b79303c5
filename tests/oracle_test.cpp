// The oracle against hand-computed shortest paths: an empty room, one box in the way (a tangent
// path around two rounded corners), gaps just too narrow and just wide enough, a room cut in
// two; and its geometry helpers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "aif/oracle.hpp"
#include "aif/rng.hpp"
#include "aif/scene.hpp"

namespace aif {
namespace {

// Distance from p to the obstacle's footprint (0 inside).
double footprint_gap(const Obstacle& o, std::array<double, 2> p) {
  const double yaw = o.yaw_deg * 3.14159265358979323846 / 180.0;
  const double dx = p[0] - o.center[0], dy = p[1] - o.center[1];
  const double x = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double y = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  return std::hypot(std::max(std::abs(x) - 0.5 * o.size[0], 0.0),
                    std::max(std::abs(y) - 0.5 * o.size[1], 0.0));
}

Scene empty_room() {
  Scene s;
  s.obstacles.clear();
  return s;
}

TEST(Oracle, EmptyRoomRoundTripIsTwiceTheDistance) {
  const Oracle oracle(empty_room(), 0.2);
  const OraclePath p = oracle.round_trip({0.8, 0.8}, {4.8, 4.3});
  ASSERT_TRUE(p.reachable);
  EXPECT_DOUBLE_EQ(p.length, 2.0 * std::hypot(4.0, 3.5));
  EXPECT_EQ(p.waypoints.size(), 3u);
}

// Home (1, 3), object (5, 3), a 1 m x 1 m box centred between them, robot radius r = 0.2. The
// shortest path leaves home on the tangent to the circle of radius r about the box corner
// (2.5, 3.5), follows that circle up to (2.5, 3.7), runs along the grown top edge to
// (3.5, 3.7), and mirrors down to the object.
TEST(Oracle, OneBoxInTheWayMatchesTheTangentPath) {
  Scene s = empty_room();
  s.obstacles.push_back({{3.0, 3.0}, {1.0, 1.0}, 0.6, 0.0});
  const double r = 0.2;
  const double d = std::hypot(1.5, 0.5);
  const double tangent = std::sqrt(d * d - r * r);
  const double arc = r * (std::atan2(0.5, 1.5) + std::asin(r / d));
  const double one_way = 2.0 * (tangent + arc) + 1.0;
  for (int segments : {4, 16}) {
    const Oracle oracle(s, r, segments);
    const OraclePath p = oracle.round_trip({1.0, 3.0}, {5.0, 3.0});
    ASSERT_TRUE(p.reachable);
    // The circumscribed polygon never lets the path cut the true corner ...
    EXPECT_GE(p.length, 2.0 * one_way - 1e-9);
    // ... and costs at most a few millimetres per corner.
    EXPECT_NEAR(p.length, 2.0 * one_way, segments == 4 ? 0.006 : 0.001) << segments;
  }
  // The same box turned by 45 degrees about its centre: a diamond, corners on the line home ->
  // object at x = 3 -/+ sqrt(0.5); the path wraps one rounded vertex at the top (3, 3+sqrt(0.5)).
  s.obstacles[0].yaw_deg = 45.0;
  const Oracle turned(s, r, 16);
  const OraclePath q = turned.shortest_path({1.0, 3.0}, {5.0, 3.0});
  ASSERT_TRUE(q.reachable);
  const double h = std::sqrt(0.5);
  const double dc = std::hypot(2.0, h);
  const double t2 = std::sqrt(dc * dc - r * r);
  const double a2 = r * 2.0 * (std::atan2(h, 2.0) + std::asin(r / dc));
  EXPECT_NEAR(q.length, 2.0 * t2 + a2, 0.002);
}

TEST(Oracle, GapNarrowerThanTheRobotIsClosed) {
  // A wall of two boxes across the room (x = 3), with a gap in the middle of width w.
  auto split = [](double w) {
    Scene s;
    s.obstacles.clear();
    const double lower = 3.0 - 0.5 * w, upper = 3.0 + 0.5 * w;
    s.obstacles.push_back({{3.0, 0.5 * lower}, {0.2, lower}, 0.6, 0.0});
    s.obstacles.push_back({{3.0, 0.5 * (6.0 + upper)}, {0.2, 6.0 - upper}, 0.6, 0.0});
    return s;
  };
  EXPECT_FALSE(Oracle(split(0.39), 0.2).shortest_path({1.0, 3.0}, {5.0, 3.0}).reachable);
  const OraclePath p = Oracle(split(0.41), 0.2).shortest_path({1.0, 3.0}, {5.0, 3.0});
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length, 4.0, 1e-9);  // straight through the middle of the gap
  EXPECT_FALSE(Oracle(split(0.0), 0.2).round_trip({1.0, 3.0}, {5.0, 3.0}).reachable);
}

TEST(Oracle, PathKeepsTheRadiusFromEveryBox) {
  Scene s = default_scene();
  const Oracle oracle(s, 0.2);
  const OraclePath p = oracle.round_trip({0.8, 0.8}, {4.8, 4.8});
  ASSERT_TRUE(p.reachable);
  EXPECT_GT(p.length, 2.0 * std::hypot(4.0, 4.0));  // the table is in the way
  for (size_t k = 0; k + 1 < p.waypoints.size(); ++k)
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const Vec2 a = p.waypoints[k], b = p.waypoints[k + 1];
      const std::array<double, 2> q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      for (const Obstacle& o : s.obstacles) EXPECT_GE(footprint_gap(o, q), 0.2 - 1e-6);
      EXPECT_GE(std::min({q[0], q[1], s.width - q[0], s.height - q[1]}), 0.2 - 1e-9);
    }
}

TEST(Oracle, UnreachableTargetsSnapToTheNearestFreePoint) {
  Scene s = empty_room();
  s.obstacles.push_back({{3.0, 3.0}, {1.0, 1.0}, 0.6, 0.0});
  const Oracle oracle(s, 0.2);
  EXPECT_FALSE(oracle.free({3.0, 3.65}));
  const auto q = oracle.nearest_free({3.0, 3.65});
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->x, 3.0, 1e-6);
  EXPECT_NEAR(q->y, 3.7, 1e-5);
  // An object against the wall: the robot's centre can only come to 0.2 m from it.
  const auto w = oracle.nearest_free({0.05, 1.0});
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->x, 0.2, 1e-9);
}

// No free point lies closer to p than the oracle's answer: a search of a fine grid over the disk
// about p (2 mm; a free region thinner than that could slip through, never a false alarm).
void expect_nearest(const Oracle& oracle, Vec2 p, const std::string& what) {
  const auto q = oracle.nearest_free(p);
  ASSERT_TRUE(q) << what;
  EXPECT_TRUE(oracle.free(*q)) << what;
  const double d = distance(p, *q);
  const double h = 0.002, reach = d - 0.003;
  for (double y = p.y - reach; y <= p.y + reach; y += h)
    for (double x = p.x - reach; x <= p.x + reach; x += h)
      if (distance(p, {x, y}) <= reach && oracle.free({x, y})) {
        ADD_FAILURE() << what << ": (" << x << ", " << y << ") is free and " << distance(p, {x, y})
                      << " m from p, nearer than the answer (" << q->x << ", " << q->y << ") at " << d;
        return;
      }
}

// nearest_free(p) is `expected` (1e-6), and no free point is nearer.
void expect_snap(const Oracle& oracle, Vec2 p, Vec2 expected, const std::string& what) {
  const auto q = oracle.nearest_free(p);
  ASSERT_TRUE(q) << what;
  EXPECT_NEAR(q->x, expected.x, 1e-6) << what;
  EXPECT_NEAR(q->y, expected.y, 1e-6) << what;
  expect_nearest(oracle, p, what);
}

// An object in the inner corner of an L of two boxes: the nearest free point is where the two
// grown edges cross, not a projection onto either edge (tests/data/scenes/L.yaml).
TEST(Oracle, NearestFreeInTheInnerCornerOfTwoBoxes) {
  Scene s = empty_room();
  s.obstacles = {{{3.0, 2.5}, {2.0, 1.0}, 0.5, 0.0}, {{2.5, 3.5}, {1.0, 1.0}, 0.5, 0.0}};
  const Oracle oracle(s, 0.2);
  expect_snap(oracle, {3.1, 3.1}, {3.2, 3.2}, "L corner");  // 0.14 m away, not 0.95
  expect_nearest(oracle, {3.15, 3.05}, "L corner, off the diagonal");
}

TEST(Oracle, NearestFreeWithTouchingAndOverlappingBoxes) {
  // Side by side, sharing the edge x = 3: the grown top edges run along one line.
  Scene row = empty_room();
  row.obstacles = {{{2.5, 2.5}, {1.0, 1.0}, 0.5, 0.0}, {{3.5, 2.5}, {1.0, 1.0}, 0.5, 0.0}};
  const Oracle touching(row, 0.2);
  expect_snap(touching, {3.0, 3.1}, {3.0, 3.2}, "touching");
  expect_nearest(touching, {3.0, 2.5}, "touching, at the seam");
  // A box against the left wall: the nearest free points are where its grown edges meet the
  // room's side x = 0.2.
  Scene wall = empty_room();
  wall.obstacles = {{{0.5, 1.0}, {1.0, 1.0}, 0.5, 0.0}};
  expect_snap(Oracle(wall, 0.2), {0.1, 1.1}, {0.2, 1.7}, "against the wall");
  // Random clusters of overlapping, touching and turned boxes, points inside them.
  Rng rng(7);
  for (int t = 0; t < 40; ++t) {
    Scene s = empty_room();
    const Vec2 c{rng.uniform(1.5, 4.5), rng.uniform(1.5, 4.5)};
    for (int k = 0; k < 4; ++k) {
      const bool flat = rng.uniform01() < 0.5;
      s.obstacles.push_back({{c.x + rng.uniform(-0.8, 0.8), c.y + rng.uniform(-0.8, 0.8)},
                             {rng.uniform(0.2, 1.2), rng.uniform(0.2, 1.2)}, 0.5,
                             flat ? 0.0 : rng.uniform(0.0, 180.0)});
    }
    const Oracle oracle(s, 0.2);
    const Vec2 p{c.x + rng.uniform(-0.8, 0.8), c.y + rng.uniform(-0.8, 0.8)};
    expect_nearest(oracle, p, "cluster " + std::to_string(t));
  }
}

// Strictly inside the convex CCW polygon by more than 1e-7 (the oracle's own tolerance), tested
// against every polygon: what the oracle's grid of cells must agree with.
bool inside_any(const Oracle& oracle, Vec2 p) {
  for (const auto& poly : oracle.polygons()) {
    bool inside = true;
    for (size_t i = 0; i < poly.size() && inside; ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      inside = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / distance(a, b) > 1e-7;
    }
    if (inside) return true;
  }
  return false;
}

// A room of many boxes of every size (long thin walls across it too), to check the grid the
// oracle files them in: it must find every box near a point or a path, however it is filed.
Scene crowded_room(Rng& rng, int boxes) {
  Scene s = empty_room();
  s.width = 20.0;
  s.height = 14.0;
  for (int k = 0; k < boxes; ++k) {
    const bool wall = k % 10 == 0;
    s.obstacles.push_back({{rng.uniform(-1.0, 21.0), rng.uniform(-1.0, 15.0)},
                           {wall ? rng.uniform(5.0, 18.0) : rng.uniform(0.05, 0.8),
                            wall ? 0.1 : rng.uniform(0.05, 0.8)},
                           0.5, rng.uniform(-180.0, 180.0)});
  }
  return s;
}

TEST(Oracle, TheGridOfCellsMissesNoBox) {
  Rng rng(11);
  for (int t = 0; t < 4; ++t) {
    const Scene s = crowded_room(rng, 150);
    const Oracle oracle(s, 0.2);
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p{rng.uniform(0.2, 19.8), rng.uniform(0.2, 13.8)};
      ASSERT_EQ(oracle.free(p), !inside_any(oracle, p)) << "room " << t << " at (" << p.x << ", " << p.y << ")";
    }
    // Every leg of a path found among them keeps out of every grown box (sampled every 5 mm).
    for (int i = 0; i < 10; ++i) {
      const OraclePath path = oracle.shortest_path({rng.uniform(0.2, 19.8), rng.uniform(0.2, 13.8)},
                                                   {rng.uniform(0.2, 19.8), rng.uniform(0.2, 13.8)});
      for (size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
        const Vec2 a = path.waypoints[k], b = path.waypoints[k + 1];
        const int samples = 1 + static_cast<int>(distance(a, b) / 0.005);
        for (int j = 1; j < samples; ++j) {
          const double u = static_cast<double>(j) / samples;
          const Vec2 q{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
          ASSERT_FALSE(inside_any(oracle, q)) << "room " << t << " path " << i << " leg " << k;
        }
      }
    }
  }
}

TEST(Oracle, BoxesGivenTwiceChangeNothing) {
  Rng rng(12);
  const Scene once = crowded_room(rng, 60);
  Scene twice = once;
  twice.obstacles.insert(twice.obstacles.end(), once.obstacles.begin(), once.obstacles.end());
  const Oracle a(once, 0.2), b(twice, 0.2);
  EXPECT_EQ(b.polygons().size(), a.polygons().size());
  for (int i = 0; i < 10; ++i) {
    const Vec2 from{rng.uniform(0.2, 19.8), rng.uniform(0.2, 13.8)}, to{rng.uniform(0.2, 19.8), rng.uniform(0.2, 13.8)};
    const OraclePath p = a.shortest_path(from, to), q = b.shortest_path(from, to);
    EXPECT_EQ(p.reachable, q.reachable);
    EXPECT_EQ(p.length, q.length);
  }
}

TEST(Oracle, LineClearOfFurniture) {
  Scene s = empty_room();
  s.obstacles = {{{3.0, 3.0}, {0.4, 0.05}, 0.5, 0.0}};
  EXPECT_FALSE(line_clear_of_furniture(s, {3.0, 2.5}, {3.0, 3.5}));  // through the thin wall
  EXPECT_TRUE(line_clear_of_furniture(s, {2.5, 2.5}, {2.5, 3.5}));   // beside it
  EXPECT_TRUE(line_clear_of_furniture(s, {2.5, 3.025}, {3.5, 3.025}));  // along its edge
}

TEST(Oracle, FloorCoverageOfABoxFarAway) {
  Scene s = empty_room();
  s.obstacles = {{{1e12, 3.0}, {1.0, 1.0}, 0.5, 0.0}, {{-1e300, -1e300}, {1.0, 1.0}, 0.5, 30.0}};
  EXPECT_EQ(floor_coverage(s), 0.0);  // and no overflowing cast (UBSan)
}

TEST(Oracle, FootprintHelpers) {
  const Obstacle a{{1.0, 1.0}, {1.0, 1.0}, 0.5, 0.0};
  const Obstacle b{{3.0, 1.0}, {1.0, 1.0}, 0.5, 0.0};
  EXPECT_NEAR(footprint_distance(a, b), 1.0, 1e-12);
  const Obstacle c{{2.0, 1.0}, {1.0, 1.0}, 0.5, 45.0};  // overlaps both
  EXPECT_EQ(footprint_distance(a, c), 0.0);
  const Obstacle d{{1.0, 3.0}, {1.0, 1.0}, 0.5, 45.0};  // diamond: lowest corner at y = 3 - 0.707
  EXPECT_NEAR(footprint_distance(a, d), 3.0 - std::sqrt(0.5) - 1.5, 1e-12);
  const auto walls = footprint_wall_distances(a, 6.0, 6.0);
  EXPECT_NEAR(walls[0], 0.5, 1e-12);
  EXPECT_NEAR(walls[1], 4.5, 1e-12);
  Scene s = empty_room();
  s.obstacles = {{{1.5, 1.5}, {3.0, 3.0}, 0.5, 0.0}};
  EXPECT_NEAR(floor_coverage(s), 0.25, 1e-9);
}

}  // namespace
}  // namespace aif
