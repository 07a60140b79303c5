#include "safety.hpp"

namespace aif {

void SafetyVoice::prepare(const PlanningContext& ctx) {
  window_means_.begin_step(static_cast<size_t>(ctx.belief.grid.size()));
}

double SafetyVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  double sum = 0.0;
  for (const PlanarState& s : r.states) {
    const int i = g.col(s.x), j = g.row(s.y);
    const double p = window_means_.get(g.index(i, j), [&] {
      return window_mean(ctx.belief.occupancy, g, i, j, params_.window);
    });
    sum += params_.quadratic * p * p + params_.linear * p;
  }
  double j = sum / static_cast<double>(r.states.size());
  const bool drives_forward = r.command.v > 0.0;
  if (drives_forward && ctx.observation.touch) j += params_.touch_penalty;
  if (drives_forward && ctx.observation.min_range < params_.near_range) j += params_.near_penalty;
  if (ctx.blocked_direction != 0 && sign(r.command.v) == ctx.blocked_direction)
    j += params_.blocked_penalty;
  return j;
}

}  // namespace aif
