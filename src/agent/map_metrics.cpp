#include "aif/map_metrics.hpp"

#include <algorithm>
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
    for (int i = 0; i < g.nx; ++i)
      if (i == 0 || j == 0 || i == g.nx - 1 || j == g.ny - 1) t[static_cast<size_t>(g.index(i, j))] = 1;
  // Each box only against the cells under its bounding square (and one more each side for
  // the rounding), so many boxes cost their area, not boxes x cells.
  const auto cell = [](double v, double size, int n) {
    // Clamped in double first: a box far outside the room cannot overflow the int.
    return static_cast<int>(std::fmin(std::fmax(std::floor(v / size), -1.0), static_cast<double>(n)));
  };
  for (const Obstacle& o : scene.obstacles) {
    const double yaw = deg_to_rad(o.yaw_deg);
    const double ex = 0.5 * (std::abs(std::cos(yaw)) * o.size[0] + std::abs(std::sin(yaw)) * o.size[1]);
    const double ey = 0.5 * (std::abs(std::sin(yaw)) * o.size[0] + std::abs(std::cos(yaw)) * o.size[1]);
    const int i0 = std::max(0, cell(o.center[0] - ex, g.cell_w(), g.nx) - 1);
    const int i1 = std::min(g.nx - 1, cell(o.center[0] + ex, g.cell_w(), g.nx) + 1);
    const int j0 = std::max(0, cell(o.center[1] - ey, g.cell_h(), g.ny) - 1);
    const int j1 = std::min(g.ny - 1, cell(o.center[1] + ey, g.cell_h(), g.ny) + 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        uint8_t& occ = t[static_cast<size_t>(g.index(i, j))];
        const double x0 = i * g.cell_w(), y0 = j * g.cell_h();
        if (!occ && cell_overlaps_obstacle(o, x0, y0, x0 + g.cell_w(), y0 + g.cell_h())) occ = 1;
      }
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
