#include "controllers/frontier.hpp"

#include <cmath>

namespace aif {

bool is_frontier(const Belief& map, int k) {
  const GridGeometry& g = map.grid;
  if (cell_class(map, static_cast<size_t>(k)) != CellClass::kFree) return false;
  const int i = k % g.nx, j = k / g.nx;
  constexpr int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (int n = 0; n < 4; ++n) {
    const int a = i + di[n], b = j + dj[n];
    if (g.inside(a, b) && cell_class(map, static_cast<size_t>(g.index(a, b))) == CellClass::kUnknown)
      return true;
  }
  return false;
}

std::optional<int> nearest_frontier(const Belief& map, std::span<const double> cost_to_go,
                                    double min_distance) {
  std::optional<int> best;
  double best_d = INFINITY;
  for (int k = 0; k < map.grid.size(); ++k) {
    const double d = cost_to_go[static_cast<size_t>(k)];
    if (!std::isfinite(d) || d < min_distance || d >= best_d) continue;
    if (!is_frontier(map, k)) continue;
    best_d = d;
    best = k;
  }
  return best;
}

Vec2 frontier_waypoint(const GridGeometry& g, std::span<const double> cost_to_go, int target,
                       double lookahead) {
  int k = target;
  // Each step strictly lowers the cost, so this ends (within the grid's size).
  for (int guard = 0; guard < g.size(); ++guard) {
    const double here = cost_to_go[static_cast<size_t>(k)];
    if (here <= lookahead) break;
    const int i = k % g.nx, j = k / g.nx;
    int next = k;
    double low = here;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !g.inside(i + di, j + dj)) continue;
        const int n = g.index(i + di, j + dj);
        if (cost_to_go[static_cast<size_t>(n)] < low) {
          low = cost_to_go[static_cast<size_t>(n)];
          next = n;
        }
      }
    if (next == k) break;
    k = next;
  }
  return {g.center_x(k % g.nx), g.center_y(k / g.nx)};
}

}  // namespace aif
