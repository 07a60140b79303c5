#include "memory.hpp"

#include "rollout_cells.hpp"

namespace aif {

double MemoryVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  const CellsOn cells(r, g);
  RolloutCells seen;
  double sum = 0.0;
  for (size_t h = 0; h < r.states.size(); ++h) {
    const int k = cells[h].k;
    const double factor = seen.first_visit(k) ? 1.0 : params_.repeat_factor;
    sum += factor * ctx.belief.visits[static_cast<size_t>(k)];
  }
  return params_.gamma * sum / static_cast<double>(r.states.size());
}

}  // namespace aif
