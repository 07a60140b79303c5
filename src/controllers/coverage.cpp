#include "controllers/coverage.hpp"

#include <cmath>

namespace aif {

namespace {

// Centres spacing apart from spacing / 2 while inside [0, extent]; the middle alone when even the
// first does not fit.
std::vector<double> lane_positions(double extent, double spacing) {
  std::vector<double> at;
  for (double p = 0.5 * spacing; p <= extent - 0.5 * spacing + 1e-9; p += spacing) at.push_back(p);
  if (at.empty()) at.push_back(0.5 * extent);
  return at;
}

}  // namespace

std::vector<Vec2> boustrophedon_waypoints(const GridGeometry& g, double spacing) {
  const std::vector<double> xs = lane_positions(g.width, spacing);
  const std::vector<double> ys = lane_positions(g.height, spacing);
  std::vector<Vec2> points;
  points.reserve(xs.size() * ys.size());
  for (size_t lane = 0; lane < ys.size(); ++lane)
    for (size_t n = 0; n < xs.size(); ++n)
      points.push_back({lane % 2 == 0 ? xs[n] : xs[xs.size() - 1 - n], ys[lane]});
  return points;
}

std::optional<int> advance_coverage(CoverageSweep& sweep, const GridGeometry& g,
                                    std::span<const double> cost_to_go, Vec2 robot,
                                    const ControllerConfig& cfg) {
  if (sweep.waypoints.empty()) return std::nullopt;
  // At most one full round: if every waypoint is done now, none can be reached.
  for (size_t tried = 0; tried <= sweep.waypoints.size(); ++tried) {
    const Vec2 w = sweep.waypoints[sweep.next];
    const int cell = g.cell_index(w.x, w.y);
    const bool done = distance(robot, w) <= cfg.coverage_reach ||
                      !std::isfinite(cost_to_go[static_cast<size_t>(cell)]) ||
                      sweep.steps_on_next >= cfg.coverage_patience;
    if (!done) {
      ++sweep.steps_on_next;
      return cell;
    }
    sweep.steps_on_next = 0;
    if (++sweep.next == sweep.waypoints.size()) {
      sweep.next = 0;
      ++sweep.sweeps_done;
    }
  }
  return std::nullopt;
}

}  // namespace aif
