#include "aif/footprint_intrusion.hpp"

#include <algorithm>
#include <cmath>

#include "aif/math.hpp"

namespace aif {

double footprint_intrusion(const Scene& scene, std::array<double, 2> p, double radius) {
  // Past the inner wall faces, whatever the walls' thickness.
  double depth = std::max({radius - p[0], radius - p[1], p[0] + radius - scene.width,
                           p[1] + radius - scene.height, 0.0});
  for (const Obstacle& o : scene.obstacles) {
    // The centre in the box's frame, folded into its first quadrant: (ex, ey) is how far it
    // lies beyond the faces x = hx and y = hy (negative inside).
    const double yaw = deg_to_rad(o.yaw_deg);
    const double dx = p[0] - o.center[0], dy = p[1] - o.center[1];
    const double ex = std::abs(std::cos(yaw) * dx + std::sin(yaw) * dy) - 0.5 * o.size[0];
    const double ey = std::abs(-std::sin(yaw) * dx + std::cos(yaw) * dy) - 0.5 * o.size[1];
    // Signed distance from the centre to the rectangle: outside, to its nearest point; inside,
    // minus the distance to its nearest face.
    const double outside = std::hypot(std::max(ex, 0.0), std::max(ey, 0.0));
    const double signed_distance = outside + std::min(std::max(ex, ey), 0.0);
    depth = std::max(depth, radius - signed_distance);
  }
  return depth;
}

}  // namespace aif
