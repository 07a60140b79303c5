#include "aif/belief.hpp"

#include <algorithm>
#include <cmath>

namespace aif {

Belief make_belief(const GridGeometry& grid) {
  Belief b;
  b.grid = grid;
  const auto n = static_cast<size_t>(grid.size());
  b.logodds.assign(n, 0.0);
  b.occupancy.assign(n, 0.5);
  b.uncertainty.assign(n, 1.0);
  b.visits.assign(n, 0.0);
  return b;
}

double logistic(double l) { return 1.0 / (1.0 + std::exp(-l)); }

void update_state_belief(Belief& b, const PlanarState& measured, double velocity_keep) {
  b.mu.x = measured.x;
  b.mu.y = measured.y;
  b.mu.theta = measured.theta;
  if (!b.has_velocity) {
    b.mu.v = measured.v;
    b.mu.omega = measured.omega;
    b.has_velocity = true;
    return;
  }
  b.mu.v = velocity_keep * b.mu.v + (1.0 - velocity_keep) * measured.v;
  b.mu.omega = velocity_keep * b.mu.omega + (1.0 - velocity_keep) * measured.omega;
}

namespace {
// Applies one log-odds increment to cell k; the probability view is refreshed only when the
// clipped value actually changed (saturated cells are the common case and cost no exp()).
inline void add_evidence(Belief& b, const MapConfig& cfg, int k, double delta) {
  double& l = b.logodds[static_cast<size_t>(k)];
  const double updated = std::clamp(l + delta, cfg.logodds_min, cfg.logodds_max);
  if (updated != l) {
    l = updated;
    b.occupancy[static_cast<size_t>(k)] = logistic(updated);
  }
  double& u = b.uncertainty[static_cast<size_t>(k)];
  u = std::max(0.0, u - cfg.uncertainty_decrement);
}
}  // namespace

void integrate_ray(Belief& b, const MapConfig& cfg, Vec2 origin, double angle, double d,
                   double range) {
  const double c = std::cos(angle), s = std::sin(angle);
  const bool hit = d < range;
  const GridGeometry& g = b.grid;
  // The hit cell is the one just behind the surface: nudge the end point into the obstacle
  // (walls lie outside the grid; the clamp maps them onto the border cells).
  const double nudge = hit ? 1e-6 : 0.0;
  const double ex = origin.x + (d + nudge) * c, ey = origin.y + (d + nudge) * s;
  const int hit_cell = hit ? g.cell_index(ex, ey) : -1;
  traverse_segment(g, origin.x, origin.y, ex, ey, [&](int k) {
    if (k != hit_cell) add_evidence(b, cfg, k, cfg.logodds_free);  // (11)
  });
  if (hit) add_evidence(b, cfg, hit_cell, cfg.logodds_hit);  // (12)
}

void integrate_scan(Belief& b, const MapConfig& cfg, const Pose2& pose,
                    std::span<const double> relative_angles, std::span<const double> ranges,
                    double range) {
  for (size_t r = 0; r < ranges.size(); ++r)
    integrate_ray(b, cfg, {pose.x, pose.y}, pose.theta + relative_angles[r], ranges[r], range);
}

void update_visits(Belief& b, const MapConfig& cfg, Vec2 position) {
  for (double& v : b.visits) v *= cfg.visit_decay;
  b.visits[static_cast<size_t>(b.grid.cell_index(position.x, position.y))] += cfg.visit_increment;
}

double window_mean(const std::vector<double>& map, const GridGeometry& g, int i, int j, int w) {
  const int i0 = std::max(0, i - w), i1 = std::min(g.nx - 1, i + w);
  const int j0 = std::max(0, j - w), j1 = std::min(g.ny - 1, j + w);
  double sum = 0.0;
  for (int jj = j0; jj <= j1; ++jj) {
    const double* row = map.data() + static_cast<size_t>(g.index(0, jj));
    for (int ii = i0; ii <= i1; ++ii) sum += row[ii];
  }
  return sum / static_cast<double>((i1 - i0 + 1) * (j1 - j0 + 1));
}

}  // namespace aif
