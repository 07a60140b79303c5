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
  // Each state's cell on cells_grid, the grid of the belief the planner scores against, which
  // fills them (locate_cells): the voices read these rather than each dividing the positions
  // by the cell size again. Emptied by every roll_out; cell_of computes the cells for a
  // rollout without them, or for another grid.
  std::vector<RolloutCell> cells;
  GridGeometry cells_grid;
};

// Fills r.cells for its states on the grid g.
void locate_cells(Rollout& r, const GridGeometry& g);

// The cells of a rollout's states on g: the planner's when it located them on g (asked once,
// not per state), else computed.
class CellsOn {
 public:
  CellsOn(const Rollout& r, const GridGeometry& g)
      : r_(r), g_(g), located_(r.cells.size() == r.states.size() && r.cells_grid == g) {}
  RolloutCell operator[](size_t h) const {
    if (located_) return r_.cells[h];
    const int i = g_.col(r_.states[h].x), j = g_.row(r_.states[h].y);
    return {i, j, g_.index(i, j)};
  }

 private:
  const Rollout& r_;
  const GridGeometry& g_;
  bool located_;
};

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
