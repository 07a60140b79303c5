#include "aif/plant.hpp"

#include <cmath>

namespace aif {

Command clip_command(Command u, double v_max, double omega_max) {
  return {clip(u.v, -v_max, v_max), clip(u.omega, -omega_max, omega_max)};
}

double turn_drag(double omega_cmd, double d_turn, double drag_floor) {
  return std::max(drag_floor, 1.0 - d_turn * std::abs(omega_cmd));
}

PlanarState motion_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
                        double drag_floor) {
  PlanarState n;
  n.v = p.a_v * s.v + p.b_v * u.v * turn_drag(u.omega, p.d_turn, drag_floor);  // (2)
  n.omega = p.a_w * s.omega + p.b_w * u.omega;                                  // (3)
  // (4)-(5): the position advances along the heading at the *start* of the step.
  n.x = s.x + n.v * std::cos(s.theta) * dt;
  n.y = s.y + n.v * std::sin(s.theta) * dt;
  n.theta = wrap_angle(s.theta + n.omega * dt);  // (6)
  return n;
}

PlanarState blocked_step(const PlanarState& current, const PlanarState& proposed, double v_factor,
                         double omega_factor) {
  PlanarState n = proposed;
  n.x = current.x;  // (7)
  n.y = current.y;  // (8)
  n.v = v_factor * proposed.v;              // (9)
  n.omega = omega_factor * proposed.omega;  // (10)
  return n;
}

}  // namespace aif
