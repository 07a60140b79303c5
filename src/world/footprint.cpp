// A box's footprint on the floor: its corners, what crosses it, its distance to another box
// and to the walls. See include/aif/oracle.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "aif/oracle.hpp"
#include "world/polygon_geometry.hpp"

namespace aif {

using polygon::point_segment_distance;
using polygon::project;
using polygon::segment_crosses;

std::array<Vec2, 4> footprint_corners(const Obstacle& o) {
  const double c = std::cos(deg_to_rad(o.yaw_deg)), s = std::sin(deg_to_rad(o.yaw_deg));
  const double hx = 0.5 * o.size[0], hy = 0.5 * o.size[1];
  const double lx[4] = {-hx, hx, hx, -hx}, ly[4] = {-hy, -hy, hy, hy};
  std::array<Vec2, 4> out;
  for (int k = 0; k < 4; ++k)
    out[k] = {o.center[0] + c * lx[k] - s * ly[k], o.center[1] + s * lx[k] + c * ly[k]};
  return out;
}

bool line_clear_of_furniture(const Scene& scene, Vec2 a, Vec2 b) {
  for (const Obstacle& o : scene.obstacles)
    if (segment_crosses(footprint_corners(o), a, b)) return false;
  return true;
}

double footprint_distance(const Obstacle& a, const Obstacle& b) {
  const auto pa = footprint_corners(a), pb = footprint_corners(b);
  // Separating-axis test over the four edge normals.
  bool separated = false;
  for (const auto* poly : {&pa, &pb})
    for (int k = 0; k < 2 && !separated; ++k) {
      const Vec2 e{(*poly)[k + 1].x - (*poly)[k].x, (*poly)[k + 1].y - (*poly)[k].y};
      const Vec2 axis{-e.y, e.x};
      const auto [alo, ahi] = project(pa, axis);
      const auto [blo, bhi] = project(pb, axis);
      if (ahi <= blo || bhi <= alo) separated = true;
    }
  if (!separated) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, point_segment_distance(pa[i], pb[j], pb[(j + 1) % 4]));
      d = std::min(d, point_segment_distance(pb[i], pa[j], pa[(j + 1) % 4]));
    }
  return d;
}

std::array<double, 4> footprint_wall_distances(const Obstacle& o, double width, double height) {
  std::array<double, 4> d;
  d.fill(std::numeric_limits<double>::infinity());
  for (const Vec2& p : footprint_corners(o)) {
    d[0] = std::min(d[0], p.x);
    d[1] = std::min(d[1], width - p.x);
    d[2] = std::min(d[2], p.y);
    d[3] = std::min(d[3], height - p.y);
  }
  return d;
}

}  // namespace aif
