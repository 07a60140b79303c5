// The oracle: the shortest collision-free path of the robot's centre on the *true* room, the
// yardstick of SPL (Anderson et al. 2018). The free space is the room shrunk by the robot radius
// minus every furniture footprint grown by it (a Minkowski sum: a rounded rectangle, here its
// circumscribed polygon, so the oracle never cuts a corner the robot could not). The shortest
// path in such a polygonal free space bends only at obstacle vertices, so a visibility graph
// searched with A* gives it exactly up to the polygon's rounding (with the default 4 sides per
// quarter circle at most 4 mm for a full quarter turn around a corner, about 1 mm typically).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "aif/math.hpp"
#include "aif/scene.hpp"

namespace aif {

// The four corners of an obstacle's footprint, counter-clockwise.
std::array<Vec2, 4> footprint_corners(const Obstacle& o);

// Does the segment a-b run through no furniture footprint (grazing an edge or a corner is
// clear)? The walls need no check for points inside the room, which is convex.
bool line_clear_of_furniture(const Scene& scene, Vec2 a, Vec2 b);

// Distance between two footprints (0 when they touch or overlap).
double footprint_distance(const Obstacle& a, const Obstacle& b);

// Smallest distance from a footprint to each of the room's four walls: {left x=0, right x=width,
// bottom y=0, top y=height}; negative when the footprint crosses that wall.
std::array<double, 4> footprint_wall_distances(const Obstacle& o, double width, double height);

// Fraction of the floor covered by furniture (the union, sampled on a 2 cm grid).
double floor_coverage(const Scene& scene);

struct OraclePath {
  bool reachable = false;
  double length = 0.0;          // (m); 0 when unreachable
  std::vector<Vec2> waypoints;  // start, bends, goal (the snapped ones, see Oracle)
};

class Oracle {
 public:
  // `radius`: the robot's (m); `arc_segments`: polygon sides per rounded quarter corner.
  Oracle(const Scene& scene, double radius, int arc_segments = 4);

  // Is the robot's centre allowed at p (inside the shrunk room, outside every grown box)?
  bool free(Vec2 p) const;

  // The free point nearest to p (p itself when free): a home or object that the robot's centre
  // cannot reach exactly (an object against a wall, or in the inner corner of two boxes) is
  // replaced by the nearest point it can. Exact up to the polygons' rounding: it tries every
  // piece of the free space's boundary (grown-box edges and room sides, cut where they enter
  // another box). nullopt when no free point exists.
  std::optional<Vec2> nearest_free(Vec2 p) const;

  // Shortest collision-free path a -> b (both snapped with nearest_free).
  OraclePath shortest_path(Vec2 a, Vec2 b) const;

  // Home -> object -> home: twice the one-way length (the free space is symmetric).
  OraclePath round_trip(Vec2 home, Vec2 object) const;

  // The grown footprints, counter-clockwise (for tests and plots).
  const std::vector<std::vector<Vec2>>& polygons() const { return polygons_; }

 private:
  bool segment_free(Vec2 a, Vec2 b) const;
  bool inside_room(Vec2 p) const;

  struct Node {
    Vec2 p;
    int polygon = -1;  // -1 for the start and goal
    int index = 0;     // vertex index in its polygon
  };
  struct Box {
    double x0, y0, x1, y1;
  };
  // Edge i of a polygon, from its vertex i: the outward unit normal and the length.
  struct Edge {
    Vec2 normal;
    double length;
  };
  bool strictly_inside(size_t polygon, Vec2 p) const;
  bool crosses(size_t polygon, Vec2 a, Vec2 b) const;
  std::pair<double, double> clip(size_t polygon, Vec2 a, Vec2 b, double shrink) const;

  // The broad phase: a uniform grid over the polygons' bounds, each cell listing the polygons
  // whose bounds overlap it, so a point or a segment is tested only against the polygons near
  // it (validating a scene of many boxes stays near linear in their number).
  void build_grid();
  int column(double x) const;
  int row(double y) const;
  const int* cell_begin(int i, int j) const;
  const int* cell_end(int i, int j) const;
  // Calls hit(k) for every polygon k listed in a cell that the segment a-b passes through (a
  // polygon may come more than once); stops at, and returns true for, the first hit(k) true.
  template <class Hit>
  bool any_along(Vec2 a, Vec2 b, Hit&& hit) const;

  double x0_, y0_, x1_, y1_;  // the room shrunk by the radius
  std::vector<std::vector<Vec2>> polygons_;
  std::vector<std::vector<Edge>> edges_;  // per polygon
  std::vector<Box> bounds_;   // per polygon
  std::vector<Node> vertices_;  // polygon vertices in free space
  double grid_x0_ = 0.0, grid_y0_ = 0.0, cell_ = 1.0;
  int columns_ = 0, rows_ = 0;  // 0 without polygons
  std::vector<int> cell_start_;  // cell c = j * columns_ + i lists cell_items_[start[c], start[c+1])
  std::vector<int> cell_items_;
};

}  // namespace aif
