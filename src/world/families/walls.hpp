// Thin interior walls with doors, as the families with rooms build them (divider, zigzag,
// corridor, house): a straight axis-aligned wall is the boxes between its doors. Positions and
// widths are multiples of 2 mm, so every box's centre and size are exact in millimetres and a
// door is exactly as wide as drawn. A wall that meets the room's boundary reaches kWallOverlap
// into the enclosing wall, so no sliver of floor is left between them however the room's size
// rounds.
#pragma once

#include <vector>

#include "aif/math.hpp"
#include "aif/scene.hpp"
#include "world/families/room_draw.hpp"

namespace aif::families {

inline constexpr double kWallOverlap = 0.04;  // (m), less than the enclosing walls' thickness
inline constexpr double kWallHeight = 0.5;    // as the enclosing walls (m)

// x rounded to a multiple of 2 mm (down, up).
double floor_2mm(double x);
double ceil_2mm(double x);

// An opening of a wall: from `start` along the wall, `width` long (m).
struct Door {
  double start = 0.0;
  double width = 0.0;
};

// The room seen along one of its axes: u across the walls a family builds in a row, v along
// them. `swap` false: u = x and v = y; true: u = y and v = x.
struct Frame {
  bool swap = false;
  double u_extent = 0.0, v_extent = 0.0;  // the room along u and v (m)

  Frame(bool swap_axes, double width, double height)
      : swap(swap_axes), u_extent(swap_axes ? height : width), v_extent(swap_axes ? width : height) {}
  Vec2 point(double u, double v) const { return swap ? Vec2{v, u} : Vec2{u, v}; }
  Rect rect(double u0, double v0, double u1, double v1) const {
    return swap ? Rect{v0, u0, v1, u1} : Rect{u0, v0, u1, v1};
  }
  // A wall at u = `u` (its centre line), `thickness` across, running along v from v0 to v1 with
  // `doors` (starts ascending, measured along v from 0).
  std::vector<Obstacle> wall_across(double u, double thickness, double v0, double v1,
                                    const std::vector<Door>& doors) const;
  // A wall at v = `v` running along u from u0 to u1 with `doors` (measured along u).
  std::vector<Obstacle> wall_along(double v, double thickness, double u0, double u1,
                                   const std::vector<Door>& doors) const;
};

// The same in room coordinates: a wall at x = `x` along y (vertical) or at y = `y` along x.
std::vector<Obstacle> vertical_wall(double x, double thickness, double y0, double y1,
                                    const std::vector<Door>& doors);
std::vector<Obstacle> horizontal_wall(double y, double thickness, double x0, double x1,
                                      const std::vector<Door>& doors);

}  // namespace aif::families
