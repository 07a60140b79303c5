// The default furnished room and the footprint test shared by scene validation and tests.
#include "aif/scene.hpp"

#include <cmath>

#include "aif/math.hpp"

namespace aif {

Scene default_scene() {
  Scene scene;  // 6 m x 6 m, home (0.8, 0.8), object (4.8, 4.8): the struct defaults, sec 2
  // Five furniture-like boxes. The layout keeps every gap between two boxes, or a box and a
  // wall, either closed (flush) or at least 0.78 m wide, so a robot of radius 0.2 m always
  // fits through, and leaves home and object more than 0.5 m from every box so the per-seed
  // jitter of +/-0.2 m cannot push them into one.
  scene.obstacles = {
      // Table across the room's diagonal: the straight line home -> object runs through it.
      {{2.8, 2.9}, {1.4, 0.8}, 0.75, 30.0},
      // Bookshelf flush against the top wall.
      {{1.8, 5.8}, {1.8, 0.4}, 0.90, 0.0},
      // Sofa free-standing in the lower right, 0.8 m from the right wall.
      {{4.4, 1.6}, {1.6, 0.8}, 0.45, 0.0},
      // Small cabinet flush against the left wall.
      {{0.3, 3.2}, {0.6, 0.5}, 0.80, 0.0},
      // Low box beside the object, shielding it from the left.
      {{3.7, 4.9}, {0.5, 0.5}, 0.40, 0.0},
  };
  return scene;
}

bool rectangle_contains(std::array<double, 2> center, std::array<double, 2> size, double yaw_deg,
                        std::array<double, 2> p, double margin) {
  // Express p in the rectangle's frame (rotate by -yaw about the centre), then test the grown
  // extents.
  const double yaw = deg_to_rad(yaw_deg);
  const double dx = p[0] - center[0];
  const double dy = p[1] - center[1];
  const double x = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double y = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  return std::abs(x) <= 0.5 * size[0] + margin && std::abs(y) <= 0.5 * size[1] + margin;
}

bool obstacle_contains(const Obstacle& o, std::array<double, 2> p, double margin) {
  return rectangle_contains(o.center, o.size, o.yaw_deg, p, margin);
}

bool position_clear(const Scene& scene, std::array<double, 2> p, double clearance) {
  if (p[0] < clearance || p[1] < clearance || p[0] > scene.width - clearance ||
      p[1] > scene.height - clearance)
    return false;
  for (const Obstacle& o : scene.obstacles)
    if (obstacle_contains(o, p, clearance)) return false;
  return true;
}

}  // namespace aif
