// A candidate's imagined future, sec 8: s_{t+1:t+H} = f^(H)(mu_t, u) under the learned model.
#pragma once

#include <vector>

#include "aif/grid.hpp"
#include "aif/plant.hpp"

namespace aif {

// A state's cell on the belief grid: column, row and index.
struct RolloutCell {
  int i = 0, j = 0, k = 0;
};

struct Rollout {
  int primitive = 0;           // index into the policy library
  Command command;             // held constant over the horizon
  std::vector<PlanarState> states;  // predicted states h = 1..H (states[0] is x_hat_1)
  // Each state's cell on the grid of the belief the planner scores against, which fills them
  // (locate_cells): the voices read these rather than each dividing the positions by the cell
  // size again. Empty for a rollout made elsewhere (cell_of computes them then).
  std::vector<RolloutCell> cells;
};

// Fills r.cells for the grid g.
void locate_cells(Rollout& r, const GridGeometry& g);

// The cell of state h on g: the planner's, or computed when r carries none.
inline RolloutCell cell_of(const Rollout& r, size_t h, const GridGeometry& g) {
  if (r.cells.size() == r.states.size()) return r.cells[h];
  const int i = g.col(r.states[h].x), j = g.row(r.states[h].y);
  return {i, j, g.index(i, j)};
}

// Rolls `u` forward `horizon` steps from `start` with the model; reuses r.states' storage.
void roll_out(Rollout& r, const MotionParams& model, const PlanarState& start, Command u,
              int horizon, double dt, double drag_floor);

// The same rollouts, with the turn computed once for every command of one turn rate. The turn
// (turn_step: omega and the heading) depends on neither the speed nor the position, so from one
// start all commands with the same omega_cmd go through the same headings, and need their cos
// and sin once: the nine primitives have seven turn rates, and all share the start's heading.
struct HeadingPath {
  std::vector<Turn> turns;                // turns[h]: after step h + 1
  std::vector<double> cos_theta, sin_theta;  // of the heading at the start of step h + 1
};
// The path of `omega_cmd` from `start`, given the cos and sin of start.theta.
void trace_headings(HeadingPath& path, const MotionParams& model, const PlanarState& start,
                    double omega_cmd, int horizon, double dt, double cos_start,
                    double sin_start);
// roll_out(r, model, start, u, path's horizon, dt, drag_floor), bit for bit, along the path
// traced for u.omega from `start`.
void roll_out_along(Rollout& r, const HeadingPath& path, const MotionParams& model,
                    const PlanarState& start, Command u, double dt, double drag_floor);

}  // namespace aif
