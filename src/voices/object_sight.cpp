#include "object_sight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aif {

void ObjectSight::begin(size_t cells) {
  if (stamp_.size() != cells || now_ == UINT32_MAX) {
    stamp_.assign(cells, 0);
    now_ = 0;
  }
  ++now_;
}

std::vector<double> ObjectSight::cell_edges(int n, double cell) {
  std::vector<double> edges(static_cast<size_t>(n) + 1);
  const double down = -std::numeric_limits<double>::infinity();
  const double up = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    double x = i * cell;  // within an ulp or two of the edge: walk to it
    while (GridGeometry::floor_to_int(x / cell) >= i) x = std::nextafter(x, down);
    while (GridGeometry::floor_to_int(x / cell) < i) x = std::nextafter(x, up);
    edges[static_cast<size_t>(i)] = x;
  }
  return edges;
}

void ObjectSight::take_grid(const GridGeometry& g) {
  if (g == grid_ && !edges_x_.empty()) return;
  grid_ = g;
  edges_x_ = cell_edges(g.nx, g.cell_w());
  edges_y_ = cell_edges(g.ny, g.cell_h());
}

const std::vector<Vec2>& ObjectSight::directions(double theta, double fov, int rays) {
  // The same numbers bit for bit give the same directions (a NaN matches nothing: computed
  // afresh each time, as it was).
  for (const Fan& f : fans_)
    if (f.rays == rays && f.theta == theta && f.fov == fov) return f.dirs;
  Fan& f = fans_[next_fan_];
  next_fan_ = (next_fan_ + 1) % kFans;
  f.theta = theta;
  f.fov = fov;
  f.rays = rays;
  f.dirs.resize(static_cast<size_t>(rays));
  for (int r = 0; r < rays; ++r) {
    const double a = theta - 0.5 * fov + fov * r / static_cast<double>(rays - 1);
    f.dirs[static_cast<size_t>(r)] = {std::cos(a), std::sin(a)};
  }
  return f.dirs;
}

double ObjectSight::look(const Belief& map, const DetectionConfig& cfg, const Pose2& pose,
                         std::span<const double> probability) {
  const GridGeometry& g = map.grid;
  if (stamp_.size() != static_cast<size_t>(g.size())) begin(static_cast<size_t>(g.size()));
  take_grid(g);
  const double cell = std::min(g.cell_w(), g.cell_h());
  const double fov = deg_to_rad(cfg.fov_deg);
  const double step = 0.5 * cell;
  const int rays = std::max(2, static_cast<int>(std::ceil(fov * cfg.range / cell)) + 1);
  const int samples = static_cast<int>(std::floor(cfg.range / step));
  const double cw = g.cell_w(), ch = g.cell_h();
  const double* ex = edges_x_.data();
  const double* ey = edges_y_.data();
  double mass = 0.0;
  if (samples < 1) return mass;
  const std::vector<Vec2>& dirs = directions(pose.theta, fov, rays);
  for (int r = 0; r < rays; ++r) {
    const double c = dirs[static_cast<size_t>(r)].x, s = dirs[static_cast<size_t>(r)].y;
    // The first sample's cell by division; each sample's by walking the edges from the last
    // one's (for the first, where it already is): the same cells as floor(x / cw),
    // floor(y / ch) (cell_edges()).
    const double x1 = pose.x + 1 * step * c, y1 = pose.y + 1 * step * s;
    int i = GridGeometry::floor_to_int(x1 / cw);
    int j = GridGeometry::floor_to_int(y1 / ch);
    // A ray whose first sample lies outside the grid (or is not a number) sees nothing: the
    // march would stop there. So the walk below always starts from a cell inside the grid.
    if (!g.inside(i, j)) continue;
    int last_i = std::numeric_limits<int>::min(), last_j = last_i;  // no cell yet
    for (int k = 1; k <= samples; ++k) {
      const double x = pose.x + k * step * c, y = pose.y + k * step * s;
      // The last cell was inside the grid (else the march stopped), so its edges exist.
      while (i < g.nx && x >= ex[i + 1]) ++i;
      while (i >= 0 && x < ex[i]) --i;
      while (j < g.ny && y >= ey[j + 1]) ++j;
      while (j >= 0 && y < ey[j]) --j;
      // Half-cell steps land about twice in each cell: a repeat is already marked, and not
      // occupied (the ray would have stopped), so it changes nothing.
      if (i == last_i && j == last_j) continue;
      last_i = i;
      last_j = j;
      if (!g.inside(i, j)) break;
      const int idx = g.index(i, j);
      const auto u = static_cast<size_t>(idx);
      if (stamp_[u] != now_) {
        stamp_[u] = now_;
        mass += probability[u];
      }
      if (cell_class(map, u) == CellClass::kOccupied) break;
    }
  }
  return mass;
}

}  // namespace aif
