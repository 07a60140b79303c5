// The machinery every room family shares (see room_draw.hpp).
#include "world/families/room_draw.hpp"

#include <algorithm>
#include <cmath>

#include "aif/oracle.hpp"

namespace aif::families {

double round_to(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }

RoomDraw::RoomDraw(const Config& c, Rng& r, double width, double height)
    : p(c.random_scene), rng(r), radius(c.robot.radius) {
  scene = Scene{};
  scene.width = width;
  scene.height = height;
  scene.obstacles.clear();
  place_margin = radius + c.task.jitter * std::sqrt(2.0) + p.clearance;
  wall_margin = radius + c.task.jitter + p.clearance;
}

void RoomDraw::set_size(double w, double h) {
  scene.width = w;
  scene.height = h;
}

Vec2 RoomDraw::random_point(const Rect& r, double margin) {
  // One braced list: x is drawn before y.
  return {mm(rng.uniform(r.x0 + margin, r.x1 - margin)), mm(rng.uniform(r.y0 + margin, r.y1 - margin))};
}

void RoomDraw::set_home_and_object(Vec2 h, Vec2 o) {
  home = h;
  object = o;
  scene.home = {h.x, h.y};
  scene.object = {o.x, o.y};
}

int RoomDraw::add_group(const std::vector<Obstacle>& parts) {
  const int group = next_group++;
  for (const Obstacle& o : parts) placed.push_back({o, group});
  return group;
}

bool RoomDraw::clear_of_placed(Vec2 pt, double margin) const {
  for (const Placed& pl : placed)
    if (obstacle_contains(pl.box, {pt.x, pt.y}, margin)) return false;
  return true;
}

bool RoomDraw::acceptable(const Obstacle& o, int group, int narrow_with, bool narrow_wall) const {
  const auto walls = footprint_wall_distances(o, scene.width, scene.height);
  for (double d : walls) {
    if (std::abs(d) <= kFlushTol) continue;
    if (d < 0.0) return false;
    if (d < p.min_gap && !(narrow_wall && d >= p.narrow_gap - 0.002)) return false;
  }
  for (size_t i = 0; i < placed.size(); ++i) {
    if (placed[i].group == group) continue;
    const double d = footprint_distance(o, placed[i].box);
    const bool narrow = static_cast<int>(i) == narrow_with;
    if (d < (narrow ? p.narrow_gap - 0.002 : p.min_gap)) return false;
  }
  for (const auto& pt : {home, object})
    if (obstacle_contains(o, {pt.x, pt.y}, place_margin)) return false;
  return true;
}

Obstacle RoomDraw::furniture_box(double area) {
  const double aspect = rng.uniform(1.0, 3.0);
  const double limit = 0.5 * std::min(scene.width, scene.height);
  Obstacle o;
  o.size[0] = round_to(std::clamp(std::sqrt(area * aspect), 0.2, limit), 500.0);
  o.size[1] = round_to(std::clamp(area / o.size[0], 0.2, limit), 500.0);
  o.height = round_to(rng.uniform(0.4, 0.9), 100.0);
  return o;
}

bool RoomDraw::place_flush(Obstacle& o, const Rect& region) {
  const double w = scene.width, h = scene.height;
  const int wall = static_cast<int>(rng.uniform01() * 4.0) % 4;
  o.yaw_deg = 0.0;
  if (rng.uniform01() < 0.5) std::swap(o.size[0], o.size[1]);
  const double hx = 0.5 * o.size[0], hy = 0.5 * o.size[1];
  if (wall < 2) {  // left or right wall
    o.center[0] = mm(wall == 0 ? hx : w - hx);
    o.center[1] = mm(rng.uniform(region.y0 + hy, region.y1 - hy));
    return wall == 0 ? region.x0 <= 0.0 : region.x1 >= w;
  }
  // bottom or top wall
  o.center[1] = mm(wall == 2 ? hy : h - hy);
  o.center[0] = mm(rng.uniform(region.x0 + hx, region.x1 - hx));
  return wall == 2 ? region.y0 <= 0.0 : region.y1 >= h;
}

bool RoomDraw::place_furniture(double area, const Rect& region, double flush_fraction) {
  Obstacle o = furniture_box(area);
  const auto inside = [&](const Obstacle& b) {
    return b.center[0] >= region.x0 && b.center[0] <= region.x1 && b.center[1] >= region.y0 &&
           b.center[1] <= region.y1;
  };
  for (int t = 0; t < kPlacementTries * kShrinkRounds; ++t) {
    if (t > 0 && t % kPlacementTries == 0) o = furniture_box(area *= 0.8);
    bool ok = true;
    if (rng.uniform01() < flush_fraction) {
      ok = place_flush(o, region);
    } else {
      o.yaw_deg = round_to(rng.uniform(0.0, 180.0), 10.0);
      o.center = {mm(rng.uniform(region.x0, region.x1)), mm(rng.uniform(region.y0, region.y1))};
    }
    if (ok && inside(o) && acceptable(o, next_group)) {
      add_group({o});
      return true;
    }
  }
  return false;
}

bool RoomDraw::finish(double path_margin) {
  for (const Placed& pl : placed) scene.obstacles.push_back(pl.box);
  const Oracle oracle(scene, radius + path_margin);
  if (!oracle.free(home) || !oracle.free(object)) return false;
  return oracle.shortest_path(home, object).reachable;
}

std::vector<Obstacle> u_walls(Vec2 c, double yaw_deg, double inner, double depth, double wall) {
  const double ca = std::cos(deg_to_rad(yaw_deg)), sa = std::sin(deg_to_rad(yaw_deg));
  auto at = [&](double u, double v) {
    return std::array<double, 2>{mm(c.x + ca * u - sa * v), mm(c.y + sa * u + ca * v)};
  };
  return {
      {at(-0.5 * depth - 0.5 * wall, 0.0), {wall, round_to(inner + 2.0 * wall, 500.0)}, 0.5, yaw_deg},
      {at(-0.25 * wall, 0.5 * (inner + wall)), {round_to(depth + 0.5 * wall, 500.0), wall}, 0.5, yaw_deg},
      {at(-0.25 * wall, -0.5 * (inner + wall)), {round_to(depth + 0.5 * wall, 500.0), wall}, 0.5, yaw_deg},
  };
}

}  // namespace aif::families
