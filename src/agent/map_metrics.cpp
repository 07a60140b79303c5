#include "aif/map_metrics.hpp"

#include <cmath>

#include "aif/math.hpp"

namespace aif {

bool cell_overlaps_obstacle(const Obstacle& o, double x0, double y0, double x1, double y1) {
  const double yaw = deg_to_rad(o.yaw_deg);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hx = 0.5 * o.size[0], hy = 0.5 * o.size[1];
  // Corners of both rectangles.
  double a[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  double b[4][2];
  const double sx[4] = {-hx, hx, hx, -hx}, sy[4] = {-hy, -hy, hy, hy};
  for (int k = 0; k < 4; ++k) {
    b[k][0] = o.center[0] + c * sx[k] - s * sy[k];
    b[k][1] = o.center[1] + s * sx[k] + c * sy[k];
  }
  // Candidate separating axes: the square's two and the obstacle's two.
  const double axes[4][2] = {{1, 0}, {0, 1}, {c, s}, {-s, c}};
  constexpr double kTouch = 1e-9;  // touching edges do not count as overlap
  for (const auto& ax : axes) {
    double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      const double pa = a[k][0] * ax[0] + a[k][1] * ax[1];
      const double pb = b[k][0] * ax[0] + b[k][1] * ax[1];
      amin = std::min(amin, pa); amax = std::max(amax, pa);
      bmin = std::min(bmin, pb); bmax = std::max(bmax, pb);
    }
    if (amax <= bmin + kTouch || bmax <= amin + kTouch) return false;
  }
  return true;
}

std::vector<uint8_t> true_occupancy(const Scene& scene, const GridGeometry& g) {
  std::vector<uint8_t> t(static_cast<size_t>(g.size()), 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      uint8_t occ = (i == 0 || j == 0 || i == g.nx - 1 || j == g.ny - 1) ? 1 : 0;
      const double x0 = i * g.cell_w(), y0 = j * g.cell_h();
      for (size_t k = 0; !occ && k < scene.obstacles.size(); ++k)
        occ = cell_overlaps_obstacle(scene.obstacles[k], x0, y0, x0 + g.cell_w(), y0 + g.cell_h());
      t[static_cast<size_t>(g.index(i, j))] = occ;
    }
  return t;
}

MapScore score_map(const Belief& b, const std::vector<uint8_t>& truth) {
  MapScore m;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (b.uncertainty[k] >= 1.0) continue;  // never observed
    ++m.observed_cells;
    const bool predicted = b.logodds[k] > 0.0;
    if (predicted && truth[k]) ++m.true_positive;
    else if (predicted) ++m.false_positive;
    else if (truth[k]) ++m.false_negative;
  }
  const int pp = m.true_positive + m.false_positive, tp_fn = m.true_positive + m.false_negative;
  m.precision = pp ? static_cast<double>(m.true_positive) / pp : 1.0;
  m.recall = tp_fn ? static_cast<double>(m.true_positive) / tp_fn : 1.0;
  return m;
}

}  // namespace aif
