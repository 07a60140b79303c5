#include "aif/plant.hpp"

#include <cmath>

namespace aif {

Command clip_command(Command u, double v_max, double omega_max) {
  return {clip(u.v, -v_max, v_max), clip(u.omega, -omega_max, omega_max)};
}

double turn_drag(double omega_cmd, double d_turn, double drag_floor) {
  return std::max(drag_floor, 1.0 - d_turn * std::abs(omega_cmd));
}

Turn turn_step(const MotionParams& p, double omega, double theta, double omega_cmd, double dt) {
  Turn t;
  t.omega = p.a_w * omega + p.b_w * omega_cmd;  // (3)
  t.theta = wrap_angle(theta + t.omega * dt);   // (6)
  return t;
}

PlanarState drive_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
                       double drag_floor, double cos_theta, double sin_theta, Turn turn) {
  PlanarState n;
  n.v = p.a_v * s.v + p.b_v * u.v * turn_drag(u.omega, p.d_turn, drag_floor);  // (2)
  n.omega = turn.omega;
  // (4)-(5): the position advances along the heading at the *start* of the step.
  n.x = s.x + n.v * cos_theta * dt;
  n.y = s.y + n.v * sin_theta * dt;
  n.theta = turn.theta;
  return n;
}

PlanarState motion_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
                        double drag_floor) {
  return drive_step(p, s, u, dt, drag_floor, std::cos(s.theta), std::sin(s.theta),
                    turn_step(p, s.omega, s.theta, u.omega, dt));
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
