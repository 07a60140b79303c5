// Whether the robot's footprint stays out of the walls and the boxes: the containment check
// that long runs (the soak, the fault runs, the tests in the largest room) make at every step.
#pragma once

#include <array>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

// How deep a disc of `radius` (m) centred at p reaches past the room's inner wall faces or into
// the footprint of a box (m): the largest of those depths, 0 when the disc is clear. Exact in
// double; a disc wholly beyond a wall counts as deep as it is past the inner face.
double footprint_intrusion(const Scene& scene, std::array<double, 2> p, double radius);

// What the motion check lets the footprint into a box (m): Bullet's 1 mm box margin rounds a
// box's corners (the footprint comes margin x (sqrt 2 - 1) = 0.4 mm closer to a corner than the
// sharp box allows), and a motion accepted as sliding along a face sinks into it by at most
// 1e-4 of its length (0.03 mm for a 0.3 m step).
inline constexpr double kFootprintIntrusionTolerance = 5e-4;

// The disc the motion check keeps out of walls and boxes: the footprint (robot.radius) under
// plant.collision sweep; under ray (the paper's thin ray between the centres) only the centre.
inline double guarded_radius(const Config& config) {
  return config.plant.collision == CollisionMode::kSweep ? config.robot.radius : 0.0;
}

}  // namespace aif
