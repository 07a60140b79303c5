#include "aif/rollout.hpp"

#include "aif/model.hpp"

namespace aif {

void roll_out(Rollout& r, const MotionParams& model, const PlanarState& start, Command u,
              int horizon, double dt, double drag_floor) {
  r.command = u;
  r.states.resize(static_cast<size_t>(horizon));
  PlanarState s = start;
  for (int h = 0; h < horizon; ++h) {
    s = model_predict(model, s, u, dt, drag_floor);
    r.states[static_cast<size_t>(h)] = s;
  }
}

}  // namespace aif
