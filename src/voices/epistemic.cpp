#include "epistemic.hpp"

#include "aif/object_belief.hpp"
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
  double j = -params_.gain * ev;
  if (ctx.object_belief && ctx.detection && params_.object_gain_weight > 0.0) {
    const ObjectBelief& b = *ctx.object_belief;
    sight_.begin(b.probability.size());
    double mass = 0.0;
    for (const PlanarState& s : r.states)
      mass += sight_.look(ctx.belief, *ctx.detection, {s.x, s.y, s.theta}, b.probability);
    j -= params_.object_gain_weight *
         expected_information_gain(mass, ctx.detection->miss_probability,
                                   ctx.detection->false_probability);
  }
  return j;
}

}  // namespace aif
