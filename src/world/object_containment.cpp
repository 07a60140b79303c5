#include "world/object_containment.hpp"

#include <algorithm>
#include <cmath>

namespace aif::world_detail {

Vec2 contain_point(Vec2 p, double margin, double room_width, double room_height,
                   const std::vector<Obstacle>& obstacles) {
  for (const Obstacle& o : obstacles) {
    const double yaw = deg_to_rad(o.yaw_deg);
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double dx = p.x - o.center[0], dy = p.y - o.center[1];
    double lx = c * dx + s * dy, ly = -s * dx + c * dy;  // in the box's frame
    const double hx = 0.5 * o.size[0] + margin, hy = 0.5 * o.size[1] + margin;
    const double gap_x = hx - std::abs(lx), gap_y = hy - std::abs(ly);
    if (gap_x <= 0.0 || gap_y <= 0.0) continue;  // outside the grown box
    if (gap_x <= gap_y) lx = std::copysign(hx, lx);
    else ly = std::copysign(hy, ly);
    p = {o.center[0] + c * lx - s * ly, o.center[1] + s * lx + c * ly};
  }
  // The room last: a wall is never given up for a box.
  p.x = std::clamp(p.x, margin, room_width - margin);
  p.y = std::clamp(p.y, margin, room_height - margin);
  return p;
}

}  // namespace aif::world_detail
