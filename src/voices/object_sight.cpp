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

double ObjectSight::look(const Belief& map, const DetectionConfig& cfg, const Pose2& pose,
                         std::span<const double> probability) {
  const GridGeometry& g = map.grid;
  if (stamp_.size() != static_cast<size_t>(g.size())) begin(static_cast<size_t>(g.size()));
  const double cell = std::min(g.cell_w(), g.cell_h());
  const double fov = deg_to_rad(cfg.fov_deg);
  const double step = 0.5 * cell;
  const int rays = std::max(2, static_cast<int>(std::ceil(fov * cfg.range / cell)) + 1);
  const int samples = static_cast<int>(std::floor(cfg.range / step));
  const double cw = g.cell_w(), ch = g.cell_h();
  double mass = 0.0;
  for (int r = 0; r < rays; ++r) {
    const double a = pose.theta - 0.5 * fov + fov * r / static_cast<double>(rays - 1);
    const double c = std::cos(a), s = std::sin(a);
    int last_i = std::numeric_limits<int>::min(), last_j = last_i;  // no cell yet
    for (int k = 1; k <= samples; ++k) {
      const double x = pose.x + k * step * c, y = pose.y + k * step * s;
      const int i = GridGeometry::floor_to_int(x / cw);
      const int j = GridGeometry::floor_to_int(y / ch);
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
