// The oracle planner: a visibility graph on the true room grown by the robot radius, searched
// with A*. See include/aif/oracle.hpp.
#include "aif/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <set>
#include <span>

#include "world/polygon_geometry.hpp"

namespace aif {

using polygon::at_parameter;
using polygon::clip_segment;
using polygon::cross;
using polygon::cyrus_beck;
using polygon::kInsideEps;
using polygon::nearest_parameter;
using polygon::point_segment_distance;
using polygon::subtract;

Oracle::Oracle(const Scene& scene, double radius, int arc_segments)
    : x0_(radius), y0_(radius), x1_(scene.width - radius), y1_(scene.height - radius) {
  const int m = std::max(1, arc_segments);
  const double step = 0.5 * kPi / m;
  const double reach = radius / std::cos(0.5 * step);  // circumscribed polygon of the arc
  // A box given twice adds nothing to the free space but the work of testing it; a stack of
  // identical boxes would make every test quadratic (no vertex is strictly inside another).
  std::set<std::array<double, 5>> seen;
  for (const Obstacle& o : scene.obstacles) {
    if (!seen.insert({o.center[0], o.center[1], o.size[0], o.size[1], o.yaw_deg}).second) continue;
    const auto corners = footprint_corners(o);
    const double yaw = deg_to_rad(o.yaw_deg);
    std::vector<Vec2> poly;
    if (radius <= 0.0) {
      poly.assign(corners.begin(), corners.end());
    } else {
      // Corner k's arc runs from the outward normal of the edge before it to that of the edge
      // after it: 180..270, 270..360, 0..90, 90..180 degrees in the box frame.
      const double start[4] = {kPi, 1.5 * kPi, 0.0, 0.5 * kPi};
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < m; ++i) {
          const double a = yaw + start[k] + (i + 0.5) * step;
          poly.push_back({corners[k].x + reach * std::cos(a), corners[k].y + reach * std::sin(a)});
        }
    }
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const Vec2& v : poly) {
      b.x0 = std::min(b.x0, v.x);
      b.y0 = std::min(b.y0, v.y);
      b.x1 = std::max(b.x1, v.x);
      b.y1 = std::max(b.y1, v.y);
    }
    std::vector<Edge> edges;
    edges.reserve(poly.size());
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2 v = poly[i], w = poly[(i + 1) % poly.size()];
      const double len = distance(v, w);
      edges.push_back({len > 0.0 ? Vec2{(w.y - v.y) / len, -(w.x - v.x) / len} : Vec2{0.0, 0.0}, len});
    }
    polygons_.push_back(std::move(poly));
    edges_.push_back(std::move(edges));
    bounds_.push_back(b);
  }
  build_grid();
  for (size_t p = 0; p < polygons_.size(); ++p)
    for (size_t i = 0; i < polygons_[p].size(); ++i) {
      const Vec2 v = polygons_[p][i];
      if (free(v)) vertices_.push_back({v, static_cast<int>(p), static_cast<int>(i)});
    }
}

void Oracle::build_grid() {
  if (polygons_.empty()) return;
  Box all = bounds_.front();
  std::vector<double> sides;
  sides.reserve(bounds_.size());
  for (const Box& b : bounds_) {
    all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
    sides.push_back(std::max(b.x1 - b.x0, b.y1 - b.y0));
  }
  // Cells about the size of a typical polygon, at most kMaxCells a side.
  constexpr int kMaxCells = 512;
  std::nth_element(sides.begin(), sides.begin() + static_cast<std::ptrdiff_t>(sides.size() / 2), sides.end());
  const double extent = std::max(all.x1 - all.x0, all.y1 - all.y0);
  cell_ = std::max({sides[sides.size() / 2], extent / kMaxCells, 1e-6});
  grid_x0_ = all.x0;
  grid_y0_ = all.y0;
  // Counted in double and clamped first: bounds of +/-1e308 give inf / inf here, one cell.
  const auto cells_along = [&](double length) {
    const double n = std::ceil(length / cell_);
    return std::isfinite(n) ? static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxCells))) : 1;
  };
  columns_ = cells_along(all.x1 - all.x0);
  rows_ = cells_along(all.y1 - all.y0);
  // Two passes (count, then fill) into one flat array.
  const auto cells = static_cast<size_t>(columns_) * static_cast<size_t>(rows_);
  cell_start_.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
      cell_items_.resize(static_cast<size_t>(cell_start_[cells]));
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (size_t k = 0; k < bounds_.size(); ++k) {
      const Box& b = bounds_[k];
      for (int j = row(b.y0); j <= row(b.y1); ++j)
        for (int i = column(b.x0); i <= column(b.x1); ++i) {
          const size_t c = static_cast<size_t>(j) * static_cast<size_t>(columns_) + static_cast<size_t>(i);
          if (pass == 0) ++cell_start_[c + 1];
          else cell_items_[static_cast<size_t>(fill[c]++)] = static_cast<int>(k);
        }
    }
  }
}

int Oracle::column(double x) const {
  // Clamped in double first, so a far point cannot overflow the int.
  const double i = std::floor((x - grid_x0_) / cell_);
  return static_cast<int>(std::fmin(std::fmax(i, 0.0), static_cast<double>(columns_ - 1)));
}

int Oracle::row(double y) const {
  const double j = std::floor((y - grid_y0_) / cell_);
  return static_cast<int>(std::fmin(std::fmax(j, 0.0), static_cast<double>(rows_ - 1)));
}

const int* Oracle::cell_begin(int i, int j) const {
  return cell_items_.data() + cell_start_[static_cast<size_t>(j) * static_cast<size_t>(columns_) + static_cast<size_t>(i)];
}

const int* Oracle::cell_end(int i, int j) const {
  return cell_items_.data() + cell_start_[static_cast<size_t>(j) * static_cast<size_t>(columns_) + static_cast<size_t>(i) + 1];
}

template <class Hit>
bool Oracle::any_along(Vec2 a, Vec2 b, Hit&& hit) const {
  if (columns_ == 0) return false;
  const double xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
  const double ya = std::min(a.y, b.y), yb = std::max(a.y, b.y);
  const double dx = b.x - a.x, dy = b.y - a.y;
  // A little more than the segment in each column, so rounding at a cell's edge loses nothing.
  const double margin = 1e-9 + 1e-6 * cell_;
  const int i0 = column(xa), i1 = column(xb);
  for (int i = i0; i <= i1; ++i) {
    double ylo = ya, yhi = yb;
    if (dx != 0.0 && i0 != i1) {
      // The first and last columns take the segment's ends, wherever clamping put them.
      const double lo = i == i0 ? xa : std::max(xa, grid_x0_ + i * cell_ - margin);
      const double hi = i == i1 ? xb : std::min(xb, grid_x0_ + (i + 1) * cell_ + margin);
      const double y_lo = a.y + (lo - a.x) / dx * dy, y_hi = a.y + (hi - a.x) / dx * dy;
      ylo = std::max(ya, std::min(y_lo, y_hi) - margin);
      yhi = std::min(yb, std::max(y_lo, y_hi) + margin);
    }
    for (int j = row(ylo), j1 = row(yhi); j <= j1; ++j)
      for (const int* k = cell_begin(i, j); k != cell_end(i, j); ++k)
        if (hit(static_cast<size_t>(*k))) return true;
  }
  return false;
}

// Strictly inside the convex counter-clockwise polygon (by more than kInsideEps)?
bool Oracle::strictly_inside(size_t polygon, Vec2 p) const {
  const std::vector<Vec2>& poly = polygons_[polygon];
  const std::vector<Edge>& edges = edges_[polygon];
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    const double len = edges[i].length;
    if (len <= 0.0) continue;
    // Signed distance of p to the left of a->b (inside for a CCW polygon).
    if (cross(a, b, p) / len <= kInsideEps) return false;
  }
  return true;
}

std::pair<double, double> Oracle::clip(size_t polygon, Vec2 a, Vec2 b, double shrink) const {
  // cyrus_beck with the edges' normals the constructor computed (clip_segment's numbers).
  const std::vector<Edge>& edges = edges_[polygon];
  return cyrus_beck(polygons_[polygon], a, b, shrink, [&edges](size_t i) -> std::optional<Vec2> {
    if (edges[i].length <= 0.0) return std::nullopt;
    return edges[i].normal;
  });
}

bool Oracle::crosses(size_t polygon, Vec2 a, Vec2 b) const {
  const auto [t0, t1] = clip(polygon, a, b, kInsideEps);
  return t1 - t0 > 1e-12;
}

bool Oracle::inside_room(Vec2 p) const {
  return p.x >= x0_ - kInsideEps && p.x <= x1_ + kInsideEps && p.y >= y0_ - kInsideEps &&
         p.y <= y1_ + kInsideEps;
}

bool Oracle::free(Vec2 p) const {
  if (!inside_room(p)) return false;
  if (columns_ == 0) return true;
  const int i = column(p.x), j = row(p.y);
  for (const int* it = cell_begin(i, j); it != cell_end(i, j); ++it) {
    const auto k = static_cast<size_t>(*it);
    const Box& b = bounds_[k];
    if (p.x <= b.x0 || p.x >= b.x1 || p.y <= b.y0 || p.y >= b.y1) continue;
    if (strictly_inside(k, p)) return false;
  }
  return true;
}

bool Oracle::segment_free(Vec2 a, Vec2 b) const {
  const double sx0 = std::min(a.x, b.x), sx1 = std::max(a.x, b.x);
  const double sy0 = std::min(a.y, b.y), sy1 = std::max(a.y, b.y);
  return !any_along(a, b, [&](size_t k) {
    const Box& bb = bounds_[k];
    if (sx1 <= bb.x0 || sx0 >= bb.x1 || sy1 <= bb.y0 || sy0 >= bb.y1) return false;
    return crosses(k, a, b);
  });
}

std::optional<Vec2> Oracle::nearest_free(Vec2 p) const {
  if (free(p)) return p;
  if (x0_ > x1_ || y0_ > y1_) return std::nullopt;
  const Vec2 clamped{std::clamp(p.x, x0_, x1_), std::clamp(p.y, y0_, y1_)};
  if (free(clamped)) return clamped;
  // p is not free, so the nearest free point lies on the boundary of the free space: the pieces
  // of the grown boxes' edges inside the room and outside every other grown box, and the pieces
  // of the shrunk room's sides outside every grown box. On a piece the nearest point is p's
  // projection or an end of the piece: a polygon vertex, a room corner, or where an edge meets
  // another box's edge (two boxes in an L) or the room's side.
  constexpr double kHalf = 0.5 * kInsideEps;  // a piece ends this far inside the box it meets:
                                              // still free by free()'s tolerance
  const std::array<Vec2, 4> room{{{x0_, y0_}, {x1_, y0_}, {x1_, y1_}, {x0_, y1_}}};
  std::optional<Vec2> best;
  double best_d = std::numeric_limits<double>::infinity();
  // No point of an edge this much farther from p than the best so far can replace it (the
  // margin covers the rounding of the two distances), so such an edge is skipped unclipped.
  constexpr double kFarther = 1e-9;
  std::vector<std::pair<double, double>> pieces;
  std::vector<int> near;  // the polygons listed in the cells an edge passes, ascending
  // `own`: the polygon the edge a->b belongs to (polygons_.size() for a side of the room).
  auto edge = [&](Vec2 a, Vec2 b, size_t own) {
    if (distance(a, b) <= 0.0) return;
    if (point_segment_distance(p, a, b) > best_d + kFarther) return;
    pieces.clear();
    if (own < polygons_.size()) {
      const auto [t0, t1] = clip_segment(room, a, b, -kHalf);
      if (t0 > t1) return;
      pieces.push_back({t0, t1});
    } else {
      pieces.push_back({0.0, 1.0});
    }
    const double sx0 = std::min(a.x, b.x), sx1 = std::max(a.x, b.x);
    const double sy0 = std::min(a.y, b.y), sy1 = std::max(a.y, b.y);
    // Every polygon whose bounds meet the edge's is listed in a cell of the edge's bounds.
    near.clear();
    if (columns_ > 0)
      for (int j = row(sy0); j <= row(sy1); ++j)
        for (int i = column(sx0); i <= column(sx1); ++i) near.insert(near.end(), cell_begin(i, j), cell_end(i, j));
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (size_t n = 0; n < near.size() && !pieces.empty(); ++n) {
      const auto k = static_cast<size_t>(near[n]);
      const Box& bb = bounds_[k];
      if (k == own || sx1 <= bb.x0 || sx0 >= bb.x1 || sy1 <= bb.y0 || sy0 >= bb.y1) continue;
      const auto [s0, s1] = clip(k, a, b, kHalf);
      if (s0 < s1) subtract(pieces, s0, s1);
    }
    for (const auto& [lo, hi] : pieces) {
      const Vec2 q = at_parameter(a, b, nearest_parameter(p, a, b, lo, hi));
      const double d = distance(p, q);
      if (d < best_d && free(q)) best_d = d, best = q;
    }
  };
  for (size_t k = 0; k < polygons_.size(); ++k) {
    // A polygon whose bounds are all farther than the best point so far has no better edge.
    const Box& bb = bounds_[k];
    const double gap_x = std::max({bb.x0 - p.x, p.x - bb.x1, 0.0});
    const double gap_y = std::max({bb.y0 - p.y, p.y - bb.y1, 0.0});
    if (std::hypot(gap_x, gap_y) > best_d + kFarther) continue;
    const auto& poly = polygons_[k];
    for (size_t i = 0; i < poly.size(); ++i) edge(poly[i], poly[(i + 1) % poly.size()], k);
  }
  for (size_t i = 0; i < room.size(); ++i) edge(room[i], room[(i + 1) % room.size()], polygons_.size());
  return best;
}

OraclePath Oracle::shortest_path(Vec2 a, Vec2 b) const {
  OraclePath out;
  const auto start = nearest_free(a), goal = nearest_free(b);
  if (!start || !goal) return out;
  if (segment_free(*start, *goal)) {
    out.reachable = true;
    out.length = distance(*start, *goal);
    out.waypoints = {*start, *goal};
    return out;
  }
  // Nodes: 0 = start, 1 = goal, then the free polygon vertices.
  std::vector<Node> nodes;
  nodes.reserve(vertices_.size() + 2);
  nodes.push_back({*start, -1, 0});
  nodes.push_back({*goal, -1, 0});
  nodes.insert(nodes.end(), vertices_.begin(), vertices_.end());
  const size_t n = nodes.size();

  // A path bends at a vertex only where it is tangent to that vertex's polygon: both polygon
  // neighbours of the vertex lie on one side of the line through it.
  auto tangent = [&](const Node& at, Vec2 other) {
    if (at.polygon < 0) return true;
    const auto& poly = polygons_[static_cast<size_t>(at.polygon)];
    const size_t m = poly.size(), i = static_cast<size_t>(at.index);
    const double c1 = cross(other, at.p, poly[(i + m - 1) % m]);
    const double c2 = cross(other, at.p, poly[(i + 1) % m]);
    return !((c1 > 1e-12 && c2 < -1e-12) || (c1 < -1e-12 && c2 > 1e-12));
  };

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n, inf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[0] = 0.0;
  open.push({distance(nodes[0].p, nodes[1].p), 0});
  while (!open.empty()) {
    const int u = open.top().second;
    open.pop();
    if (closed[static_cast<size_t>(u)]) continue;
    closed[static_cast<size_t>(u)] = 1;
    if (u == 1) break;
    const Node& nu = nodes[static_cast<size_t>(u)];
    for (size_t v = 1; v < n; ++v) {
      if (closed[v] || static_cast<int>(v) == u) continue;
      const Node& nv = nodes[v];
      const double cand = g[static_cast<size_t>(u)] + distance(nu.p, nv.p);
      if (cand >= g[v]) continue;
      if (v != 1 && !tangent(nv, nu.p)) continue;
      if (!tangent(nu, nv.p)) continue;
      if (!segment_free(nu.p, nv.p)) continue;
      g[v] = cand;
      parent[v] = u;
      open.push({cand + distance(nv.p, nodes[1].p), static_cast<int>(v)});
    }
  }
  if (!std::isfinite(g[1])) return out;
  out.reachable = true;
  out.length = g[1];
  for (int v = 1; v >= 0; v = parent[static_cast<size_t>(v)]) out.waypoints.push_back(nodes[static_cast<size_t>(v)].p);
  std::reverse(out.waypoints.begin(), out.waypoints.end());
  return out;
}

OraclePath Oracle::round_trip(Vec2 home, Vec2 object) const {
  OraclePath there = shortest_path(home, object);
  if (!there.reachable) return there;
  OraclePath out = there;
  out.length = 2.0 * there.length;
  for (auto it = there.waypoints.rbegin() + 1; it != there.waypoints.rend(); ++it)
    out.waypoints.push_back(*it);
  return out;
}

}  // namespace aif
