#include "clearance.hpp"

#include <algorithm>
#include <cmath>

namespace aif {

double ClearanceVoice::score(const Rollout& r, const PlanningContext& ctx) const {
  const GridGeometry& g = ctx.belief.grid;
  const CellsOn cells(r, g);
  const double radius = params_.radius;
  // The cells whose centres may lie within `radius`: a (2 reach + 1)^2 window.
  const int reach_i = static_cast<int>(std::ceil(radius / g.cell_w()));
  const int reach_j = static_cast<int>(std::ceil(radius / g.cell_h()));
  double sum = 0.0;
  for (size_t h = 0; h < r.states.size(); ++h) {
    const PlanarState& s = r.states[h];
    const RolloutCell c = cells[h];
    const int ci = c.i, cj = c.j;
    double nearest = radius;  // d_h, capped: beyond radius nothing is owed
    for (int j = cj - reach_j; j <= cj + reach_j; ++j) {
      for (int i = ci - reach_i; i <= ci + reach_i; ++i) {
        if (!g.inside(i, j)) continue;
        if (ctx.belief.occupancy[static_cast<size_t>(g.index(i, j))] < params_.occupied) continue;
        nearest = std::min(nearest, std::hypot(g.center_x(i) - s.x, g.center_y(j) - s.y));
      }
    }
    sum += 1.0 - nearest / radius;  // max(0, 1 - d_h / radius)
  }
  return sum / static_cast<double>(r.states.size());
}

}  // namespace aif
