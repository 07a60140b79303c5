#include "aif/plant.hpp"

#include <cmath>

namespace aif {

Command clip_command(Command u, double v_max, double omega_max) {
  return {clip(u.v, -v_max, v_max), clip(u.omega, -omega_max, omega_max)};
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
