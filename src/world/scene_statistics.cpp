// Statistics of a scene: the share of its floor the furniture covers. See include/aif/oracle.hpp.
#include <algorithm>
#include <cmath>
#include <vector>

#include "aif/oracle.hpp"

namespace aif {

double floor_coverage(const Scene& scene) {
  constexpr double kCell = 0.02;
  const int nx = std::max(1, static_cast<int>(std::lround(scene.width / kCell)));
  const int ny = std::max(1, static_cast<int>(std::lround(scene.height / kCell)));
  const double cx = scene.width / nx, cy = scene.height / ny;
  std::vector<char> covered(static_cast<size_t>(nx) * static_cast<size_t>(ny), 0);
  for (const Obstacle& o : scene.obstacles) {
    // Only the cells under the box's bounding square can be covered by it.
    double bx0 = o.center[0], bx1 = o.center[0], by0 = o.center[1], by1 = o.center[1];
    for (const Vec2& v : footprint_corners(o)) {
      bx0 = std::min(bx0, v.x), bx1 = std::max(bx1, v.x);
      by0 = std::min(by0, v.y), by1 = std::max(by1, v.y);
    }
    // Cell indices clamped in double first: a box far outside the room (x = 1e12) would
    // overflow the int cast.
    const auto cell = [](double v, double size, int n) {
      return static_cast<int>(std::fmin(std::fmax(std::floor(v / size), -1.0), static_cast<double>(n)));
    };
    const int i0 = std::max(0, cell(bx0, cx, nx));
    const int i1 = std::min(nx - 1, cell(bx1, cx, nx));
    const int j0 = std::max(0, cell(by0, cy, ny));
    const int j1 = std::min(ny - 1, cell(by1, cy, ny));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (obstacle_contains(o, {(i + 0.5) * cx, (j + 0.5) * cy}))
          covered[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)] = 1;
  }
  const long n = std::count(covered.begin(), covered.end(), 1);
  return static_cast<double>(n) / (static_cast<double>(nx) * ny);
}

}  // namespace aif
