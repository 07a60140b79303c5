#include "safety.hpp"

#include <algorithm>

namespace aif {

void SafetyVoice::prepare(const PlanningContext& ctx) {
  window_means_.begin_step(static_cast<size_t>(ctx.belief.grid.size()));
  if (params_.unseen_penalty > 0.0) unseen_shares_.begin_step(static_cast<size_t>(ctx.belief.grid.size()));
}

namespace {

// The share of never-observed cells (uncertainty still 1) in the window around cell (i, j),
// over the window's cells inside the grid (clamped bounds rather than a test per cell: near a
// wall the test would go either way from one cell to the next).
double unseen_share(const Belief& b, int i, int j, int w) {
  const GridGeometry& g = b.grid;
  const int i0 = std::max(0, i - w), i1 = std::min(g.nx - 1, i + w);
  const int j0 = std::max(0, j - w), j1 = std::min(g.ny - 1, j + w);
  if (i0 > i1 || j0 > j1) return 0.0;
  int unseen = 0;
  for (int jj = j0; jj <= j1; ++jj) {
    const double* row = b.uncertainty.data() + static_cast<size_t>(g.index(0, jj));
    for (int ii = i0; ii <= i1; ++ii) unseen += row[ii] >= 1.0;
  }
  return static_cast<double>(unseen) / ((i1 - i0 + 1) * (j1 - j0 + 1));
}

}  // namespace

double SafetyVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  const CellsOn cells(r, g);
  double sum = 0.0;
  for (size_t h = 0; h < r.states.size(); ++h) {
    const RolloutCell c = cells[h];
    const double p = window_means_.get(c.k, [&] {
      return window_mean(ctx.belief.occupancy, g, c.i, c.j, params_.window);
    });
    sum += params_.quadratic * p * p + params_.linear * p;
  }
  double j = sum / static_cast<double>(r.states.size());
  if (params_.unseen_penalty > 0.0) {  // ours: motion into what the rays never saw
    double unseen = 0.0;
    for (size_t h = 0; h < r.states.size(); ++h) {
      const RolloutCell c = cells[h];
      unseen += unseen_shares_.get(c.k, [&] { return unseen_share(ctx.belief, c.i, c.j, params_.window); });
    }
    j += params_.unseen_penalty * unseen / static_cast<double>(r.states.size());
  }
  const bool drives_forward = r.command.v > 0.0;
  if (drives_forward && ctx.observation.touch) j += params_.touch_penalty;
  if (drives_forward && ctx.observation.min_range < params_.near_range) j += params_.near_penalty;
  if (ctx.blocked_direction != 0 && sign(r.command.v) == ctx.blocked_direction)
    j += params_.blocked_penalty;
  return j;
}

}  // namespace aif
