// Step 8 of sec 14: the learned model adapts from the observed transition (sec 7.1). A blocked
// step is not evidence of the motion model (the plant's own dynamics did not act), so it is
// skipped, as is everything when model.adapt is off (an ablation).
#include "aif/model.hpp"
#include "stages.hpp"

namespace aif::stages {

void adapt(const EpisodeSetup& setup, EpisodeState& s, const Transition& t) {
  const Config& cfg = setup.config;
  if (t.blocked || !cfg.model.adapt) return;
  model_adapt(s.model, cfg.model, t.before, t.command, t.after, cfg.plant.drag_floor);
}

}  // namespace aif::stages
