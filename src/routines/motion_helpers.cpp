#include "routines/motion_helpers.hpp"

#include <algorithm>

namespace aif {

double speed_v_command(const MotionParams& m, double v, double v_target, double omega_cmd,
                       double drag_floor, double v_cmd_max) {
  const double gain = m.b_v * turn_drag(omega_cmd, m.d_turn, drag_floor);
  if (gain <= 0.0) return 0.0;
  return clip((v_target - m.a_v * v) / gain, -v_cmd_max, v_cmd_max);
}

double brake_v_command(const MotionParams& m, double v, double omega_cmd, double drag_floor,
                       double v_cmd_max) {
  return speed_v_command(m, v, 0.0, omega_cmd, drag_floor, v_cmd_max);
}

double turn_omega_command(const MotionParams& m, double omega, double angle, int steps, double dt,
                          double omega_cmd_max) {
  if (m.b_w <= 0.0) return 0.0;
  const double target = angle / (std::max(1, steps) * dt);
  return clip((target - m.a_w * omega) / m.b_w, -omega_cmd_max, omega_cmd_max);
}

}  // namespace aif
