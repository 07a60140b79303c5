#include "epistemic.hpp"

#include "aif/object_belief.hpp"
#include "rollout_cells.hpp"

namespace aif {

void EpistemicVoice::prepare(const PlanningContext& ctx) {
  window_means_.begin_step(static_cast<size_t>(ctx.belief.grid.size()));
}

double EpistemicVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  const CellsOn cells(r, g);
  RolloutCells seen;
  double ev = 0.0;
  for (size_t h = 0; h < r.states.size(); ++h) {
    const RolloutCell c = cells[h];
    const double u = window_means_.get(c.k, [&] {
      return window_mean(ctx.belief.uncertainty, g, c.i, c.j, params_.window);
    });
    ev += (seen.first_visit(c.k) ? params_.novelty_new : params_.novelty_repeat) * u;
  }
  ev /= static_cast<double>(r.states.size());
  double j = -params_.gain * ev;
  if (ctx.object_belief && ctx.detection && params_.object_gain_weight > 0.0) {
    const ObjectBelief& b = *ctx.object_belief;
    sight_.begin(b.probability.size());
    double mass = 0.0;
    for (const PlanarState& s : r.states)
      mass += sight_.look(ctx.belief, *ctx.detection, {s.x, s.y, s.theta}, b.probability);
    // A uniform belief puts mass (seen area / room area) on what a look sees, so in a larger
    // room the same look is worth fewer bits while the pragmatic voices' metres are unchanged.
    // Optionally (object_gain_room_area > 0) the weight grows with the room's area to keep the
    // trade-off of the room it was set in; off by default, as it measured no gain in the houses.
    const double area_scale = params_.object_gain_room_area > 0.0
                                  ? g.width * g.height / params_.object_gain_room_area
                                  : 1.0;
    j -= params_.object_gain_weight * area_scale *
         expected_information_gain(mass, ctx.detection->miss_probability,
                                   ctx.detection->false_probability);
  }
  return j;
}

}  // namespace aif
