#include "controllers/reactive.hpp"

#include <algorithm>
#include <cmath>

namespace aif {

Command reactive_command(const ControllerConfig& cfg, const SensingConfig& sensing,
                         const RayFan& fan, const Observation& obs) {
  const double half_fov = 0.5 * deg_to_rad(sensing.fov_deg);
  // Goal behind the fan: turn toward it on the spot.
  if (std::abs(obs.goal_bearing) > half_fov)
    return {0.0, sign(obs.goal_bearing) * cfg.reactive_turn_gain * half_fov};

  int best = -1;
  double best_score = -INFINITY;
  double ahead = sensing.range;  // free range of the rays closest to straight ahead
  for (size_t i = 0; i < obs.ranges.size(); ++i) {
    const double a = fan.angles[i], d = obs.ranges[i];
    if (std::abs(a) <= 0.15) ahead = std::min(ahead, d);
    if (d < cfg.reactive_min_clearance) continue;
    // A ray that reaches past the goal is as good as a clear one.
    const double room = std::min(d, std::max(obs.goal_distance, cfg.reactive_min_clearance));
    const double score = cfg.reactive_goal_weight * std::cos(a - obs.goal_bearing) +
                         cfg.reactive_clearance_weight * room / sensing.range;
    if (score > best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  // Everything blocked: turn toward the side with more room.
  if (best < 0) {
    double left = 0.0, right = 0.0;
    for (size_t i = 0; i < obs.ranges.size(); ++i) (fan.angles[i] > 0 ? left : right) += obs.ranges[i];
    return {0.0, (left >= right ? 1.0 : -1.0) * cfg.reactive_turn_gain * half_fov};
  }
  const double steer = fan.angles[static_cast<size_t>(best)];
  const double room = std::clamp((ahead - cfg.reactive_stop_range) / cfg.reactive_slow_range, 0.0, 1.0);
  // Slow down near the goal too, so the grasp window is not overshot.
  const double near_goal = std::clamp(obs.goal_distance / cfg.reactive_slow_range, 0.2, 1.0);
  return {cfg.reactive_max_v * room * near_goal * std::max(0.0, std::cos(steer)),
          cfg.reactive_turn_gain * steer};
}

}  // namespace aif
