// validate_scene: a scene's checks against the robot and the config, one per concern, in the
// order a scene file states them: the room, the boxes, the object prior, home and object, and
// the way from one to the other.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "aif/error.hpp"
#include "aif/object_belief.hpp"
#include "aif/oracle.hpp"
#include "aif/scene_io.hpp"
#include "io/scene_text.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

using io::format_short;

bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool finite(std::array<double, 2> p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

// Every length within SceneLimits: a 1e12 m room would pass the geometry checks and then
// overflow the world and the figure.
std::string length_text(double hi) {
  return "expected a length from " + format_short(SceneLimits::kMinLength) + " to " +
         format_short(hi) + " m, got ";
}
bool in_limits(double x, double hi) {
  return x >= SceneLimits::kMinLength && x <= hi;  // false for NaN
}

// The checks of one scene: each throws InputError "<source>: <key>: <what>" on the first
// value it refuses.
struct SceneChecks {
  const Scene& scene;
  const Config& config;
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source + ": " + key + ": " + what);
  }
  void length(const std::string& key, double x, double hi) const {
    if (!positive(x)) fail(key, "expected a positive number, got " + format_short(x));
    if (!in_limits(x, hi)) fail(key, length_text(hi) + format_short(x));
  }
  // A rectangle's footprint: a box's or a prior region's, the same limits for both.
  void check_size(const std::string& key, std::array<double, 2> size) const {
    if (!positive(size[0]) || !positive(size[1]))
      fail(key, "expected two positive numbers, got " + point_text(size));
    if (!in_limits(size[0], SceneLimits::kMaxBoxSide) || !in_limits(size[1], SceneLimits::kMaxBoxSide)) {
      fail(key, "expected two lengths from " + format_short(SceneLimits::kMinLength) + " to " +
                    format_short(SceneLimits::kMaxBoxSide) + " m, got " + point_text(size));
    }
  }
  void check_yaw(const std::string& key, double yaw_deg) const {
    if (!std::isfinite(yaw_deg)) fail(key, "expected a number, got " + format_short(yaw_deg));
    if (std::abs(yaw_deg) > SceneLimits::kMaxYawDeg) {
      fail(key, "expected an angle from -" + format_short(SceneLimits::kMaxYawDeg) + " to " +
                    format_short(SceneLimits::kMaxYawDeg) + " degrees, got " + format_short(yaw_deg));
    }
  }

  // The room's sides and walls, and walls the rays see.
  void room() const;
  // The boxes: how many, and each one's place, size, height and yaw.
  void obstacles() const;
  // The object search's prior: its weights, its regions in the room, a cell it weighs, and the
  // object's place among them.
  void object_prior() const;
  // Home and object, inside the room and clear of the boxes.
  void places() const;
  // A way from home to the object.
  void reachable() const;
};

void SceneChecks::room() const {
  // The same value checks as the parser, for scenes built in code, and the limits.
  length("room.width", scene.width, SceneLimits::kMaxRoomSide);
  length("room.height", scene.height, SceneLimits::kMaxRoomSide);
  length("room.wall_thickness", scene.wall_thickness, SceneLimits::kMaxWall);
  length("room.wall_height", scene.wall_height, SceneLimits::kMaxWall);
  // Walls no taller than the ray fan would be invisible to the rays, as a box would be.
  if (scene.wall_height <= config.robot.sensor_height) {
    fail("room.wall_height", format_short(scene.wall_height) +
                                 " is not above robot.sensor_height (" +
                                 format_short(config.robot.sensor_height) +
                                 "): the rays would not see the walls");
  }
}

void SceneChecks::obstacles() const {
  if (scene.obstacles.size() > static_cast<std::size_t>(SceneLimits::kMaxObstacles))
    fail("obstacles", obstacle_count_text(scene.obstacles.size()));
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    if (!finite(o.center))
      fail(key + ".center", "expected two numbers [x, y], got " + point_text(o.center));
    // Far outside the room a box can do nothing but overflow the geometry.
    const double beyond = std::max(scene.width, scene.height);
    if (o.center[0] < -beyond || o.center[0] > scene.width + beyond || o.center[1] < -beyond ||
        o.center[1] > scene.height + beyond) {
      fail(key + ".center", point_text(o.center) + " is far outside the " + format_short(scene.width) +
                                " x " + format_short(scene.height) + " room (expected within " +
                                format_short(beyond) + " m of it)");
    }
    check_size(key + ".size", o.size);
    length(key + ".height", o.height, SceneLimits::kMaxHeight);
    // A box no taller than the ray fan blocks the footprint sweep but no ray sees it.
    if (o.height <= config.robot.sensor_height) {
      fail(key + ".height", format_short(o.height) + " is not above robot.sensor_height (" +
                                format_short(config.robot.sensor_height) + "): the rays would not see it");
    }
    check_yaw(key + ".yaw_deg", o.yaw_deg);
  }

}

void SceneChecks::object_prior() const {
  const ObjectPrior& prior = *scene.object_prior;
  const auto weight = [&](const std::string& key, double w) {
    if (!std::isfinite(w) || w < 0.0 || w > SceneLimits::kMaxPriorWeight) {
      fail(key, "expected a weight from 0 to " + format_short(SceneLimits::kMaxPriorWeight) +
                    ", got " + format_short(w));
    }
  };
  weight("object_prior.background", prior.background);
  if (prior.regions.size() > static_cast<std::size_t>(SceneLimits::kMaxPriorRegions))
    fail("object_prior.regions", std::to_string(prior.regions.size()) + " regions; a prior holds at most " +
                                     std::to_string(SceneLimits::kMaxPriorRegions));
  for (std::size_t i = 0; i < prior.regions.size(); ++i) {
    const PriorRegion& r = prior.regions[i];
    const std::string key = "object_prior.regions[" + std::to_string(i) + "]";
    if (!finite(r.center))
      fail(key + ".center", "expected two numbers [x, y], got " + point_text(r.center));
    check_size(key + ".size", r.size);
    check_yaw(key + ".yaw_deg", r.yaw_deg);
    // A region must reach into the room (its circumcircle at least): one wholly outside it
    // weighs no cell, a mistake in the file.
    const double reach = 0.5 * std::hypot(r.size[0], r.size[1]);
    if (r.center[0] < -reach || r.center[0] > scene.width + reach || r.center[1] < -reach ||
        r.center[1] > scene.height + reach) {
      fail(key + ".center", point_text(r.center) + " puts the region wholly outside the " +
                                format_short(scene.width) + " x " + format_short(scene.height) + " room");
    }
    weight(key + ".weight", r.weight);
  }
  const GridGeometry grid = belief_grid(config.map, scene.width, scene.height);
  const std::vector<double> p = prior_probability(grid, prior);
  if (p.empty()) {
    fail("object_prior", "no cell of the " + std::to_string(grid.nx) + " x " +
                             std::to_string(grid.ny) +
                             " map weighs more than 0 (background 0, and no region with a "
                             "weight holds a cell centre)");
  }
  // A place of prior 0 stays 0 (Bayes' rule never raises it): a search could never find an
  // object there.
  if (finite(scene.object) &&
      p[static_cast<size_t>(grid.cell_index(scene.object[0], scene.object[1]))] <= 0.0) {
    fail("object_prior", "the object's place " + point_text(scene.object) +
                             " weighs 0, so a search could never find it there (give the "
                             "background or a region holding it a weight)");
  }
}

void SceneChecks::places() const {
  // Home and object: inside the room with the robot's clearance from the walls, and outside
  // every box grown by what has to fit there (the robot body at home, the cube at the object).
  const double radius = config.robot.radius;
  const auto check_place = [&](const std::string& key, std::array<double, 2> p, double margin,
                               const std::string& margin_name) {
    if (!finite(p)) fail(key, "expected two numbers [x, y], got " + point_text(p));
    if (p[0] < radius || p[0] > scene.width - radius || p[1] < radius ||
        p[1] > scene.height - radius) {
      fail(key, point_text(p) + " is not inside the " + format_short(scene.width) + " x " +
                    format_short(scene.height) + " room with robot.radius (" +
                    format_short(radius) + ") clearance from the walls");
    }
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
      if (obstacle_contains(scene.obstacles[i], p, margin)) {
        fail(key, point_text(p) + " lies inside obstacles[" + std::to_string(i) + "] grown by " +
                      margin_name + " (" + format_short(margin) + ")");
      }
    }
  };
  check_place("home", scene.home, radius, "robot.radius");
  check_place("object", scene.object, 0.5 * config.object.size, "half of object.size");
}

void SceneChecks::reachable() const {
  const double radius = config.robot.radius;
  // The robot must be able to drive from home to within grasp range of the object, and see it
  // from there: no furniture between (the gripper does not reach through a wall).
  const Oracle oracle(scene, radius);
  const Vec2 object{scene.object[0], scene.object[1]};
  const OraclePath path = oracle.shortest_path({scene.home[0], scene.home[1]}, object);
  const bool in_reach = path.reachable && !path.waypoints.empty() &&
                        distance(path.waypoints.back(), object) < config.grasp.range &&
                        line_clear_of_furniture(scene, path.waypoints.back(), object);
  if (!in_reach) {
    fail("object", point_text(scene.object) + " cannot be reached from home " +
                       point_text(scene.home) + " by a robot of robot.radius (" +
                       format_short(radius) + "): the furniture closes every way");
  }
}

}  // namespace

void check_map_grid(const MapConfig& map, double width, double height, const std::string& source) {
  using io::format_short;
  const auto count_text = [](double n) {  // in digits, however large ("6000000000000")
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", n);
    return std::string(buf);
  };
  // In doubles: a side over a tiny cell_size is past any integer.
  const bool sized = map.cell_size > 0.0;
  const double nx = sized ? std::max(2.0, std::round(width / map.cell_size)) : map.cells;
  const double ny = sized ? std::max(2.0, std::round(height / map.cell_size)) : map.cells;
  const std::string key = sized ? "map.cell_size" : "map.cells";
  const std::string grid = (sized ? format_short(map.cell_size) + " m cells in the " + format_short(width) + " x " +
                                        format_short(height) + " m room make "
                                  : std::string()) +
                           count_text(nx) + " x " + count_text(ny) + " cells";
  if (std::max(nx, ny) > GridLimits::kMaxCellsPerSide)
    throw InputError(source + ": " + key + ": " + grid + ", more than " +
                     std::to_string(GridLimits::kMaxCellsPerSide) + " a side");
  const double bytes = nx * ny * GridLimits::kGridBytesPerCell;
  if (bytes > GridLimits::kGridMemoryBudget) {
    char need[32];
    std::snprintf(need, sizeof need, "%.1f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
    throw InputError(source + ": " + key + ": " + grid + ", which would need about " + need +
                     " for the maps, more than the 1 GiB an episode may take (at most 4194304 cells, 2048 x 2048)");
  }
}

void validate_scene(const Scene& scene, const Config& config, const std::string& source) {
  const SceneChecks checks{scene, config, source};
  checks.room();
  check_map_grid(config.map, scene.width, scene.height, source);  // the belief's grid in memory
  checks.obstacles();
  if (scene.object_prior) checks.object_prior();
  checks.places();
  checks.reachable();
}

}  // namespace aif
