// Visits, in order, every cell the segment (x0,y0)->(x1,y1) passes through, both ends
// included, after clipping the segment to the grid. `visit(index)` is called once per cell.
// Exact: no sampling, so no cell is skipped and none is counted twice. The scan's inner loop
// (belief.cpp), inlined there: the belief's callers see only integrate_scan.
// Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing" (1987), in 2-D.
#pragma once

#include "aif/grid.hpp"

#include <algorithm>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace aif {

namespace detail {
// Liang-Barsky clip of the segment p0 + t (p1 - p0), t in [0,1], to [0,W] x [0,H].
inline bool clip_segment_to_box(double w, double h, double& x0, double& y0, double& x1,
                                double& y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  // Both ends in the box (most of the sensor's rays): the four quotients below would give
  // t0 = +0 and t1 = 1 (a side behind the start gives q / p <= 0; a side ahead, q >= p > 0 as
  // rounding is monotone, so q / p >= 1), and the ends come out as x0 + 0 dx and x0 + 1 dx.
  // The same numbers, without the divisions.
  if (x0 >= 0.0 && x0 <= w && x1 >= 0.0 && x1 <= w && y0 >= 0.0 && y0 <= h && y1 >= 0.0 &&
      y1 <= h) {
    x1 = x0 + dx;
    y1 = y0 + dy;
    x0 = x0 + 0.0 * dx;
    y0 = y0 + 0.0 * dy;
    return true;
  }
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0, w - x0, y0, h - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
  x1 = x0 + t1 * dx;
  y1 = y0 + t1 * dy;
  x0 = ax;
  y0 = ay;
  return true;
}
}  // namespace detail

// Always inlined: the map update's writer (belief.cpp) then lives in registers through the
// walk; called out of line, the visitor's state is reloaded from memory after every store.
template <typename Visit>
[[gnu::always_inline]] inline void traverse_segment(const GridGeometry& g, double x0, double y0,
                                                    double x1, double y1, Visit&& visit) {
  if (!detail::clip_segment_to_box(g.width, g.height, x0, y0, x1, y1)) return;
  const double cw = g.cell_w(), ch = g.cell_h();
  int i = g.col(x0), j = g.row(y0);
  const int i_end = g.col(x1), j_end = g.row(y1);
  const double dx = x1 - x0, dy = y1 - y0;
  const int step_i = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_j = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Parametric distance (t in [0,1] along the segment) to the first vertical/horizontal
  // cell border, and between borders.
  const double t_delta_x = step_i != 0 ? cw / std::abs(dx) : inf;
  const double t_delta_y = step_j != 0 ? ch / std::abs(dy) : inf;
  double t_max_x = inf, t_max_y = inf;
  if (step_i > 0) t_max_x = ((i + 1) * cw - x0) / dx;
  if (step_i < 0) t_max_x = (i * cw - x0) / dx;
  if (step_j > 0) t_max_y = ((j + 1) * ch - y0) / dy;
  if (step_j < 0) t_max_y = (j * ch - y0) / dy;

  // The walk takes |i_end - i| steps along x and |j_end - j| along y, each toward the end
  // cell: while both axes have steps left, along whichever reaches its next border first
  // (ties along y); once one has none left (drift can leave its border nearer), along the
  // other, in a loop of its own. Counting the steps left guards against floating-point drift
  // at the far end.
  int left_x = std::abs(i_end - i), left_y = std::abs(j_end - j);
  // What a step along x (index 1) or along y (index 0) adds to the cell's index.
  const int add_k[2] = {step_j * g.nx, step_i};
  // The loop's longest chain is the parametric distances': compare them, then add to the
  // nearer. Kept off the branch predictor (on a diagonal ray it is a coin toss each cell, and
  // compilers turn a ?: on doubles into a branch) and as short as it can be: with SSE2 the
  // comparison's mask selects the increment (compare, and, add); elsewhere a table indexed by
  // the comparison does. Adding 0.0 leaves a t_max unchanged but for the sign of a zero,
  // which no comparison sees.
#if defined(__SSE2__)
  __m128d tx = _mm_set_sd(t_max_x), ty = _mm_set_sd(t_max_y);
  const __m128d dtx = _mm_set_sd(t_delta_x), dty = _mm_set_sd(t_delta_y);
#else
  const double add_tx[2] = {0.0, t_delta_x}, add_ty[2] = {t_delta_y, 0.0};
#endif
  int k = g.index(i, j);
  visit(k);
  // While both axes have steps left, the comparison alone picks the axis. The loop counts the
  // steps left less one (both are >= 1 exactly when neither count less one is negative, so
  // when their bitwise or is not).
  int more_x = left_x - 1, more_y = left_y - 1;
  while ((more_x | more_y) >= 0) {
#if defined(__SSE2__)
    const __m128d nearer_mask = _mm_cmplt_sd(tx, ty);  // all ones when x's border is nearer
    // The upper lanes of tx and ty hold +0.0 throughout (_mm_set_sd, and the _sd operations
    // pass the first operand's upper lane through), so the mask's upper sign bit is 0.
    const int nearer_x = _mm_movemask_pd(nearer_mask);
    if (nearer_x > 1) __builtin_unreachable();
    tx = _mm_add_sd(tx, _mm_and_pd(nearer_mask, dtx));
    ty = _mm_add_sd(ty, _mm_andnot_pd(nearer_mask, dty));
#else
    const int nearer_x = t_max_x < t_max_y ? 1 : 0;
    t_max_x += add_tx[nearer_x];
    t_max_y += add_ty[nearer_x];
#endif
    k += add_k[nearer_x];
    more_x -= nearer_x;
    more_y -= 1 - nearer_x;
    visit(k);
  }
  left_x = more_x + 1;
  left_y = more_y + 1;
  // Then straight along the axis that has (the distances decide nothing any more).
  const int rest = left_x + left_y;
  const int add_rest = add_k[left_x != 0 ? 1 : 0];
  for (int n = 0; n < rest; ++n) {
    k += add_rest;
    visit(k);
  }
}

}  // namespace aif
