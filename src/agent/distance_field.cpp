#include "agent/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace aif {

namespace {

// The straight neighbours beside each diagonal one, by index in neighbour order; -1 for a
// straight neighbour (see relax_neighbours()).
constexpr int kSideA[8] = {3, -1, 4, -1, -1, 3, -1, 4};
constexpr int kSideB[8] = {1, -1, 1, -1, -1, 6, -1, 6};

// The search stops when the lowest key in the open list exceeds what an answer needs by this
// much: it absorbs the rounding of the sums, so "final" is never decided by the last bit.
constexpr double kSettleMargin = 1e-9;
// Keys are re-based when the key modifier reaches this many buckets.
constexpr double kRebaseBuckets = 2048.0;

}  // namespace

DistanceField::DistanceField(const GridGeometry& grid, const DistanceFieldParams& params)
    : grid_(grid), params_(params), stride_(grid.nx + 2), cw_(grid.cell_w()), ch_(grid.cell_h()) {
  const double cw = grid.cell_w(), ch = grid.cell_h();
  int n = 0;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      if (di == 0 && dj == 0) continue;
      const bool diagonal = di != 0 && dj != 0;
      const double length = std::hypot(std::abs(di) * cw, std::abs(dj) * ch);
      neighbours_[n++] = {di, dj, dj * stride_ + di, diagonal ? di : 0, diagonal ? dj * stride_ : 0,
                          length, length * 0.5};
    }
  for (int k = 0; k < 8; ++k) {  // relax_neighbours() relies on these
    const Neighbour& nb = neighbours_[k];
    const bool sides_match =
        kSideA[k] < 0 ? nb.side_a == 0 && nb.side_b == 0
                      : nb.side_a == neighbours_[kSideA[k]].offset && nb.side_b == neighbours_[kSideB[k]].offset;
    if (!sides_match) throw std::logic_error("DistanceField: neighbour order and kSideA/kSideB disagree");
  }
  // Offsets whose centres lie within the inflation (or lethal) radius of a cell's centre.
  const double reach = std::max(params.inflation, params.lethal);
  const int ri = static_cast<int>(std::ceil(reach / cw));
  const int rj = static_cast<int>(std::ceil(reach / ch));
  for (int dj = -rj; dj <= rj; ++dj)
    for (int di = -ri; di <= ri; ++di) {
      const double r = std::hypot(std::abs(di) * cw, std::abs(dj) * ch);
      if (r <= reach)
        stencil_.push_back({di, dj, r <= params.lethal, dj * grid.nx + di, dj * stride_ + di});
    }
  stencil_reach_i_ = ri;
  stencil_reach_j_ = rj;
  const auto cells = static_cast<size_t>(grid.size());
  edge_near_.assign(cells, 0);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const double x = grid.center_x(i), y = grid.center_y(j);
      const double edge = std::min(std::min(x, grid.width - x), std::min(y, grid.height - y));
      edge_near_[static_cast<size_t>(grid.index(i, j))] =
          edge < params.lethal ? 2 : (edge < params.inflation ? 1 : 0);
    }
  near_lethal_.assign(cells, 0);
  near_inflated_.assign(cells, 0);
  class_.assign(cells, CellClass::kUnknown);
  const auto padded = static_cast<size_t>(stride_ * (grid.ny + 2));
  cost_.assign(padded, kInf);
  search_cost_.assign(padded, kInf);
  source_.assign(padded, kInf);
  d_.assign(padded, kInf);
  parent_.assign(padded, -1);
  queued_.assign(padded, -1);
  mark_.assign(padded, 0);
  diag_ = std::hypot(cw, ch);
  // Every cell costs at least this per metre, so the lattice distance times it never
  // overestimates a path's cost: the heuristic is admissible and consistent.
  const double min_cost = std::min(1.0, params.unknown_cost) * std::min(1.0, params.inflation_cost);
  h_straight_x_ = min_cost * cw;
  h_straight_y_ = min_cost * ch;
  h_diagonal_ = min_cost * diag_;
  // The bucket queue's width: the cheapest straight edge at cost 1.
  width_ = std::min(cw, ch);
  inv_width_ = 1.0 / width_;
  aim_i1_ = grid.nx - 1;  // the whole grid: no heuristic until aim()
  aim_j1_ = grid.ny - 1;
}

// Without branches (selects): a map's cells vary unpredictably between the cases, and the
// fresh costs of recompute() price every cell.
[[gnu::always_inline]] inline double DistanceField::cell_cost(int k) const {
  const auto i = static_cast<size_t>(k);
  const uint8_t edge = edge_near_[i];
  const bool blocked = (edge == 2) | (near_lethal_[i] > 0);
  const bool inflated = (edge == 1) | (near_inflated_[i] > 0);
  const double base = class_[i] == CellClass::kUnknown ? params_.unknown_cost : 1.0;
  const double cost = inflated ? base * params_.inflation_cost : base;
  return blocked ? kInf : cost;
}

double DistanceField::source_value(int c) const {
  return search_passable(c) ? source_[static_cast<size_t>(c)] : kInf;
}

// The lattice distance (8-connected steps of cell length) from (i, j) to the aim box, times the
// cheapest cost per metre: a step of length l changes it by at most l x min_cost, and no edge
// is cheaper than that, so keys never fall along an edge (a consistent A* heuristic).
[[gnu::always_inline]] inline double DistanceField::heuristic(int i, int j) const {
  const int a = std::max(std::max(aim_i0_ - i, i - aim_i1_), 0);
  const int b = std::max(std::max(aim_j0_ - j, j - aim_j1_), 0);
  const int m = std::min(a, b);
  return (a - m) * h_straight_x_ + (b - m) * h_straight_y_ + m * h_diagonal_;
}

double DistanceField::best_from_neighbours(int v, int& from) const {
  double best = source_value(v);
  from = best < kInf ? -2 : -1;
  const double cv = search_cost_[static_cast<size_t>(v)];
  if (!(cv < kInf)) return best;
  const double* cost = search_cost_.data();
  for (const Neighbour& nb : neighbours_) {
    const int u = v + nb.offset;
    // The same sum the search forms for the step u -> v (the weight is symmetric), with the
    // same guards folded in (expand_lowest_bucket()): an unreached or blocked u gives inf, a
    // diagonal past a blocked corner NaN, and neither compares below best.
    const double corner_block = 0.0 * (cost[v + nb.side_a] + cost[v + nb.side_b]);
    const double cand = d_[static_cast<size_t>(u)] + nb.half_length * (cost[u] + cv) + corner_block;
    if (cand < best) {
      best = cand;
      from = u;
    }
  }
  return best;
}

[[gnu::always_inline]] inline size_t DistanceField::bucket_of(double d, int i, int j) const {
  return static_cast<size_t>((d + heuristic(i, j) + key_modifier_) * inv_width_);
}

// Puts c in the open list at its key D(c) + h(c), unless it is there already no later (its
// entry then finds the new value when its bucket comes). A key below the bucket being expanded
// (rounding) joins that bucket; outside expansion the queue's start moves down to it.
[[gnu::always_inline]] inline void DistanceField::schedule(int c, int i, int j) const {
  const auto ci = static_cast<size_t>(c);
  auto b = bucket_of(d_[ci], i, j);
  if (b < current_) {
    if (expanding_) b = current_;
    else current_ = b;
  }
  if (queued_[ci] >= 0 && static_cast<size_t>(queued_[ci]) <= b) return;
  queued_[ci] = static_cast<int>(b);
  if (b >= buckets_.size()) buckets_.resize(b + 1);
  buckets_[b].push_back({c, i, j});
}

// The step from e (value dk) to each neighbour, in neighbour order (row by row: see the
// constructor), lowering the neighbour's value where it is cheaper. The eight costs around e are
// loaded once: a diagonal's corner test reads the two straight neighbours beside it. A step
// into a blocked cell (or the padding ring) costs inf, and a diagonal past a blocked corner
// gets NaN from corner_block (0 x inf): neither compares below d[v], so neither needs a branch
// of its own. Otherwise corner_block is 0 and adds nothing to the sum (x + 0 == x), and a
// straight step has no corner: the sums are those of best_from_neighbours(), bit for bit.
[[gnu::always_inline]] inline void DistanceField::relax_neighbours(const Entry& e, double dk) const {
  const double* cost = search_cost_.data();
  double* d = d_.data();
  const int x = e.cell;
  const double ck = cost[x];
  double c[8];
  for (int n = 0; n < 8; ++n) c[n] = cost[x + neighbours_[n].offset];
  // Neighbour n's sides: 0 (-1,-1): 3 (-1,0) and 1 (0,-1); 2 (1,-1): 4 and 1; 5 (-1,1): 3 and
  // 6; 7 (1,1): 4 and 6 (the constructor checks these against side_a and side_b).
#pragma GCC unroll 8
  for (int n = 0; n < 8; ++n) {
    const Neighbour& nb = neighbours_[n];
    double nd = dk + nb.half_length * (ck + c[n]);
    if (kSideA[n] >= 0) nd += 0.0 * (c[kSideA[n]] + c[kSideB[n]]);
    const int v = x + nb.offset;
    if (nd < d[v]) {
      d[v] = nd;
      parent_[static_cast<size_t>(v)] = x;
      schedule(v, e.i + nb.di, e.j + nb.dj);
    }
  }
}

// Dial's algorithm with A* keys: the lowest bucket's cells are expanded in any order; a cell
// improved while its bucket is open rejoins it and is expanded again, so when the bucket
// closes every value whose key lies below the next bucket is final.
bool DistanceField::expand_lowest_bucket() const {
  while (current_ < buckets_.size() && buckets_[current_].empty()) ++current_;
  if (current_ >= buckets_.size()) return false;
  const size_t c = current_;
  expanding_ = true;
  for (size_t q = 0; q < buckets_[c].size(); ++q) {
    const Entry e = buckets_[c][q];  // a copy: pushes may move the buckets
    const auto ec = static_cast<size_t>(e.cell);
    if (queued_[ec] != static_cast<int>(c)) continue;  // stale: its live entry is elsewhere
    const double dk = d_[ec];
    if (!(dk < kInf)) {  // invalidated since it was queued
      queued_[ec] = -1;
      continue;
    }
    const size_t b = bucket_of(dk, e.i, e.j);
    if (b > c) {  // its value rose (a repair) after it was queued: later
      queued_[ec] = static_cast<int>(b);
      if (b >= buckets_.size()) buckets_.resize(b + 1);
      buckets_[b].push_back(e);
      continue;
    }
    queued_[ec] = -1;
    ++expanded_;
    relax_neighbours(e, dk);
  }
  buckets_[c].clear();
  ++current_;
  expanding_ = false;
  return true;
}

// A cell n not yet final has D(n) + h(n) >= the lowest key k in the open list (less the key
// modifier), so once k > best + max h over the 3 x 3, no cell still open can beat (or tie) the
// best, and the cells on the best one's way down have keys below k too: the answer is the
// full field's. best: min over the cells n around p's cell of D(n) + |p - centre(n)|, the
// first in row order among equals.
std::pair<int, double> DistanceField::settle_around(Vec2 p) const {
  const int i = col(p.x), j = row(p.y);
  int cells[9];
  double offsets[9];  // |p - centre| (hypot), computed when first needed (NaN until then)
  double dxs[9], dys[9];
  double bounds[9];   // a lower bound of each offset, from sqrt
  int count = 0;
  double hmax = 0.0;
  // Inside the aim box every heuristic is 0 (the usual case: the box is where questions come from).
  const bool in_box = i - 1 >= aim_i0_ && i + 1 <= aim_i1_ && j - 1 >= aim_j0_ && j + 1 <= aim_j1_;
  // Cells outside the grid are the padding ring's, blocked: no bounds to check.
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int n = pad(i + di, j + dj);
      if (!search_passable(n)) continue;  // never reached
      if (!in_box) hmax = std::max(hmax, heuristic(i + di, j + dj));
      cells[count] = n;
      dxs[count] = std::abs(p.x - center_x(i + di));
      dys[count] = std::abs(p.y - center_y(j + dj));
      offsets[count++] = std::numeric_limits<double>::quiet_NaN();
    }
  // A lower bound of each offset, far cheaper than hypot, to sort out the candidates that
  // cannot win before any hypot is taken: sqrt(dx^2 + dy^2), its squares, sum and root
  // rounded, lies within 2 ulps of the true length and hypot's result within 1, so shrunk by
  // 2^-49 (one more rounding) it is below hypot's result. That holds while the larger square
  // is a normal number: below that (offsets under 2^-500) the bound is 0, and where the
  // squares overflow (a point far outside the grid: its cells are the border's) it is the
  // larger offset shrunk by 2^-51, as hypot is never below that.
  for (int k = 0; k < count; ++k) {
    const double larger = std::max(dxs[k], dys[k]);
    const double squares = dxs[k] * dxs[k] + dys[k] * dys[k];
    bounds[k] = larger < 0x1p-500            ? 0.0
                : squares < kInf             ? std::sqrt(squares) * (1.0 - 0x1p-49)
                                             : larger * (1.0 - 0x1p-51);
  }
  for (;;) {
    // The candidate with the lowest bound first: its sum is usually the best, so the others
    // are mostly rejected by their bounds. Taken out of row order, it keeps its place among
    // equals: a cell before it in row order wins a tie, one after it does not.
    int first = -1;
    double first_bound = kInf;
    for (int k = 0; k < count; ++k) {
      const double lb = d_[static_cast<size_t>(cells[k])] + bounds[k];
      if (lb < first_bound) {
        first_bound = lb;
        first = k;
      }
    }
    double best = kInf;
    int winner = -1;
    if (first >= 0) {
      if (std::isnan(offsets[first])) offsets[first] = std::hypot(dxs[first], dys[first]);
      best = d_[static_cast<size_t>(cells[first])] + offsets[first];
      winner = first;
      for (int k = 0; k < count; ++k) {
        if (k == first) continue;
        const double dn = d_[static_cast<size_t>(cells[k])];
        // dn + bound <= dn + offset (rounding is monotonic): above the best, it cannot win or tie.
        if (!(dn < kInf) || dn + bounds[k] > best) continue;
        if (std::isnan(offsets[k])) offsets[k] = std::hypot(dxs[k], dys[k]);
        const double cand = dn + offsets[k];
        if (cand < best || (cand == best && k < winner)) {
          best = cand;
          winner = k;
        }
      }
    }
    const int cell = winner >= 0 ? cells[winner] : -1;
    if (count == 0 || !open_below(best + hmax + key_modifier_ + kSettleMargin)) return {cell, best};
    expand_lowest_bucket();
  }
}

// Is some open-list entry's bucket at or below the one holding `key`? (False when it is empty.)
bool DistanceField::open_below(double key) const {
  while (current_ < buckets_.size() && buckets_[current_].empty()) ++current_;
  return current_ < buckets_.size() && !(static_cast<double>(current_) * width_ > key);
}

double DistanceField::distance(Vec2 p) const { return settle_around(p).second; }

Vec2 DistanceField::descent(Vec2 p, int lookahead) const { return query(p, lookahead).direction; }

DistanceField::Answer DistanceField::query(Vec2 p, int lookahead) const {
  auto toward = [&](Vec2 target) {
    const double dx = target.x - p.x, dy = target.y - p.y, r = std::hypot(dx, dy);
    return r > 1e-9 ? Vec2{dx / r, dy / r} : Vec2{1.0, 0.0};
  };
  const auto [start, value] = settle_around(p);
  if (start < 0) return {value, toward(goal_)};
  // Each step down takes the neighbour that gives the cell its value (the first in neighbour
  // order among equals), found from the values, not from the search's parent pointers: those
  // depend on the order the search met the cells, the values and this choice do not.
  int k = start;
  for (int s = 0; s < lookahead; ++s) {
    int next = -1;
    best_from_neighbours(k, next);
    if (next < 0) return {value, toward(goal_)};  // k is a source: the goal is next
    k = next;
  }
  const int i = k % stride_ - 1, j = k / stride_ - 1;
  return {value, toward({center_x(i), center_y(j)})};
}

void DistanceField::aim(Vec2 p, double radius) {
  // The box: the cells within `radius` of p. It moves only when they leave it (a wider box
  // would move less often, but widen the search more than that saves: measured).
  const int i0 = col(p.x - radius), i1 = col(p.x + radius);
  const int j0 = row(p.y - radius), j1 = row(p.y + radius);
  if (aimed_ && i0 >= aim_i0_ && i1 <= aim_i1_ && j0 >= aim_j0_ && j1 <= aim_j1_) return;
  // D* Lite's key modifier: no cell's heuristic falls by more than the lattice distance by
  // which the new box leaves the old one, so the keys in the open list, computed with the old
  // box and a smaller modifier, stay lower bounds of the keys computed now. An entry whose key
  // rose is moved on when its bucket comes (expand_lowest_bucket()). The first aim, from the
  // whole grid, keys everything afresh.
  const int a = std::max(std::max(aim_i0_ - i0, i1 - aim_i1_), 0);
  const int b = std::max(std::max(aim_j0_ - j0, j1 - aim_j1_), 0);
  const int m = std::min(a, b);
  key_modifier_ += (a - m) * h_straight_x_ + (b - m) * h_straight_y_ + m * h_diagonal_;
  aim_i0_ = i0;
  aim_i1_ = i1;
  aim_j0_ = j0;
  aim_j1_ = j1;
  // The modifier only grows, and the buckets with it: start the keys afresh now and then.
  if (!aimed_ || key_modifier_ * inv_width_ > kRebaseBuckets) requeue_all();
  aimed_ = true;
}

// Every live entry gets its key afresh, with no modifier.
void DistanceField::requeue_all() const {
  std::vector<Entry> live;
  for (size_t b = current_; b < buckets_.size(); ++b) {
    for (const Entry& e : buckets_[b])
      if (queued_[static_cast<size_t>(e.cell)] == static_cast<int>(b)) {
        queued_[static_cast<size_t>(e.cell)] = -1;
        if (d_[static_cast<size_t>(e.cell)] < kInf) live.push_back(e);
      }
    buckets_[b].clear();
  }
  key_modifier_ = 0.0;
  current_ = buckets_.size();
  for (const Entry& e : live) schedule(e.cell, e.i, e.j);
}

void DistanceField::set_goal(Vec2 goal) {
  for (int c : source_cells_) source_[static_cast<size_t>(c)] = kInf;
  source_cells_.clear();
  goal_ = goal;
  // Sources lie within goal_reach of the goal: only that square of cells is looked at.
  const double reach = params_.goal_reach;
  const int i0 = grid_.col(goal.x - reach), i1 = grid_.col(goal.x + reach);
  const int j0 = grid_.row(goal.y - reach), j1 = grid_.row(goal.y + reach);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double dx = grid_.center_x(i) - goal.x, dy = grid_.center_y(j) - goal.y;
      if (std::abs(dx) > reach || std::abs(dy) > reach) continue;
      const double r = std::sqrt(dx * dx + dy * dy);
      if (r > reach) continue;
      source_[static_cast<size_t>(pad(i, j))] = r;
      source_cells_.push_back(pad(i, j));
    }
}

int DistanceField::count_sources() const {
  int n = 0;
  for (int c : source_cells_) n += search_passable(c);
  return n;
}

void DistanceField::recompute(const Belief& b) {
  const int nx = grid_.nx, ny = grid_.ny;
  for (size_t k = 0; k < class_.size(); ++k) class_[k] = cell_class(b, k);
  std::fill(near_lethal_.begin(), near_lethal_.end(), 0);
  std::fill(near_inflated_.begin(), near_inflated_.end(), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int x = grid_.index(i, j);
      if (class_[static_cast<size_t>(x)] != CellClass::kOccupied) continue;
      // The whole stencil inside the grid (the usual case): no bounds to check.
      const bool inside = i - stencil_reach_i_ >= 0 && i + stencil_reach_i_ < nx &&
                          j - stencil_reach_j_ >= 0 && j + stencil_reach_j_ < ny;
      for (const Offset& o : stencil_) {
        if (!inside && !grid_.inside(i + o.di, j + o.dj)) continue;
        ++(o.lethal ? near_lethal_ : near_inflated_)[static_cast<size_t>(x + o.grid_offset)];
      }
    }
  for (int j = 0; j < ny; ++j) {
    double* row = cost_.data() + pad(0, j);
    const int k0 = grid_.index(0, j);
    for (int i = 0; i < nx; ++i) row[i] = cell_cost(k0 + i);
  }
  search_cost_ = cost_;
  pending_raised_.clear();
  pending_lowered_.clear();
  restart_search();
}

void DistanceField::reset(const Belief& b, Vec2 goal) {
  initialised_ = true;
  set_goal(goal);
  recompute(b);
}

// A fresh search over the costs as they stand: the sources in the open list, nothing else.
void DistanceField::restart_search() {
  std::fill(d_.begin(), d_.end(), kInf);
  std::fill(parent_.begin(), parent_.end(), -1);
  std::fill(queued_.begin(), queued_.end(), -1);
  for (std::vector<Entry>& bucket : buckets_) bucket.clear();
  key_modifier_ = 0.0;
  current_ = buckets_.size();
  sources_ = 0;
  for (int c : source_cells_) {
    const double s = source_value(c);
    if (!(s < kInf)) continue;
    d_[static_cast<size_t>(c)] = s;
    parent_[static_cast<size_t>(c)] = -2;
    schedule(c, c % stride_ - 1, c / stride_ - 1);
    ++sources_;
  }
  ++full_count_;
}

void DistanceField::refresh_costs(const Belief& b, std::vector<int>& raised,
                                  std::vector<int>& lowered) {
  // Cells whose class changed move the occupied counts of their stencil; the changed cells and
  // those whose counts crossed zero may change their cost. Collect them once each (mark_,
  // padded), then price them.
  std::vector<std::pair<int, int>>& touched = touched_;  // (grid index, padded index)
  touched.clear();
  auto touch = [&](int k, int c) {
    if (!mark_[static_cast<size_t>(c)]) {
      mark_[static_cast<size_t>(c)] = 1;
      touched.emplace_back(k, c);
    }
  };
  for (int x : b.class_changes) {
    const auto xi = static_cast<size_t>(x);
    const CellClass now = cell_class(b, xi), before = class_[xi];
    if (now == before) continue;
    class_[xi] = now;
    const int i = x % grid_.nx, j = x / grid_.nx;
    const int c = pad(i, j);
    touch(x, c);
    const int delta = (now == CellClass::kOccupied) - (before == CellClass::kOccupied);
    if (delta == 0) continue;
    // The whole stencil inside the grid (the usual case): no bounds to check.
    const bool inside = i - stencil_reach_i_ >= 0 && i + stencil_reach_i_ < grid_.nx &&
                        j - stencil_reach_j_ >= 0 && j + stencil_reach_j_ < grid_.ny;
    // A cell's cost reads only whether its counts are zero: only a count that crosses zero
    // can change it (most do not: an obstacle's cells are near each other).
    for (const Offset& o : stencil_) {
      if (!inside && !grid_.inside(i + o.di, j + o.dj)) continue;
      const int k = x + o.grid_offset;
      int& count = (o.lethal ? near_lethal_ : near_inflated_)[static_cast<size_t>(k)];
      const bool was_zero = count == 0;
      count += delta;
      if (was_zero != (count == 0)) touch(k, c + o.padded_offset);
    }
  }
  for (const auto& [k, c] : touched) {
    mark_[static_cast<size_t>(c)] = 0;
    const double now = cell_cost(k), before = cost_[static_cast<size_t>(c)];
    if (now > before) raised.push_back(c);
    if (now < before) lowered.push_back(c);
    cost_[static_cast<size_t>(c)] = now;
  }
}

void DistanceField::update(Belief& b, Vec2 goal, double goal_move) {
  if (follow(b, goal, goal_move)) repair();
}

bool DistanceField::follow(Belief& b, Vec2 goal, double goal_move) {
  if (!initialised_) {
    initialised_ = true;
    set_goal(goal);
    b.class_changes.clear();
    recompute(b);
    return false;
  }
  refresh_costs(b, pending_raised_, pending_lowered_);
  b.class_changes.clear();
  if (aif::distance(goal, goal_) >= goal_move) {
    // The goal moved: the costs are current, the search starts afresh toward the new goal.
    set_goal(goal);
    for (int c : pending_raised_) search_cost_[static_cast<size_t>(c)] = cost_[static_cast<size_t>(c)];
    for (int c : pending_lowered_) search_cost_[static_cast<size_t>(c)] = cost_[static_cast<size_t>(c)];
    pending_raised_.clear();
    pending_lowered_.clear();
    restart_search();
    return false;
  }
  return !pending_raised_.empty() || !pending_lowered_.empty();
}

void DistanceField::repair() {
  // The lists trade places with last repair's (emptied), so no repair allocates once the
  // buffers have grown.
  std::vector<int>& raised = repaired_raised_;
  std::vector<int>& lowered = repaired_lowered_;
  raised.clear();
  lowered.clear();
  raised.swap(pending_raised_);
  lowered.swap(pending_lowered_);
  if (raised.empty() && lowered.empty()) return;
  // From now on the search sees the map as it is.
  for (int c : raised) search_cost_[static_cast<size_t>(c)] = cost_[static_cast<size_t>(c)];
  for (int c : lowered) search_cost_[static_cast<size_t>(c)] = cost_[static_cast<size_t>(c)];

  // A raised cell changes its own edges and the diagonals past its corners: every cell whose
  // path to the goal starts through one of them (the subtree below it in the search tree) is
  // invalidated. Cells not reached yet have nothing to invalidate.
  std::vector<int>& invalid = repair_invalid_;
  std::vector<int>& stack = repair_stack_;
  invalid.clear();
  stack.clear();
  auto mark = [&](int c) {
    if (!mark_[static_cast<size_t>(c)] && d_[static_cast<size_t>(c)] < kInf) {
      mark_[static_cast<size_t>(c)] = 1;
      stack.push_back(c);
    }
  };
  for (int x : raised) {
    mark(x);
    for (const Neighbour& nb : neighbours_) mark(x + nb.offset);
  }
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    invalid.push_back(v);
    for (const Neighbour& nb : neighbours_)
      if (parent_[static_cast<size_t>(v + nb.offset)] == v) mark(v + nb.offset);
  }
  for (int v : invalid) {
    d_[static_cast<size_t>(v)] = kInf;
    parent_[static_cast<size_t>(v)] = -1;
  }
  // Back into the open list, to be expanded when (and if) a question needs them: every cell
  // with a value next to an invalidated cell (it refills it), and every lowered cell with its
  // neighbours (their edges got cheaper). A source takes its own value first.
  auto as_source = [&](int c) {  // a source's own value, when its neighbours' is no better
    const auto ci = static_cast<size_t>(c);
    const double s = source_value(c);
    if (s < d_[ci]) {
      d_[ci] = s;
      parent_[ci] = -2;
    }
  };
  for (int v : invalid) {
    mark_[static_cast<size_t>(v)] = 0;
    as_source(v);
  }
  for (int x : lowered) as_source(x);
  // Each cell once (mark_), those with a value only.
  std::vector<int>& again = invalid;  // reused: the invalidated cells are done with
  auto requeue_around = [&](int x) {
    auto take = [&](int c) {
      if (!mark_[static_cast<size_t>(c)] && d_[static_cast<size_t>(c)] < kInf) {
        mark_[static_cast<size_t>(c)] = 1;
        stack.push_back(c);
      }
    };
    take(x);
    for (const Neighbour& nb : neighbours_) take(x + nb.offset);
  };
  stack.clear();
  for (int v : again) requeue_around(v);
  for (int x : lowered) requeue_around(x);
  for (int c : stack) {
    mark_[static_cast<size_t>(c)] = 0;
    schedule(c, c % stride_ - 1, c / stride_ - 1);
  }
  sources_ = count_sources();
}

std::vector<double> DistanceField::values() const {
  while (expand_lowest_bucket()) {
  }
  std::vector<double> out(static_cast<size_t>(grid_.size()));
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i)
      out[static_cast<size_t>(grid_.index(i, j))] = d_[static_cast<size_t>(pad(i, j))];
  return out;
}

std::vector<double> DistanceField::costs() const {
  std::vector<double> out(static_cast<size_t>(grid_.size()));
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i)
      out[static_cast<size_t>(grid_.index(i, j))] = cost_[static_cast<size_t>(pad(i, j))];
  return out;
}

}  // namespace aif
