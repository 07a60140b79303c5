#include "aif/distance_field.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace aif {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

DistanceField::DistanceField(const GridGeometry& grid, const DistanceFieldParams& params)
    : grid_(grid), params_(params) {
  const double cw = grid.cell_w(), ch = grid.cell_h();
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di)
      if (di != 0 || dj != 0) neighbours_.push_back({di, dj, std::hypot(std::abs(di) * cw, std::abs(dj) * ch)});
  // Offsets whose centres lie within the inflation (or lethal) radius of a cell's centre.
  const double reach = std::max(params.inflation, params.lethal);
  const int ri = static_cast<int>(std::ceil(reach / cw));
  const int rj = static_cast<int>(std::ceil(reach / ch));
  for (int dj = -rj; dj <= rj; ++dj)
    for (int di = -ri; di <= ri; ++di) {
      const double r = std::hypot(std::abs(di) * cw, std::abs(dj) * ch);
      if (r <= reach) stencil_.push_back({di, dj, r <= params.lethal});
    }
  const auto n = static_cast<size_t>(grid.size());
  edge_near_.assign(n, 0);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const double x = grid.center_x(i), y = grid.center_y(j);
      const double edge = std::min(std::min(x, grid.width - x), std::min(y, grid.height - y));
      edge_near_[static_cast<size_t>(grid.index(i, j))] =
          edge < params.lethal ? 2 : (edge < params.inflation ? 1 : 0);
    }
  near_lethal_.assign(n, 0);
  near_inflated_.assign(n, 0);
  // The bucket queue's width is the cheapest edge: cost 1 along the shorter side.
  min_edge_ = std::min(cw, ch);
  class_.assign(n, CellClass::kUnknown);
  cost_.assign(n, kInf);
  search_cost_.assign(n, kInf);
  d_.assign(n, kInf);
  parent_.assign(n, -1);
  mark_.assign(n, 0);
}

double DistanceField::cell_cost(int k) const {
  const auto i = static_cast<size_t>(k);
  if (edge_near_[i] == 2 || near_lethal_[i] > 0) return kInf;
  const double base = class_[i] == CellClass::kUnknown ? params_.unknown_cost : 1.0;
  return edge_near_[i] == 1 || near_inflated_[i] > 0 ? base * params_.inflation_cost : base;
}

bool DistanceField::passable(int k) const { return cost_[static_cast<size_t>(k)] < kInf; }
bool DistanceField::search_passable(int k) const {
  return search_cost_[static_cast<size_t>(k)] < kInf;
}

double DistanceField::edge(int u, int v, int n) const {
  return edge_at(u, u % grid_.nx, u / grid_.nx, v, n);
}

double DistanceField::edge_at(int u, int iu, int ju, int v, int n) const {
  const double cu = search_cost_[static_cast<size_t>(u)], cv = search_cost_[static_cast<size_t>(v)];
  if (!(cu < kInf) || !(cv < kInf)) return kInf;
  const Neighbour& nb = neighbours_[static_cast<size_t>(n)];
  if (nb.di != 0 && nb.dj != 0) {
    // A diagonal step passes the corner of the two cells beside it: both must be passable.
    if (!search_passable(grid_.index(iu + nb.di, ju)) || !search_passable(grid_.index(iu, ju + nb.dj)))
      return kInf;
  }
  // Symmetric in u and v, so relaxing either way gives the same number.
  return nb.length * 0.5 * (cu + cv);
}

double DistanceField::source_value(int k) const {
  const double dx = grid_.center_x(k % grid_.nx) - goal_.x;
  const double dy = grid_.center_y(k / grid_.nx) - goal_.y;
  // Most cells are far from the goal: no square root for them.
  if (std::abs(dx) > params_.goal_reach || std::abs(dy) > params_.goal_reach || !search_passable(k))
    return kInf;
  const double r = std::sqrt(dx * dx + dy * dy);
  return r <= params_.goal_reach ? r : kInf;
}

double DistanceField::best_from_neighbours(int v, int& parent) const {
  double best = source_value(v);
  parent = best < kInf ? -2 : -1;
  const int iv = v % grid_.nx, jv = v / grid_.nx;
  for (size_t n = 0; n < neighbours_.size(); ++n) {
    const int iu = iv + neighbours_[n].di, ju = jv + neighbours_[n].dj;
    if (!grid_.inside(iu, ju)) continue;
    const int u = grid_.index(iu, ju);
    const double du = d_[static_cast<size_t>(u)];
    if (!(du < kInf)) continue;
    // edge() is symmetric: the same weight propagate() gives the step u -> v.
    const double w = edge(v, u, static_cast<int>(n));
    if (!(w < kInf)) continue;
    const double cand = du + w;
    if (cand < best) {
      best = cand;
      parent = u;
    }
  }
  return best;
}

// Dijkstra with a bucket queue (Dial's algorithm): buckets `width` wide, no wider than the
// cheapest edge, so a cell can only improve cells of later buckets and the cells of one bucket
// can be settled in any order. The values are those of any Dijkstra (the least sums over
// paths); only the work differs: no heap.
void DistanceField::propagate(std::vector<int> seeds) {
  const double width = min_edge_;
  auto bucket_of = [&](double d) { return static_cast<size_t>(d / width); };
  auto push = [&](int k, size_t b) {
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_[b].push_back(k);
  };
  size_t current = buckets_.size(), last = 0;
  for (int k : seeds) {
    const size_t b = bucket_of(d_[static_cast<size_t>(k)]);
    push(k, b);
    current = std::min(current, b);
    last = std::max(last, b);
  }
  for (; current <= last && current < buckets_.size(); ++current) {
    // Cells pushed into this bucket while it is processed are settled in the same pass.
    for (size_t q = 0; q < buckets_[current].size(); ++q) {
      const int k = buckets_[current][q];
      const double dk = d_[static_cast<size_t>(k)];
      if (bucket_of(dk) != current) continue;  // superseded by a lower value
      ++last_touched_;
      const int ik = k % grid_.nx, jk = k / grid_.nx;
      for (size_t n = 0; n < neighbours_.size(); ++n) {
        const int iv = ik + neighbours_[n].di, jv = jk + neighbours_[n].dj;
        if (!grid_.inside(iv, jv)) continue;
        const int v = grid_.index(iv, jv);
        const double w = edge_at(k, ik, jk, v, static_cast<int>(n));
        if (!(w < kInf)) continue;
        const double nd = dk + w;
        if (nd < d_[static_cast<size_t>(v)]) {
          d_[static_cast<size_t>(v)] = nd;
          parent_[static_cast<size_t>(v)] = k;
          const size_t b = bucket_of(nd);
          push(v, b);
          last = std::max(last, b);
        }
      }
    }
    buckets_[current].clear();
  }
}

void DistanceField::set_goal(Vec2 goal) { goal_ = goal; }

// Sources lie within goal_reach of the goal: only that square of cells is looked at.
int DistanceField::count_sources() const {
  const int i0 = grid_.col(goal_.x - params_.goal_reach), i1 = grid_.col(goal_.x + params_.goal_reach);
  const int j0 = grid_.row(goal_.y - params_.goal_reach), j1 = grid_.row(goal_.y + params_.goal_reach);
  int n = 0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) n += source_value(grid_.index(i, j)) < kInf;
  return n;
}

void DistanceField::recompute(const Belief& b) {
  const auto n = static_cast<size_t>(grid_.size());
  for (size_t k = 0; k < n; ++k) class_[k] = cell_class(b, k);
  std::fill(near_lethal_.begin(), near_lethal_.end(), 0);
  std::fill(near_inflated_.begin(), near_inflated_.end(), 0);
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      if (class_[static_cast<size_t>(grid_.index(i, j))] != CellClass::kOccupied) continue;
      for (const Offset& o : stencil_) {
        if (!grid_.inside(i + o.di, j + o.dj)) continue;
        const auto k = static_cast<size_t>(grid_.index(i + o.di, j + o.dj));
        ++(o.lethal ? near_lethal_ : near_inflated_)[k];
      }
    }
  for (size_t k = 0; k < n; ++k) cost_[k] = cell_cost(static_cast<int>(k));
  search_cost_ = cost_;
  std::fill(d_.begin(), d_.end(), kInf);
  std::fill(parent_.begin(), parent_.end(), -1);
  std::vector<int> seeds;
  for (int k = 0; k < grid_.size(); ++k) {
    const double s = source_value(k);
    if (s < kInf) {
      d_[static_cast<size_t>(k)] = s;
      parent_[static_cast<size_t>(k)] = -2;
      seeds.push_back(k);
    }
  }
  sources_ = static_cast<int>(seeds.size());  // = count_sources()
  last_touched_ = 0;
  ++full_count_;
  propagate(std::move(seeds));
}

void DistanceField::refresh_costs(const Belief& b, std::vector<int>& raised,
                                  std::vector<int>& lowered) {
  // Cells whose class changed move the occupied counts of their stencil; every cell those
  // touch may change its cost. Collect them once each (mark_), then price them.
  std::vector<int> touched;
  auto touch = [&](int k) {
    if (!mark_[static_cast<size_t>(k)]) {
      mark_[static_cast<size_t>(k)] = 1;
      touched.push_back(k);
    }
  };
  for (int x : b.class_changes) {
    const auto xi = static_cast<size_t>(x);
    const CellClass now = cell_class(b, xi), before = class_[xi];
    if (now == before) continue;
    class_[xi] = now;
    touch(x);
    const int delta = (now == CellClass::kOccupied) - (before == CellClass::kOccupied);
    if (delta == 0) continue;
    const int i = x % grid_.nx, j = x / grid_.nx;
    for (const Offset& o : stencil_) {
      if (!grid_.inside(i + o.di, j + o.dj)) continue;
      const int k = grid_.index(i + o.di, j + o.dj);
      (o.lethal ? near_lethal_ : near_inflated_)[static_cast<size_t>(k)] += delta;
      touch(k);
    }
  }
  for (int k : touched) {
    mark_[static_cast<size_t>(k)] = 0;
    const double now = cell_cost(k), before = cost_[static_cast<size_t>(k)];
    if (now > before) raised.push_back(k);
    if (now < before) lowered.push_back(k);
    cost_[static_cast<size_t>(k)] = now;
  }
}

void DistanceField::update(Belief& b, Vec2 goal, double goal_move) {
  if (follow(b, goal, goal_move)) repair();
}

bool DistanceField::follow(Belief& b, Vec2 goal, double goal_move) {
  if (!initialised_ || aif::distance(goal, goal_) >= goal_move) {
    initialised_ = true;
    set_goal(goal);
    b.class_changes.clear();
    pending_raised_.clear();
    pending_lowered_.clear();
    recompute(b);
    return false;
  }
  refresh_costs(b, pending_raised_, pending_lowered_);
  b.class_changes.clear();
  return !pending_raised_.empty() || !pending_lowered_.empty();
}

void DistanceField::repair() {
  last_touched_ = 0;
  std::vector<int> raised, lowered;
  raised.swap(pending_raised_);
  lowered.swap(pending_lowered_);
  if (raised.empty() && lowered.empty()) return;
  for (int x : raised) search_cost_[static_cast<size_t>(x)] = cost_[static_cast<size_t>(x)];
  for (int x : lowered) search_cost_[static_cast<size_t>(x)] = cost_[static_cast<size_t>(x)];

  // A raised cell changes its own edges and the diagonals past its corners: every cell whose
  // path to the goal starts through one of them (the subtree below it in the shortest-path
  // tree) is invalidated.
  std::vector<int> invalid, stack;
  auto mark = [&](int k) {
    if (!mark_[static_cast<size_t>(k)]) {
      mark_[static_cast<size_t>(k)] = 1;
      stack.push_back(k);
    }
  };
  auto around = [&](int x, auto&& f) {
    const int i = x % grid_.nx, j = x / grid_.nx;
    f(x);
    for (const Neighbour& nb : neighbours_)
      if (grid_.inside(i + nb.di, j + nb.dj)) f(grid_.index(i + nb.di, j + nb.dj));
  };
  for (int x : raised) around(x, mark);
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    invalid.push_back(v);
    around(v, [&](int u) {
      if (parent_[static_cast<size_t>(u)] == v) mark(u);
    });
  }
  for (int v : invalid) {
    d_[static_cast<size_t>(v)] = kInf;
    parent_[static_cast<size_t>(v)] = -1;
  }
  // Refill from the boundary: each invalidated cell, and each lowered cell and its neighbours,
  // takes the best its neighbours (or the goal) now offer.
  std::vector<int> seeds;
  auto reseed = [&](int v) {
    int p = -1;
    const double best = best_from_neighbours(v, p);
    if (best < d_[static_cast<size_t>(v)]) {
      d_[static_cast<size_t>(v)] = best;
      parent_[static_cast<size_t>(v)] = p;
      seeds.push_back(v);
    }
  };
  for (int v : invalid) reseed(v);
  for (int x : lowered) around(x, reseed);
  for (int v : invalid) mark_[static_cast<size_t>(v)] = 0;
  last_touched_ += static_cast<int>(invalid.size());
  propagate(std::move(seeds));
  sources_ = count_sources();
}

// The cell around p's (3 x 3) that reaches the goal cheapest from p, with that cost:
// D(n) + |p - centre(n)|; cell -1 and +inf when none reaches it.
std::pair<int, double> DistanceField::nearest_reached(Vec2 p) const {
  const int i = grid_.col(p.x), j = grid_.row(p.y);
  double best = kInf;
  int cell = -1;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      if (!grid_.inside(i + di, j + dj)) continue;
      const int n = grid_.index(i + di, j + dj);
      const double dn = d_[static_cast<size_t>(n)];
      if (!(dn < kInf)) continue;
      const double cand =
          dn + std::hypot(p.x - grid_.center_x(i + di), p.y - grid_.center_y(j + dj));
      if (cand < best) {
        best = cand;
        cell = n;
      }
    }
  return {cell, best};
}

double DistanceField::distance(Vec2 p) const { return nearest_reached(p).second; }

Vec2 DistanceField::descent(Vec2 p, int lookahead) const {
  auto toward = [&](Vec2 target) {
    const double dx = target.x - p.x, dy = target.y - p.y, r = std::hypot(dx, dy);
    return r > 1e-9 ? Vec2{dx / r, dy / r} : Vec2{1.0, 0.0};
  };
  const int start = nearest_reached(p).first;
  if (start < 0) return toward(goal_);
  // Each step down takes the neighbour that gives the cell its value (the first in neighbour
  // order among equals), found from the values, not from the search's parent pointers: those
  // depend on the order the search met the cells, the values and this choice do not.
  int k = start;
  for (int s = 0; s < lookahead; ++s) {
    int next = -1;
    best_from_neighbours(k, next);
    if (next < 0) return toward(goal_);  // k is a source: the goal is next
    k = next;
  }
  return toward({grid_.center_x(k % grid_.nx), grid_.center_y(k / grid_.nx)});
}

}  // namespace aif
