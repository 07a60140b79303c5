// The frontier-exploration baseline of the object search (--controller frontier;
// docs/object-search.md; ours, after Yamauchi's frontier-based exploration, 1997). A frontier
// cell is a cell the belief map believes free (CellClass::kFree) with a 4-neighbour it has
// never observed. While the object is sought and not yet seen, the goal is the frontier cell
// nearest by cost-to-go from the robot (the object search's field over the belief map, the
// navigator's costs), and the robot steers toward a waypoint on the field's best path to it
// with the reactive controller's rule (reactive.hpp). Once the object has been seen the goal is
// its estimate, and with it held, home, as for the other controllers. Without a frontier left
// (the whole reachable room mapped, the object unseen), the belief's search goal stands in.
#pragma once

#include <optional>
#include <span>

#include "aif/belief.hpp"
#include "aif/math.hpp"

namespace aif {

// True when cell k is free per the map with a never-observed 4-neighbour.
bool is_frontier(const Belief& map, int k);

// The frontier cell with the least finite cost_to_go at least `min_distance` (so a frontier the
// robot stands at and cannot resolve does not hold it); ties to the first in row-major order.
// nullopt when there is none.
std::optional<int> nearest_frontier(const Belief& map, std::span<const double> cost_to_go,
                                    double min_distance);

// The point on the best path to `target` (cost_to_go's source is the robot) about `lookahead`
// metres from the robot: from the target, each step to the 8-neighbour of least cost-to-go,
// until the cost is at most `lookahead`. The target itself when it is that near.
Vec2 frontier_waypoint(const GridGeometry& grid, std::span<const double> cost_to_go, int target,
                       double lookahead);

}  // namespace aif
