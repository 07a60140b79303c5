// The divider and narrow-door families: the room (random_scene.width x height) split across its
// longer side by one thin wall with one door, home on one side, the object on the other so that
// the straight line between them runs into the wall (a greedy agent that measures straight-line
// distance meets the wall, not the door), and one or two furniture boxes on each side. The two
// families differ only in the door: 0.8-1.0 m for divider, 0.6-0.7 m (for a 0.4 m robot) for
// narrow-door.
#include <vector>

#include "aif/oracle.hpp"
#include "world/families/family.hpp"
#include "world/families/walls.hpp"

namespace aif::families {

namespace {

constexpr double kThicknessMin = 0.08, kThicknessMax = 0.12;  // the wall (m)
constexpr double kJambMin = 0.4;        // wall left on either side of the door (m)
constexpr double kPositionLo = 0.4, kPositionHi = 0.6;  // the wall's place, share of the room
constexpr double kBoxAreaMin = 0.25, kBoxAreaMax = 0.7;  // furniture (m^2)
constexpr double kFlushShare = 0.35;    // share of the boxes flush against a room wall

// Does the straight line a-b run through none of `walls`?
bool line_clear_of(const std::vector<Obstacle>& walls, Vec2 a, Vec2 b) {
  Scene s;
  s.obstacles = walls;
  return line_clear_of_furniture(s, a, b);
}

bool draw_wall_with_one_door(RoomDraw& d, DoorRange doors) {
  // Across the longer side (either way in a square room).
  const bool swap = d.height() > d.width() || (d.height() == d.width() && d.rng.uniform01() < 0.5);
  const Frame f(swap, d.width(), d.height());
  const double U = f.u_extent, V = f.v_extent;
  const double t = round_to(d.rng.uniform(kThicknessMin, kThicknessMax), 500.0);
  const double u = mm(d.rng.uniform(kPositionLo, kPositionHi) * U);
  const double door = round_to(d.rng.uniform(doors.min, doors.max), 500.0);
  const double start = round_to(d.rng.uniform(kJambMin, V - kJambMin - door), 500.0);
  const std::vector<Obstacle> walls =
      f.wall_across(u, t, -kWallOverlap, ceil_2mm(V + kWallOverlap), {{start, door}});
  d.add_group(walls);

  const Rect low = f.rect(0.0, 0.0, u - 0.5 * t, V), high = f.rect(u + 0.5 * t, 0.0, U, V);
  const bool home_low = d.rng.uniform01() < 0.5;
  const Vec2 home = d.random_point(home_low ? low : high, d.wall_margin);
  const Vec2 object = d.random_point(home_low ? high : low, d.wall_margin);
  if (distance(home, object) < d.p.min_separation) return false;
  if (line_clear_of(walls, home, object)) return false;
  d.set_home_and_object(home, object);

  // A little furniture on each side; a box that finds no place is left out.
  for (const Rect& side : {low, high}) {
    const int boxes = 1 + (d.rng.uniform01() < 0.5 ? 1 : 0);
    for (int k = 0; k < boxes; ++k)
      d.place_furniture(d.rng.uniform(kBoxAreaMin, kBoxAreaMax), side, kFlushShare);
  }
  return true;
}

}  // namespace

bool draw_divider(RoomDraw& d) { return draw_wall_with_one_door(d, kDividerDoor); }
bool draw_narrow_door(RoomDraw& d) { return draw_wall_with_one_door(d, kNarrowDoor); }

}  // namespace aif::families
