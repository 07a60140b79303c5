// The house family: a floor 9-12 m a side cut by thin walls into a grid of 3 x 3 to 4 x 4 rooms
// (evenly spaced give or take a tenth: 2.2-4.8 m across), joined by doors 0.75-1.0 m wide: a random spanning tree of doors,
// so every room can be reached, plus a few more, so there are loops. Home is in one room and the
// object in one of the rooms farthest from it through the doors; each room holds up to two
// furniture boxes. The size is the family's own (random_scene.width and height stay at their
// defaults).
#include <algorithm>
#include <numeric>
#include <queue>
#include <vector>

#include "world/families/family.hpp"
#include "world/families/walls.hpp"

namespace aif::families {

namespace {

constexpr double kSideMin = 9.0, kSideMax = 12.0;  // the floor (m)
constexpr double kRoomMin = 2.8;  // a fourth room along a side only if the even spacing leaves this (m)
constexpr double kPlaceJitter = 0.1;  // a wall's shift from even spacing, share of a room
constexpr double kThicknessMin = 0.08, kThicknessMax = 0.12;
constexpr double kJambMin = 0.3;  // wall kept between a door and the walls across (m)
constexpr double kBoxAreaMin = 0.3, kBoxAreaMax = 0.9;
constexpr double kFlushShare = 0.35;

// The wall between two neighbouring rooms a < b (row-major numbers): on vertical grid line
// `line` (between columns) or horizontal grid line `line` (between rows).
struct Edge {
  int a = 0, b = 0;
  bool vertical = false;
  int line = 0;
};

// The root of i's set (union-find; a dozen rooms need no balancing).
int find(const std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i];
  return i;
}

// Grid lines 0 = a_0 < a_1 < ... < a_n = extent, spaced evenly give or take kPlaceJitter.
std::vector<double> grid_lines(Rng& rng, double extent, int n) {
  std::vector<double> out{0.0};
  for (int k = 1; k < n; ++k) out.push_back(mm(extent * k / n + rng.uniform(-kPlaceJitter, kPlaceJitter) * extent / n));
  out.push_back(extent);
  return out;
}

}  // namespace

bool draw_house(RoomDraw& d) {
  const double w = round_to(d.rng.uniform(kSideMin, kSideMax), 50.0);
  const double h = round_to(d.rng.uniform(kSideMin, kSideMax), 50.0);
  d.set_size(w, h);
  const int cols = w / 4.0 >= kRoomMin && d.rng.uniform01() < 0.5 ? 4 : 3;
  const int rows = h / 4.0 >= kRoomMin && d.rng.uniform01() < 0.5 ? 4 : 3;
  const double t = round_to(d.rng.uniform(kThicknessMin, kThicknessMax), 500.0);
  const std::vector<double> xs = grid_lines(d.rng, w, cols), ys = grid_lines(d.rng, h, rows);
  const auto room = [&](int r, int c) { return r * cols + c; };

  // Every wall between two neighbouring rooms, shuffled (Fisher-Yates): a spanning tree of them
  // in that order (Kruskal), then the first few of the rest.
  std::vector<Edge> edges;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols) edges.push_back({room(r, c), room(r, c + 1), true, c + 1});
      if (r + 1 < rows) edges.push_back({room(r, c), room(r + 1, c), false, r + 1});
    }
  for (size_t k = edges.size(); k > 1; --k)
    std::swap(edges[k - 1], edges[static_cast<size_t>(d.rng.uniform01() * static_cast<double>(k)) % k]);
  std::vector<int> parent(rows * cols);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Edge> doors, rest;
  for (const Edge& e : edges) {
    const int a = find(parent, e.a), b = find(parent, e.b);
    if (a != b) {
      parent[a] = b;
      doors.push_back(e);
    } else {
      rest.push_back(e);
    }
  }
  const size_t loops = 1 + rest.size() / 4;
  doors.insert(doors.end(), rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(std::min(loops, rest.size())));

  // The doors of each grid line, then its walls.
  std::vector<std::vector<Door>> vertical(cols + 1), horizontal(rows + 1);
  for (const Edge& e : doors) {
    const int r = e.a / cols, c = e.a % cols;
    const double lo = e.vertical ? ys[r] : xs[c];
    const double hi = e.vertical ? ys[r + 1] : xs[c + 1];
    const double width = round_to(d.rng.uniform(kHouseDoor.min, kHouseDoor.max), 500.0);
    const double start = round_to(d.rng.uniform(lo + 0.5 * t + kJambMin, hi - 0.5 * t - kJambMin - width), 500.0);
    (e.vertical ? vertical[e.line] : horizontal[e.line]).push_back({start, width});
  }
  std::vector<Obstacle> walls;
  const auto by_start = [](const Door& a, const Door& b) { return a.start < b.start; };
  for (int c = 1; c < cols; ++c) {
    auto& line = vertical[c];
    std::sort(line.begin(), line.end(), by_start);
    for (const Obstacle& o : vertical_wall(xs[c], t, -kWallOverlap, ceil_2mm(h + kWallOverlap), line))
      walls.push_back(o);
  }
  for (int r = 1; r < rows; ++r) {
    auto& line = horizontal[r];
    std::sort(line.begin(), line.end(), by_start);
    for (const Obstacle& o : horizontal_wall(ys[r], t, -kWallOverlap, ceil_2mm(w + kWallOverlap), line))
      walls.push_back(o);
  }
  d.add_group(walls);

  // Home in a random room, the object in one of those farthest from it through the doors.
  const int n = rows * cols;
  std::vector<std::vector<int>> next(n);
  for (const Edge& e : doors) {
    next[e.a].push_back(e.b);
    next[e.b].push_back(e.a);
  }
  const int home_room = static_cast<int>(d.rng.uniform01() * n) % n;
  std::vector<int> hops(n, -1);
  std::queue<int> todo;
  hops[home_room] = 0;
  todo.push(home_room);
  while (!todo.empty()) {
    const int i = todo.front();
    todo.pop();
    for (int j : next[i])
      if (hops[j] < 0) {
        hops[j] = hops[i] + 1;
        todo.push(j);
      }
  }
  const int most = *std::max_element(hops.begin(), hops.end());
  std::vector<int> far;
  for (int i = 0; i < n; ++i)
    if (hops[i] >= std::max(2, most - 1)) far.push_back(i);
  const int object_room = far[static_cast<size_t>(d.rng.uniform01() * static_cast<double>(far.size())) % far.size()];
  const auto inner = [&](int i) {
    // Between the walls' faces; the enclosing walls are outside the floor already.
    const int r = i / cols, c = i % cols;
    return Rect{xs[c] + (c > 0 ? 0.5 * t : 0.0), ys[r] + (r > 0 ? 0.5 * t : 0.0),
                xs[c + 1] - (c + 1 < cols ? 0.5 * t : 0.0), ys[r + 1] - (r + 1 < rows ? 0.5 * t : 0.0)};
  };
  const Vec2 home = d.random_point(inner(home_room), d.wall_margin);
  const Vec2 object = d.random_point(inner(object_room), d.wall_margin);
  if (distance(home, object) < d.p.min_separation) return false;
  d.set_home_and_object(home, object);

  // Up to two boxes per room (none in 3 of 10 rooms, two in 2 of 10); a box that finds no
  // place is left out.
  for (int i = 0; i < n; ++i) {
    const double u = d.rng.uniform01();
    const int boxes = u < 0.3 ? 0 : u < 0.8 ? 1 : 2;
    for (int k = 0; k < boxes; ++k)
      d.place_furniture(d.rng.uniform(kBoxAreaMin, kBoxAreaMax), inner(i), kFlushShare);
  }
  return true;
}

}  // namespace aif::families
