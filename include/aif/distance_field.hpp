// Cost-to-go over the belief map (the navigator, beyond the paper): for every cell of the
// occupancy grid, the cost of the cheapest 8-connected path from that cell to the goal, through
// cells the robot can stand in. What the robot has not seen is passable at an extra cost, so
// the field is optimistic about the unknown and the robot explores toward it.
//
//   cell cost c(k):  +inf  (blocked) when an occupied cell, or the room's edge, lies within
//                          `lethal` of the cell's centre (the robot's footprint: its radius
//                          less half a cell, for the grid's rounding);
//                    b x inflation_cost  when one lies within `inflation` (paths keep clear);
//                    b                   otherwise,
//                    with b = unknown_cost for a never-observed cell, 1 for an observed free one.
//   edge u-v:        w = |c_u - c_v centres| (c(u) + c(v)) / 2; a diagonal only when both
//                    cells beside it are passable (no cutting past a blocked corner).
//   sources:         passable cells whose centre lies within `goal_reach` of the goal, at
//                    their Euclidean distance to it.
//   field D(k):      min over paths of the sums of w from a source (Dijkstra).
//
// The field follows the map incrementally: a cell whose class changes (the belief's journal)
// changes its own cost and, through the inflation, its neighbours'. Cells whose cost rose cut
// the shortest-path tree: their subtrees are invalidated and refilled from their boundary;
// cells whose cost fell are relaxed from their neighbours; one Dijkstra pass repairs both.
// The result equals a full recomputation exactly (tests/distance_field_test.cpp).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "aif/belief.hpp"
#include "aif/grid.hpp"
#include "aif/math.hpp"

namespace aif {

struct DistanceFieldParams {
  double lethal = 0.2;        // obstacles and walls grown by this block (m)
  double inflation = 0.2;     // ... and by this cost inflation_cost times more (m)
  double inflation_cost = 1.0;
  double unknown_cost = 1.25; // cost per metre through never-observed cells (free cells: 1)
  double goal_reach = 0.3;    // cells within this of the goal are sources (m)
};

class DistanceField {
 public:
  DistanceField(const GridGeometry& grid, const DistanceFieldParams& params);

  // Brings the field up to date with `belief` (taking and emptying its class_changes journal)
  // and `goal`: a full computation at the first call or when the goal moved by at least
  // `goal_move` (m), otherwise an incremental repair of what changed.
  void update(Belief& belief, Vec2 goal, double goal_move = 0.05);

  // update() in two halves, so the values can follow the map less often than the costs: follow()
  // takes the journal into the costs at once (passable_at() is current) and keeps what changed;
  // repair() brings the values up to date. follow() returns whether a repair is pending (false
  // after a full computation).
  bool follow(Belief& belief, Vec2 goal, double goal_move = 0.05);
  void repair();
  bool repair_pending() const { return !pending_raised_.empty() || !pending_lowered_.empty(); }

  // Recomputes everything from the belief and goal last given (the reference the incremental
  // repair must equal).
  void recompute(const Belief& belief);

  // Cost-to-go (m) from the point p: min over the cells n around p's cell (3 x 3) of
  // D(n) + |p - centre(n)|, continuous in p. +inf when none of them reaches the goal.
  double distance(Vec2 p) const;

  // The direction to follow from p: toward the cell `lookahead` steps further along the best
  // path from the cell distance() used (or toward the goal once the path reaches it). A unit
  // vector; the straight direction to the goal when p reaches nothing.
  Vec2 descent(Vec2 p, int lookahead = 4) const;

  // Does any path lead from anywhere to the goal?
  bool has_sources() const { return sources_ > 0; }
  // Can the robot's centre be at p (its cell not blocked)? Always current (follow()); the
  // values and descent() see the map as of the last repair().
  bool passable_at(Vec2 p) const { return passable(grid_.cell_index(p.x, p.y)); }

  const GridGeometry& grid() const { return grid_; }
  const std::vector<double>& values() const { return d_; }  // D(k), +inf unreachable
  const std::vector<double>& costs() const { return cost_; }
  Vec2 goal() const { return goal_; }
  // Cells whose value the last update() touched (for benchmarks and tests).
  int last_update_cells() const { return last_touched_; }
  int full_recomputations() const { return full_count_; }

 private:
  struct Neighbour {
    int di, dj;
    double length;
  };
  double cell_cost(int k) const;
  std::pair<int, double> nearest_reached(Vec2 p) const;
  int count_sources() const;
  bool passable(int k) const;         // now
  bool search_passable(int k) const;  // as of the last repair
  double edge(int u, int v, int n) const;  // w(u, v) for neighbour offset n of u; inf if none
  double edge_at(int u, int iu, int ju, int v, int n) const;  // the same, u = (iu, ju)
  double source_value(int k) const;        // |centre(k) - goal| when k is a source, else inf
  // min(source value, min over neighbours u of D(u) + w(u, v)); sets parent.
  double best_from_neighbours(int v, int& parent) const;
  void set_goal(Vec2 goal);
  void refresh_costs(const Belief& b, std::vector<int>& raised, std::vector<int>& lowered);
  void propagate(std::vector<int> seeds);  // Dijkstra from the seeds' current values

  GridGeometry grid_;
  DistanceFieldParams params_;
  std::vector<Neighbour> neighbours_;  // the 8 offsets
  struct Offset {
    int di, dj;
    bool lethal;  // within the lethal radius (else only within the inflation radius)
  };
  std::vector<Offset> stencil_;         // cell offsets within the inflation radius
  std::vector<uint8_t> edge_near_;      // centre near the room's edge: 2 lethal, 1 inflated
  std::vector<int> near_lethal_;        // occupied cells within the lethal radius
  std::vector<int> near_inflated_;      // occupied cells within the inflation radius
  std::vector<CellClass> class_;        // as the field last saw the belief
  std::vector<double> cost_;         // now (follow())
  std::vector<double> search_cost_;  // as the values last saw them (repair(), recompute())
  std::vector<double> d_;
  std::vector<int> parent_;             // next cell toward the goal; -1 none, -2 a source
  std::vector<uint8_t> mark_;           // scratch
  std::vector<int> pending_raised_, pending_lowered_;  // cost changes not yet repaired
  double min_edge_ = 1.0;                 // the bucket queue's width (m)
  std::vector<std::vector<int>> buckets_;  // its buckets, by value / width (kept to reuse)
  Vec2 goal_{0.0, 0.0};
  bool initialised_ = false;
  int sources_ = 0;
  int last_touched_ = 0;
  int full_count_ = 0;
};

}  // namespace aif
