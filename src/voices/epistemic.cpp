#include "epistemic.hpp"

#include "rollout_cells.hpp"

namespace aif {

void EpistemicVoice::prepare(const PlanningContext& ctx) {
  window_means_.begin_step(static_cast<size_t>(ctx.belief.grid.size()));
}

double EpistemicVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  RolloutCells seen;
  double ev = 0.0;
  for (const PlanarState& s : r.states) {
    const int i = g.col(s.x), j = g.row(s.y);
    const double u = window_means_.get(g.index(i, j), [&] {
      return window_mean(ctx.belief.uncertainty, g, i, j, params_.window);
    });
    ev += (seen.first_visit(g.index(i, j)) ? params_.novelty_new : params_.novelty_repeat) * u;
  }
  ev /= static_cast<double>(r.states.size());
  return -params_.gain * ev;
}

}  // namespace aif
