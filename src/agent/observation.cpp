#include "aif/observation.hpp"

#include <algorithm>
#include <cmath>

namespace aif {

std::vector<double> ray_angles(const SensingConfig& sensing) {
  const int n = sensing.rays;
  std::vector<double> a(static_cast<size_t>(n), 0.0);
  if (n == 1) return a;
  const double fov = deg_to_rad(sensing.fov_deg);
  for (int i = 0; i < n; ++i) a[static_cast<size_t>(i)] = -0.5 * fov + fov * i / (n - 1);
  return a;
}

RayFan make_ray_fan(const SensingConfig& sensing) {
  RayFan f;
  f.angles = ray_angles(sensing);
  for (double a : f.angles) {
    f.cos.push_back(std::cos(a));
    f.sin.push_back(std::sin(a));
  }
  return f;
}

double bearing_to(const Pose2& pose, Vec2 target) {
  return wrap_angle(std::atan2(target.y - pose.y, target.x - pose.x) - pose.theta);
}

void complete_observation(Observation& o, const SensingConfig& sensing, const PlanarState& s,
                          Vec2 goal) {
  o.min_range = o.ranges.empty() ? sensing.range : *std::min_element(o.ranges.begin(), o.ranges.end());
  o.touch = o.min_range < sensing.touch_range;
  o.goal_distance = distance({s.x, s.y}, goal);
  o.goal_bearing = bearing_to(s.pose(), goal);
  o.v = s.v;
  o.omega = s.omega;
}

}  // namespace aif
