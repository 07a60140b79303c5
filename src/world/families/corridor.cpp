// The corridor family: a room 8-10 m long whose middle is a corridor 1.0-1.4 m wide between two
// thin walls, with home at one end of the corridor and the object at the other. Beside the
// corridor, on both sides, a row of alcoves 0.9-1.3 m deep and 1.6-4 m long, each opening onto
// the corridor through one door: side pockets that an exploring agent may enter and must leave.
// The room's size is the family's own (random_scene.width and height stay at their defaults): its
// length is 8-10 m, its depth the corridor plus the two rows of alcoves and walls (2.96-4.24 m).
#include <vector>

#include "world/families/family.hpp"
#include "world/families/walls.hpp"

namespace aif::families {

namespace {

constexpr double kLengthMin = 8.0, kLengthMax = 10.0;       // the room along the corridor (m)
constexpr double kWidthMin = 1.0, kWidthMax = 1.4;          // the corridor (m)
constexpr double kAlcoveDepthMin = 0.9, kAlcoveDepthMax = 1.3;
// An alcove is 1.6-2.4 m long (the last one what is left: up to 4 m); 1.6 m holds the widest door
// with its jambs between the cross walls.
constexpr double kAlcoveLengthMin = 1.6, kAlcoveLengthMax = 2.4;
constexpr double kThicknessMin = 0.08, kThicknessMax = 0.12;
constexpr double kJambMin = 0.2;   // wall kept between a door and an alcove's end walls (m)
constexpr double kEndReach = 0.5;  // home and the object within this of the corridor's ends (m)

// The cross walls of one row of alcoves along [0, length] and the doors of its side of the
// corridor: alcove ends at 2 mm steps, the last alcove taking what is left (or joining the one
// before when that is shorter than the shortest alcove).
void alcove_row(RoomDraw& d, const Frame& f, double length, double v_room, double v_side,
                double t, std::vector<Obstacle>& cross, std::vector<Door>& doors) {
  std::vector<double> ends;
  double at = 0.0;
  for (;;) {
    const double next = at + round_to(d.rng.uniform(kAlcoveLengthMin, kAlcoveLengthMax), 500.0);
    if (length - next < kAlcoveLengthMin) break;
    ends.push_back(next);
    at = next;
  }
  double lo = 0.0;
  for (size_t k = 0; k <= ends.size(); ++k) {
    const double hi = k < ends.size() ? ends[k] : length;
    const double door = round_to(d.rng.uniform(kAlcoveDoor.min, kAlcoveDoor.max), 500.0);
    const double a = lo + 0.5 * t + kJambMin, b = hi - 0.5 * t - kJambMin - door;
    doors.push_back({round_to(d.rng.uniform(a, b), 500.0), door});
    if (k < ends.size()) {
      const double v0 = v_room < v_side ? v_room - kWallOverlap : v_side;
      const double v1 = v_room < v_side ? v_side : v_room + kWallOverlap;
      for (const Obstacle& o : f.wall_across(ends[k], t, v0, v1, {})) cross.push_back(o);
    }
    lo = hi;
  }
}

}  // namespace

bool draw_corridor(RoomDraw& d) {
  const double length = round_to(d.rng.uniform(kLengthMin, kLengthMax), 50.0);
  const double width = round_to(d.rng.uniform(kWidthMin, kWidthMax), 500.0);
  const double low = round_to(d.rng.uniform(kAlcoveDepthMin, kAlcoveDepthMax), 500.0);
  const double high = round_to(d.rng.uniform(kAlcoveDepthMin, kAlcoveDepthMax), 500.0);
  const double t = round_to(d.rng.uniform(kThicknessMin, kThicknessMax), 500.0);
  const double depth = mm(low + t + width + t + high);
  const bool swap = d.rng.uniform01() < 0.5;  // the corridor along y
  d.set_size(swap ? depth : length, swap ? length : depth);
  const Frame f(swap, d.width(), d.height());  // u along the corridor, v across it

  // Side walls at v = low + t/2 and low + t + width + t/2, their doors into the alcoves.
  const double v_low = mm(low + 0.5 * t), v_high = mm(low + 1.5 * t + width);
  std::vector<Obstacle> cross;
  std::vector<Door> low_doors, high_doors;
  alcove_row(d, f, length, 0.0, mm(low + t), t, cross, low_doors);
  alcove_row(d, f, length, depth, mm(low + t + width), t, cross, high_doors);
  const double u_lo = -kWallOverlap, u_hi = ceil_2mm(length + kWallOverlap);
  std::vector<Obstacle> walls = f.wall_along(v_low, t, u_lo, u_hi, low_doors);
  for (const Obstacle& o : f.wall_along(v_high, t, u_lo, u_hi, high_doors)) walls.push_back(o);
  walls.insert(walls.end(), cross.begin(), cross.end());
  d.add_group(walls);

  // Home at one end of the corridor, the object at the other (either way round).
  const double c0 = mm(low + t), c1 = mm(low + t + width);
  const Rect near = f.rect(0.0, c0, kEndReach + 2.0 * d.wall_margin, c1);
  const Rect far = f.rect(length - kEndReach - 2.0 * d.wall_margin, c0, length, c1);
  const bool home_near = d.rng.uniform01() < 0.5;
  if (c1 - c0 < 2.0 * d.wall_margin) return false;
  const Vec2 home = d.random_point(home_near ? near : far, d.wall_margin);
  const Vec2 object = d.random_point(home_near ? far : near, d.wall_margin);
  if (distance(home, object) < d.p.min_separation) return false;
  d.set_home_and_object(home, object);
  return true;
}

}  // namespace aif::families
