// The zigzag family: two or more parallel thin walls across the room's longer side
// (random_scene.width x height), each with one door at an end, the doors alternating ends, so the
// way from home (before the first wall) to the object (after the last) snakes back and forth
// and the straight line between them runs into a wall. No furniture: the lanes between walls
// (1.5 m or more) are the difficulty.
#include <algorithm>
#include <cmath>
#include <vector>

#include "aif/oracle.hpp"
#include "world/families/family.hpp"
#include "world/families/walls.hpp"

namespace aif::families {

namespace {

constexpr double kThicknessMin = 0.08, kThicknessMax = 0.12;  // the walls (m)
constexpr double kLaneMin = 1.5;   // room per wall along the longer side (m): walls = U / 1.5 - 1
constexpr int kWallsMax = 4;
constexpr double kPlaceJitter = 0.1;  // a wall's shift from even spacing, share of the spacing

// The start of a door at the far end of a wall of length v: the opening from there to the room
// wall is as close to `door` as 2 mm steps allow and inside the family's range.
double far_door_start(double v, double door) {
  double s = ceil_2mm(v - door);
  if (v - s < kZigzagDoor.min) s -= 0.002;
  return s;
}

}  // namespace

int zigzag_walls_max(double longer_side) {
  return std::min(kWallsMax, static_cast<int>(std::floor(longer_side / kLaneMin + 1e-9)) - 1);
}

bool draw_zigzag(RoomDraw& d) {
  const bool swap = d.height() > d.width() || (d.height() == d.width() && d.rng.uniform01() < 0.5);
  const Frame f(swap, d.width(), d.height());
  const double U = f.u_extent, V = f.v_extent;
  const int most = zigzag_walls_max(U);
  const int n = 2 + std::min(most - 2, static_cast<int>(d.rng.uniform01() * (most - 1)));
  const double t = round_to(d.rng.uniform(kThicknessMin, kThicknessMax), 500.0);
  const double spacing = U / (n + 1);
  const bool first_far = d.rng.uniform01() < 0.5;  // the first wall's door at v = V
  std::vector<double> us;
  std::vector<Obstacle> all;
  for (int k = 0; k < n; ++k) {
    const double u = mm(spacing * (k + 1) + d.rng.uniform(-kPlaceJitter, kPlaceJitter) * spacing);
    const double door = round_to(d.rng.uniform(kZigzagDoor.min, kZigzagDoor.max), 500.0);
    const bool far = (k % 2 == 0) == first_far;
    const double lo = -kWallOverlap, hi = ceil_2mm(V + kWallOverlap);
    const std::vector<Obstacle> wall =
        far ? f.wall_across(u, t, lo, far_door_start(V, door), {})
            : f.wall_across(u, t, door, hi, {});
    d.add_group(wall);
    all.insert(all.end(), wall.begin(), wall.end());
    us.push_back(u);
  }
  const Rect before = f.rect(0.0, 0.0, us.front() - 0.5 * t, V);
  const Rect after = f.rect(us.back() + 0.5 * t, 0.0, U, V);
  const bool home_before = d.rng.uniform01() < 0.5;
  const Vec2 home = d.random_point(home_before ? before : after, d.wall_margin);
  const Vec2 object = d.random_point(home_before ? after : before, d.wall_margin);
  if (distance(home, object) < d.p.min_separation) return false;
  Scene walls;
  walls.obstacles = all;
  if (line_clear_of_furniture(walls, home, object)) return false;
  d.set_home_and_object(home, object);
  return true;
}

}  // namespace aif::families
