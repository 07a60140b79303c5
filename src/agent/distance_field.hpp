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
//   field D(k):      min over paths of the sums of w from a source.
//
// How it is computed, and why it is cheap (the answers do not depend on any of this; tests/
// distance_field_test.cpp checks them against a brute-force reference and a full computation):
//   - A search from the goal that stops early. The planner only asks about the few cells its
//     rollouts reach around the robot, so the search is steered there, A* style, by a
//     heuristic toward a box of cells around the robot (aim()), and runs only as far as the
//     questions need: distance() and descent() advance it until their answer is final. The
//     search's open list stays between steps, so what was not needed yet waits, D* Lite style.
//   - Incremental repair of map changes: a cell whose class changes (the belief's journal)
//     changes its own cost and, through the inflation, its neighbours'. Cells whose cost rose
//     cut the search tree: their subtrees are invalidated, and the cells with values around
//     them go back into the open list to refill them; cells whose cost fell go back with their
//     neighbours. Nothing is expanded until a question needs it.
//   - A bucket queue (Dial) instead of a heap, and a grid padded by one blocked cell on every
//     side, so the inner loop has neither bounds checks nor divisions.
#pragma once

#include <cstdint>
#include <limits>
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
  // and `goal`: a fresh search at the first call or when the goal moved by at least
  // `goal_move` (m), otherwise an incremental repair of what changed.
  void update(Belief& belief, Vec2 goal, double goal_move = 0.05);

  // update() in two halves, so the values can follow the map less often than the costs: follow()
  // takes the journal into the costs at once (passable_at() is current) and keeps what changed;
  // repair() brings the search up to date with it. follow() returns whether a repair is
  // pending (false after a fresh search).
  bool follow(Belief& belief, Vec2 goal, double goal_move = 0.05);
  void repair();
  bool repair_pending() const { return !pending_raised_.empty() || !pending_lowered_.empty(); }

  // Takes the costs afresh from the belief and starts the search afresh toward the goal last
  // given (the reference the incremental repair must equal).
  void recompute(const Belief& belief);
  // A fresh field toward `goal` over the belief as it stands, leaving its journal alone (for a
  // second field beside the navigator's, which owns the journal: the object search's).
  void reset(const Belief& belief, Vec2 goal);

  // Where questions will come from: cells within `radius` of p. Steers the search there; the
  // answers are the same wherever it aims (only the work differs). Until the first call the
  // search is plain Dijkstra.
  void aim(Vec2 p, double radius);

  // Cost-to-go (m) from the point p: min over the cells n around p's cell (3 x 3) of
  // D(n) + |p - centre(n)|, continuous in p. +inf when none of them reaches the goal.
  // Advances the search as far as this answer needs (so it is not thread-safe).
  double distance(Vec2 p) const;

  // The direction to follow from p: toward the cell `lookahead` steps further along the best
  // path from the cell distance() used (or toward the goal once the path reaches it), each step
  // to the neighbour that gives the cell its value (the first in neighbour order among
  // equals). A unit vector; the straight direction to the goal when p reaches nothing.
  Vec2 descent(Vec2 p, int lookahead = 4) const;

  // Both at once (one search, one look at p's cells): what distance() and descent() return.
  struct Answer {
    double distance;
    Vec2 direction;
  };
  Answer query(Vec2 p, int lookahead = 4) const;

  // Does any path lead from anywhere to the goal?
  bool has_sources() const { return sources_ > 0; }
  // Can the robot's centre be at p (its cell not blocked)? Always current (follow()); the
  // values and descent() see the map as of the last repair().
  bool passable_at(Vec2 p) const { return passable(pad(col(p.x), row(p.y))); }
  // The same for the grid cell (i, j) (in the grid), where p lies: passable_at without the
  // divisions, for a caller that has the cell already.
  bool passable_cell(int i, int j) const { return passable(pad(i, j)); }

  const GridGeometry& grid() const { return grid_; }
  // Finishes the search (every value final) and returns D(k) per grid cell, +inf where
  // unreachable: for tests, figures and benchmarks.
  std::vector<double> values() const;
  std::vector<double> costs() const;  // c(k) per grid cell
  Vec2 goal() const { return goal_; }
  // Cells the search has expanded since it was made (for benchmarks and tests).
  long long expanded_cells() const { return expanded_; }
  int full_recomputations() const { return full_count_; }  // searches started afresh

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Entry {  // one open-list entry: a padded cell index and its grid column and row
    int cell;
    int i, j;
  };
  int pad(int i, int j) const { return (j + 1) * stride_ + i + 1; }
  // GridGeometry's col(), row(), center_x(), center_y(), the same numbers without dividing the
  // room's size each time.
  int col(double x) const { return GridGeometry::clamp_index(GridGeometry::floor_to_int(x / cw_), grid_.nx); }
  int row(double y) const { return GridGeometry::clamp_index(GridGeometry::floor_to_int(y / ch_), grid_.ny); }
  double center_x(int i) const { return (i + 0.5) * cw_; }
  double center_y(int j) const { return (j + 0.5) * ch_; }
  bool passable(int c) const { return cost_[static_cast<size_t>(c)] < kInf; }  // now
  bool search_passable(int c) const { return search_cost_[static_cast<size_t>(c)] < kInf; }
  double source_value(int c) const;  // |centre - goal| when c is a source, else inf
  // min(source value, min over neighbours u of D(u) + w(u, v)) and the u giving it (-2: the
  // source value, -1: none), from the values as they stand.
  double best_from_neighbours(int v, int& from) const;
  double heuristic(int i, int j) const;  // a lower bound of the cost from (i, j) to the aim box
  size_t bucket_of(double value, int i, int j) const;  // the bucket of key D + h + modifier
  void schedule(int c, int i, int j) const;  // (re)queues c at its current value
  bool expand_lowest_bucket() const;  // false when the open list is empty
  void relax_neighbours(const Entry& e, double dk) const;  // the steps out of an expanded cell
  // Advances the search until the 3 x 3 cells around p answer final; returns the cell that
  // reaches the goal cheapest from p and that cost (-1 and +inf when none does).
  std::pair<int, double> settle_around(Vec2 p) const;
  bool open_below(double key) const;  // an open-list entry in a bucket up to key's?
  void set_goal(Vec2 goal);
  int count_sources() const;
  void refresh_costs(const Belief& b, std::vector<int>& raised, std::vector<int>& lowered);
  double cell_cost(int k) const;  // from the class and the occupied counts of grid cell k
  void restart_search();          // the sources alone in the open list
  void requeue_all() const;       // every key afresh, with the modifier back at 0

  GridGeometry grid_;
  DistanceFieldParams params_;
  int stride_ = 0;  // padded row length, nx + 2
  double cw_ = 1.0, ch_ = 1.0;  // cell width and height (m)
  struct Neighbour {
    int di, dj;
    int offset;            // padded index offset
    int side_a, side_b;    // for a diagonal, the two cells beside it (offsets); else 0
    double length;
    double half_length;    // length x 0.5 (exact), the factor of an edge's mean cost
  };
  Neighbour neighbours_[8];
  struct Offset {
    int di, dj;
    bool lethal;  // within the lethal radius (else only within the inflation radius)
    int grid_offset, padded_offset;  // the same offset as index differences
  };
  std::vector<Offset> stencil_;         // cell offsets within the inflation radius
  int stencil_reach_i_ = 0, stencil_reach_j_ = 0;  // its half-widths (cells)
  std::vector<std::pair<int, int>> touched_;       // refresh_costs()'s scratch
  // Grid-indexed bookkeeping of the costs.
  std::vector<uint8_t> edge_near_;      // centre near the room's edge: 2 lethal, 1 inflated
  std::vector<int> near_lethal_;        // occupied cells within the lethal radius
  std::vector<int> near_inflated_;      // occupied cells within the inflation radius
  std::vector<CellClass> class_;        // as the field last saw the belief
  // Padded-indexed: the border ring is blocked (cost inf) and never reached.
  std::vector<double> cost_;         // now (follow())
  std::vector<double> search_cost_;  // as the search sees them: as of the last repair()
  std::vector<double> source_;          // source values near the goal, inf elsewhere
  std::vector<int> source_cells_;       // where source_ is finite
  std::vector<int> pending_raised_, pending_lowered_;  // cost changes not yet repaired
  // repair()'s scratch, kept so that it does not allocate each time.
  std::vector<int> repaired_raised_, repaired_lowered_, repair_invalid_, repair_stack_;
  double diag_ = 0.0;      // diagonal length of a cell
  // The heuristic's lattice steps, times the cheapest cell cost.
  double h_straight_x_ = 0.0, h_straight_y_ = 0.0, h_diagonal_ = 0.0;
  double width_ = 1.0;     // the bucket queue's width (m)
  double inv_width_ = 1.0;
  // The aim box [i0, i1] x [j0, j1], grid cells.
  int aim_i0_ = 0, aim_i1_ = 0, aim_j0_ = 0, aim_j1_ = 0;
  bool aimed_ = false;  // until aim(), the box is the whole grid
  Vec2 goal_{0.0, 0.0};
  bool initialised_ = false;
  int sources_ = 0;
  int full_count_ = 0;

  // The search's state. Questions advance the search without changing any answer, so they
  // are const and these are mutable.
  mutable std::vector<double> d_;       // current values: final where the search has settled
  mutable std::vector<int> parent_;     // the cell a value came from (-1 none, -2 a source)
  mutable std::vector<int> queued_;     // the bucket of a cell's live open-list entry, or -1
  mutable std::vector<std::vector<Entry>> buckets_;  // the open list, by key / width
  mutable size_t current_ = 0;          // no entry lies in a bucket below this one
  mutable double key_modifier_ = 0.0;   // D* Lite's k_m: how far the aim box has moved (m)
  mutable bool expanding_ = false;
  mutable long long expanded_ = 0;
  std::vector<uint8_t> mark_;           // scratch (padded)
};

}  // namespace aif
