// Thin interior walls with doors (see walls.hpp).
#include "world/families/walls.hpp"

#include <cmath>

namespace aif::families {

namespace {

// The pieces [a, b] of [lo, hi] between the doors, in order; pieces shorter than 2 mm are left
// out (a door at the very end of a wall).
std::vector<std::array<double, 2>> pieces(double lo, double hi, const std::vector<Door>& doors) {
  std::vector<std::array<double, 2>> out;
  double at = lo;
  for (const Door& d : doors) {
    if (d.start - at >= 0.002) out.push_back({at, d.start});
    at = d.start + d.width;
  }
  if (hi - at >= 0.002) out.push_back({at, hi});
  return out;
}

// One box from a to b along an axis, at `c` across it (swap: the box runs along x).
Obstacle piece_box(double c, double thickness, double a, double b, bool along_x) {
  Obstacle o;
  const double length = round_to(b - a, 500.0), mid = mm(0.5 * (a + b));
  o.center = along_x ? std::array<double, 2>{mid, c} : std::array<double, 2>{c, mid};
  o.size = along_x ? std::array<double, 2>{length, thickness} : std::array<double, 2>{thickness, length};
  o.height = kWallHeight;
  o.yaw_deg = 0.0;
  return o;
}

std::vector<Obstacle> wall(double c, double thickness, double lo, double hi,
                           const std::vector<Door>& doors, bool along_x) {
  std::vector<Obstacle> out;
  for (const auto& [a, b] : pieces(lo, hi, doors)) out.push_back(piece_box(c, thickness, a, b, along_x));
  return out;
}

}  // namespace

double floor_2mm(double x) { return std::floor(x * 500.0 + 1e-9) / 500.0; }
double ceil_2mm(double x) { return std::ceil(x * 500.0 - 1e-9) / 500.0; }

std::vector<Obstacle> vertical_wall(double x, double thickness, double y0, double y1,
                                    const std::vector<Door>& doors) {
  return wall(x, thickness, y0, y1, doors, false);
}

std::vector<Obstacle> horizontal_wall(double y, double thickness, double x0, double x1,
                                      const std::vector<Door>& doors) {
  return wall(y, thickness, x0, x1, doors, true);
}

std::vector<Obstacle> Frame::wall_across(double u, double thickness, double v0, double v1,
                                         const std::vector<Door>& doors) const {
  // Constant u: along y when u = x, along x when u = y.
  return swap ? horizontal_wall(u, thickness, v0, v1, doors) : vertical_wall(u, thickness, v0, v1, doors);
}

std::vector<Obstacle> Frame::wall_along(double v, double thickness, double u0, double u1,
                                        const std::vector<Door>& doors) const {
  return swap ? vertical_wall(v, thickness, u0, u1, doors) : horizontal_wall(v, thickness, u0, u1, doors);
}

}  // namespace aif::families
