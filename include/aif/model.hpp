// The agent's learned transition model, sec 7: same form as the plant, its own parameters,
// adapted online from observed transitions by the small learning rule (18)-(23).
#pragma once

#include "aif/config.hpp"
#include "aif/plant.hpp"

namespace aif {

// What one adaptation step did (for tests and logs).
struct AdaptationResult {
  double error_v = 0.0;      // eps_v, eq (18)
  double error_omega = 0.0;  // eps_omega, eq (19)
  bool adapted_d_turn = false;
};

// Prediction (13)-(17): the motion step under the model's parameters.
PlanarState model_predict(const MotionParams& model, const PlanarState& s, Command u, double dt,
                          double drag_floor);

// One adaptation step from the observed transition s_t --u_t--> s_{t+1}, eqs (18)-(23):
//   a_v   += eta clip(eps_v v_t)
//   b_v   += eta clip(eps_v sign(v_cmd) drag)
//   a_w   += eta clip(eps_w omega_t)
//   b_w   += eta clip(eps_w sign(omega_cmd))
//   d_turn-= eta clip(eps_v sign(v_cmd) b_v |omega_cmd|)   (only when translating and turning,
//            and only while the drag is above its floor: the gradient of (13) in d_turn)
// clip() bounds each term to +/- increment_clip; every parameter is then kept in [min, max].
AdaptationResult model_adapt(MotionParams& model, const ModelConfig& cfg, const PlanarState& s_t,
                             Command u_t, const PlanarState& s_next, double drag_floor);

// Euclidean distance between two parameter vectors (the "model error" against the plant).
double params_distance(const MotionParams& a, const MotionParams& b);

}  // namespace aif
