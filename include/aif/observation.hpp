// The observation tuple of sec 5: o_t = (ranges, touch, goal bearing, goal distance, [v, w]).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/plant.hpp"

namespace aif {

struct Observation {
  std::vector<double> ranges;  // d_{t,i} in [0, range], one per ray
  double min_range = 0.0;      // min_i d_{t,i}
  bool touch = false;          // min range < touch_range
  double goal_distance = 0.0;  // ||x_goal - x_robot||
  double goal_bearing = 0.0;   // wrap(atan2(yg - y, xg - x) - theta)
  double v = 0.0;              // measured velocities
  double omega = 0.0;
};

// alpha_i uniformly over [-fov/2, fov/2] (rad), relative to the heading; one ray looks ahead.
std::vector<double> ray_angles(const SensingConfig& sensing);

// The fan's angles with their unit directions in the robot frame, computed once per run.
struct RayFan {
  std::vector<double> angles, cos, sin;
};
RayFan make_ray_fan(const SensingConfig& sensing);

// A fan direction (ca, sa) turned by the heading whose cos and sin are (ch, sh): the direction
// the map update walks each ray along, and (world.fan_by_rotation) the one the world casts it
// along. One place for the products and their order, so that both are the same bits.
inline Vec2 turn_direction(double ch, double sh, double ca, double sa) {
  return {ch * ca - sh * sa, sh * ca + ch * sa};
}

// The directions of a fan's rays from one heading theta, as the world casts them: each fan
// direction turned by the heading (by_rotation, world.fan_by_rotation: one sincos for the
// fan), or cos and sin of theta plus the ray's angle (the paper's code). The world's rays and
// the viewer's drawing of them take their directions here. It refers to the fan, which must
// outlive it.
class RayDirections {
 public:
  RayDirections(const RayFan& fan, double theta, bool by_rotation)
      : fan_(fan), theta_(theta), by_rotation_(by_rotation) {
    if (by_rotation_) {
      ch_ = std::cos(theta);
      sh_ = std::sin(theta);
    }
  }
  RayDirections(RayFan&&, double, bool) = delete;  // a temporary fan would be gone
  Vec2 operator()(size_t r) const {
    if (by_rotation_) return turn_direction(ch_, sh_, fan_.cos[r], fan_.sin[r]);
    const double a = theta_ + fan_.angles[r];
    return {std::cos(a), std::sin(a)};
  }
  // How many rays the fan has directions for: its angles, and with by_rotation only as many
  // as it has cos and sin for.
  size_t size() const {
    return by_rotation_ ? std::min({fan_.angles.size(), fan_.cos.size(), fan_.sin.size()})
                        : fan_.angles.size();
  }

 private:
  const RayFan& fan_;
  double theta_;
  bool by_rotation_;
  double ch_ = 1.0, sh_ = 0.0;
};

// Fills every field but the ranges (already measured) from the state and the goal.
void complete_observation(Observation& o, const SensingConfig& sensing, const PlanarState& s,
                          Vec2 goal);

double bearing_to(const Pose2& pose, Vec2 target);

}  // namespace aif
