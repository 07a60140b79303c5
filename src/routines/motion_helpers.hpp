// Commands that make the learned model reach a target in the next step; the scripted routines
// use them to brake and to turn toward a target (the model's inverse, clipped to the limits).
#pragma once

#include "aif/config.hpp"
#include "aif/plant.hpp"

namespace aif {

// v_cmd that the model predicts brings v to v_target next step: solve (13) for v_hat.
double speed_v_command(const MotionParams& model, double v, double v_target, double omega_cmd,
                       double drag_floor, double v_cmd_max);

// The same for v_target = 0: brake.
double brake_v_command(const MotionParams& model, double v, double omega_cmd, double drag_floor,
                       double v_cmd_max);

// omega_cmd that turns by `angle` (rad) spread over `steps` steps: solve (14) for
// omega_hat = angle / (steps dt).
double turn_omega_command(const MotionParams& model, double omega, double angle, int steps,
                          double dt, double omega_cmd_max);

}  // namespace aif
