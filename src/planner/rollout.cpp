#include "aif/rollout.hpp"

#include <cmath>

#include "aif/model.hpp"

namespace aif {

void roll_out(Rollout& r, const MotionParams& model, const PlanarState& start, Command u,
              int horizon, double dt, double drag_floor) {
  r.command = u;
  r.cells.clear();  // of the states before
  r.states.resize(static_cast<size_t>(horizon));
  PlanarState s = start;
  for (int h = 0; h < horizon; ++h) {
    s = model_predict(model, s, u, dt, drag_floor);
    r.states[static_cast<size_t>(h)] = s;
  }
}

void trace_headings(HeadingPath& path, const MotionParams& model, const PlanarState& start,
                    double omega_cmd, int horizon, double dt, double cos_start,
                    double sin_start) {
  const auto n = static_cast<size_t>(horizon);
  path.turns.resize(n);
  path.cos_theta.resize(n);
  path.sin_theta.resize(n);
  Turn t{start.omega, start.theta};
  for (size_t h = 0; h < n; ++h) {
    path.cos_theta[h] = h == 0 ? cos_start : std::cos(t.theta);
    path.sin_theta[h] = h == 0 ? sin_start : std::sin(t.theta);
    t = turn_step(model, t.omega, t.theta, omega_cmd, dt);
    path.turns[h] = t;
  }
}

void roll_out_along(Rollout& r, const HeadingPath& path, const MotionParams& model,
                    const PlanarState& start, Command u, double dt, double drag_floor) {
  r.command = u;
  r.cells.clear();  // of the states before
  r.states.resize(path.turns.size());
  PlanarState s = start;
  for (size_t h = 0; h < path.turns.size(); ++h) {
    s = drive_step(model, s, u, dt, drag_floor, path.cos_theta[h], path.sin_theta[h],
                   path.turns[h]);
    r.states[h] = s;
  }
}

void locate_cells(Rollout& r, const GridGeometry& g) {
  r.cells_grid = g;
  r.cells.resize(r.states.size());
  for (size_t h = 0; h < r.states.size(); ++h) {
    const int i = g.col(r.states[h].x), j = g.row(r.states[h].y);
    r.cells[h] = {i, j, g.index(i, j)};
  }
}

}  // namespace aif
