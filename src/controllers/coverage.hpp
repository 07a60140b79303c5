// The coverage baseline of the object search (--controller coverage;
// docs/object-search.md; ours, after the boustrophedon ("ox-plough") sweep of coverage path
// planning, Choset & Pignon 1998, here without the cell decomposition). The room's extent is
// covered by parallel lanes controller.coverage_spacing apart, run alternately left to right and
// right to left, each lane a row of waypoints the same spacing apart. While the object is sought
// and not yet seen, the goal is the current waypoint: the robot steers toward a point on the best
// path to it over the belief map (the object search's field, the navigator's costs) with the
// reactive controller's rule, as the frontier baseline does. A waypoint is done when the robot
// comes within controller.coverage_reach of it, when the map shows it cannot be reached (inside
// furniture or a wall, grown by the robot), or after controller.coverage_patience steps spent on
// it (the reactive rule is stuck behind a wall). After the last waypoint the sweep starts again
// (the object may have been missed). Unlike the frontier baseline it never reads the map to
// choose where to look, only to get there; it never reads the object belief. Once the object has
// been seen the goal is its estimate, and with it held, home, as for the other controllers.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "aif/config.hpp"
#include "aif/grid.hpp"
#include "aif/math.hpp"

namespace aif {

// The sweep's waypoints over the grid's extent: lanes along x at y = spacing / 2, 3 spacing / 2,
// ... (while inside the extent), each with points at x = spacing / 2, ... ; even lanes run toward
// +x, odd lanes toward -x (the boustrophedon order). A lane or column that would not fit gets one
// point at the extent's middle.
std::vector<Vec2> boustrophedon_waypoints(const GridGeometry& grid, double spacing);

// Where the sweep is: the waypoints, the one being driven to, and the steps spent on it.
struct CoverageSweep {
  std::vector<Vec2> waypoints;
  size_t next = 0;
  int steps_on_next = 0;
  int sweeps_done = 0;  // times the sweep has run through all its waypoints
};

// This step's target: moves past every waypoint that is done (reached, unreachable per
// `cost_to_go`, whose source is the robot, or out of patience), wrapping round to the first
// after the last, and returns the cell of the current one. nullopt when no waypoint can be
// reached at all (then the caller needs another goal). Counts the step against the waypoint
// returned.
std::optional<int> advance_coverage(CoverageSweep& sweep, const GridGeometry& grid,
                                    std::span<const double> cost_to_go, Vec2 robot,
                                    const ControllerConfig& cfg);

}  // namespace aif
