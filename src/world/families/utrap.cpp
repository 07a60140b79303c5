// The utrap family: in a room of random_scene.width x height, one large U of three thin walls
// (opening 1.6-2.4 m, arms 1.2-1.8 m) at a random place and yaw, its opening toward home and the
// object behind its back wall: the straight line from home to the object runs into the U, the
// classic local minimum of an agent that follows the straight-line distance. One or two
// furniture boxes elsewhere.
#include <cmath>
#include <vector>

#include "aif/oracle.hpp"
#include "world/families/family.hpp"

namespace aif::families {

namespace {

constexpr double kInnerMin = 1.6, kInnerMax = 2.4;   // the opening (m)
constexpr double kDepthMin = 1.2, kDepthMax = 1.8;   // the arms (m)
constexpr double kWallMin = 0.08, kWallMax = 0.14;   // thickness (m)
constexpr double kHomeMin = 0.8, kHomeMax = 1.5;     // home in front of the opening (m)
constexpr double kObjectMin = 0.7, kObjectMax = 1.3; // the object behind the back wall (m)
constexpr double kSideShare = 0.25;  // sideways offset of both from the axis, share of the opening
constexpr double kBoxAreaMin = 0.25, kBoxAreaMax = 0.6;
constexpr double kFlushShare = 0.35;

bool inside(const RoomDraw& d, Vec2 p) {
  const double m = d.wall_margin;
  return p.x >= m && p.x <= d.width() - m && p.y >= m && p.y <= d.height() - m;
}

}  // namespace

bool draw_utrap(RoomDraw& d) {
  const double wall = round_to(d.rng.uniform(kWallMin, kWallMax), 250.0);
  const double inner = round_to(d.rng.uniform(kInnerMin, kInnerMax), 500.0);
  const double depth = round_to(d.rng.uniform(kDepthMin, kDepthMax), 500.0);
  const double yaw_deg = round_to(d.rng.uniform(-180.0, 180.0), 10.0);
  const Vec2 c = d.random_point(d.room(), 0.5 * depth);
  // u: from the U's centre out of its opening (toward home); n: across.
  const double ca = std::cos(deg_to_rad(yaw_deg)), sa = std::sin(deg_to_rad(yaw_deg));
  const auto at = [&](double u, double n) { return Vec2{mm(c.x + ca * u - sa * n), mm(c.y + sa * u + ca * n)}; };
  const double home_u = 0.5 * depth + d.rng.uniform(kHomeMin, kHomeMax);
  const double home_n = d.rng.uniform(-kSideShare, kSideShare) * inner;
  const double object_u = -(0.5 * depth + wall + d.rng.uniform(kObjectMin, kObjectMax));
  const double object_n = d.rng.uniform(-kSideShare, kSideShare) * inner;
  const Vec2 home = at(home_u, home_n), object = at(object_u, object_n);
  if (!inside(d, home) || !inside(d, object)) return false;
  if (distance(home, object) < d.p.min_separation) return false;
  d.set_home_and_object(home, object);

  const std::vector<Obstacle> parts = u_walls(c, yaw_deg, inner, depth, wall);
  for (const Obstacle& o : parts)
    if (!d.acceptable(o, d.next_group)) return false;
  Scene u;
  u.obstacles = parts;
  if (line_clear_of_furniture(u, home, object)) return false;
  d.add_group(parts);

  const int boxes = 1 + (d.rng.uniform01() < 0.5 ? 1 : 0);
  for (int k = 0; k < boxes; ++k) d.place_furniture(d.rng.uniform(kBoxAreaMin, kBoxAreaMax), d.room(), kFlushShare);
  return true;
}

}  // namespace aif::families
