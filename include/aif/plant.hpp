// The motion model of sec 4.1 as pure functions. The plant (the world's truth) and the agent's
// learned model (sec 7) share this functional form; only the parameters differ.
#pragma once

#include <algorithm>
#include <cmath>

#include "aif/config.hpp"
#include "aif/math.hpp"

namespace aif {

// s_t = [x, y, theta, v, omega], sec 3.
struct PlanarState {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double v = 0.0;
  double omega = 0.0;

  Pose2 pose() const { return {x, y, theta}; }
};

// u_t = [v_cmd, omega_cmd], sec 3.
struct Command {
  double v = 0.0;
  double omega = 0.0;
};

// Clips a command to [-v_max, v_max] x [-omega_max, omega_max], sec 3.
Command clip_command(Command u, double v_max, double omega_max);

// drag(omega_cmd) = max(floor, 1 - d_turn |omega_cmd|), eq (1).
inline double turn_drag(double omega_cmd, double d_turn, double drag_floor) {
  return std::max(drag_floor, 1.0 - d_turn * std::abs(omega_cmd));
}

// One step of eqs (1)-(6) (equivalently (13)-(17) with the model's parameters). The command is
// used as given (clip it first).
PlanarState motion_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
                        double drag_floor);

// motion_step in its two halves, for rollouts that share the second (rollout.hpp). The turn,
// eqs (3) and (6), depends on neither the speed nor the position: commands with one turn rate
// go through the same headings from the same state.
struct Turn {
  double omega;  // omega_{t+1}
  double theta;  // theta_{t+1}
};
// Inline, as the rollouts' inner loop: there the drag factor and the command's gain, the same
// every step of a rollout, are computed once.
inline Turn turn_step(const MotionParams& p, double omega, double theta, double omega_cmd,
                      double dt) {
  Turn t;
  t.omega = p.a_w * omega + p.b_w * omega_cmd;  // (3)
  t.theta = wrap_angle(theta + t.omega * dt);   // (6)
  return t;
}
// The drive, eqs (1)-(2) and (4)-(5), given cos and sin of the heading at the step's start,
// and the turn: the same state motion_step gives.
inline PlanarState drive_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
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

// A blocked step, eqs (7)-(10): position stays at `current`, the heading keeps its proposed
// value, v <- v_factor * v_{t+1}, omega <- omega_factor * omega_{t+1}.
PlanarState blocked_step(const PlanarState& current, const PlanarState& proposed, double v_factor,
                         double omega_factor);

}  // namespace aif
