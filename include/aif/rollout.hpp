// A candidate's imagined future, sec 8: s_{t+1:t+H} = f^(H)(mu_t, u) under the learned model.
#pragma once

#include <vector>

#include "aif/plant.hpp"

namespace aif {

struct Rollout {
  int primitive = 0;           // index into the policy library
  Command command;             // held constant over the horizon
  std::vector<PlanarState> states;  // predicted states h = 1..H (states[0] is x_hat_1)
};

// Rolls `u` forward `horizon` steps from `start` with the model; reuses r.states' storage.
void roll_out(Rollout& r, const MotionParams& model, const PlanarState& start, Command u,
              int horizon, double dt, double drag_floor);

}  // namespace aif
