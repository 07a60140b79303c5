// Scene YAML: reading (strict: unknown keys and bad values are errors naming the key), geometry
// checks against the robot, and printing in the same format.
//
//   room: {width: 6.0, height: 6.0, wall_thickness: 0.1, wall_height: 0.5}  # last two optional
//   home: [0.8, 0.8]
//   object: [4.8, 4.8]
//   obstacles:                                   # optional; an empty room is allowed
//     - {center: [2.0, 2.5], size: [1.2, 0.4], height: 0.6, yaw_deg: 0.0}  # height, yaw optional
//   object_prior:                                # optional: the object search's prior
//     background: 1.0                            # optional, 1 when absent
//     regions:                                   # optional
//       - {center: [2.0, 2.5], size: [1.2, 0.4], weight: 20.0, yaw_deg: 0.0}  # yaw optional
#include "aif/scene_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>
#include <vector>

#include "aif/error.hpp"
#include "aif/belief.hpp"
#include "aif/files.hpp"
#include "aif/nearest_name.hpp"
#include "aif/object_belief.hpp"
#include "aif/oracle.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

// One YAML map being read: checks its keys once, then hands out values by name. `path` is the
// map's own key in messages ("" for the top level, "room", "obstacles[2]").
class MapReader {
 public:
  MapReader(const YAML::Node& map, std::string source, std::string path,
            const std::vector<std::string>& allowed)
      : map_(map), source_(std::move(source)), path_(std::move(path)) {
    std::set<std::string> seen;
    for (const auto& item : map_) {
      const std::string name = item.first.IsScalar() ? item.first.Scalar() : "?";
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) (list += list.empty() ? "" : ", ") += a;
        fail(name, "unknown key" + did_you_mean(name, allowed) + " (expected " + list + ")");
      }
      // yaml-cpp keeps both copies of a duplicate key; refuse rather than pick one.
      if (!seen.insert(name).second) fail(name, "given twice");
    }
  }

  bool has(const std::string& name) const { return map_[name].IsDefined(); }
  const YAML::Node operator[](const std::string& name) const { return map_[name]; }

  // The key's full name in messages: "room.width", "obstacles[2].size", "home".
  std::string key(const std::string& name) const {
    return path_.empty() ? name : path_ + "." + name;
  }

  [[noreturn]] void fail(const std::string& name, const std::string& what) const {
    throw InputError(source_ + ": " + key(name) + ": " + what);
  }
  [[noreturn]] void expected(const std::string& name, const std::string& what) const {
    fail(name, "expected " + what + ", got " + io::describe(map_[name]));
  }

  void require(const std::string& name) const {
    if (!has(name)) fail(name, "missing");
  }

  double number(const std::string& name) const {
    const auto x = io::read_number(map_[name]);
    if (!x || !std::isfinite(*x)) expected(name, "a number");
    return *x;
  }
  double positive(const std::string& name) const {
    const auto x = io::read_number(map_[name]);
    if (!x || !std::isfinite(*x) || *x <= 0.0) expected(name, "a positive number");
    return *x;
  }
  std::array<double, 2> point(const std::string& name) const {
    const auto p = io::read_pair(map_[name]);
    if (!p) expected(name, "two numbers [x, y]");
    return *p;
  }
  std::array<double, 2> extent(const std::string& name) const {
    const auto p = io::read_pair(map_[name]);
    if (!p || (*p)[0] <= 0.0 || (*p)[1] <= 0.0) expected(name, "two positive numbers");
    return *p;
  }

 private:
  YAML::Node map_;
  std::string source_;
  std::string path_;
};

Obstacle read_obstacle(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (!node.IsMap()) {
    throw InputError(source + ": " + path +
                     ": expected a map {center, size, height, yaw_deg}, got " + io::describe(node));
  }
  const MapReader box(node, source, path, {"center", "size", "height", "yaw_deg"});
  box.require("center");
  box.require("size");
  Obstacle o;  // height and yaw_deg keep their defaults when absent
  o.center = box.point("center");
  o.size = box.extent("size");
  if (box.has("height")) o.height = box.positive("height");
  if (box.has("yaw_deg")) o.yaw_deg = box.number("yaw_deg");
  return o;
}

double non_negative(const MapReader& map, const std::string& name) {
  const auto x = io::read_number(map[name]);
  if (!x || !std::isfinite(*x) || *x < 0.0) map.expected(name, "a number >= 0");
  return *x;
}

PriorRegion read_prior_region(const YAML::Node& node, const std::string& source,
                              const std::string& path) {
  if (!node.IsMap()) {
    throw InputError(source + ": " + path +
                     ": expected a map {center, size, weight, yaw_deg}, got " + io::describe(node));
  }
  const MapReader region(node, source, path, {"center", "size", "weight", "yaw_deg"});
  for (const char* name : {"center", "size", "weight"}) region.require(name);
  PriorRegion r;
  r.center = region.point("center");
  r.size = region.extent("size");
  r.weight = non_negative(region, "weight");
  if (region.has("yaw_deg")) r.yaw_deg = region.number("yaw_deg");
  return r;
}

ObjectPrior read_object_prior(const MapReader& top, const std::string& source) {
  if (!top["object_prior"].IsMap()) top.expected("object_prior", "a map {background, regions}");
  const MapReader prior(top["object_prior"], source, "object_prior", {"background", "regions"});
  ObjectPrior p;
  if (prior.has("background")) p.background = non_negative(prior, "background");
  const YAML::Node regions = prior["regions"];
  if (regions.IsDefined() && !regions.IsNull()) {
    if (!regions.IsSequence()) prior.expected("regions", "a list of regions");
    if (regions.size() > static_cast<std::size_t>(SceneLimits::kMaxPriorRegions)) {
      prior.fail("regions", std::to_string(regions.size()) + " regions; a prior holds at most " +
                                std::to_string(SceneLimits::kMaxPriorRegions));
    }
    for (std::size_t i = 0; i < regions.size(); ++i) {
      p.regions.push_back(read_prior_region(regions[i], source,
                                            "object_prior.regions[" + std::to_string(i) + "]"));
    }
  }
  return p;
}

// "(x, y)" for messages (appending, as GCC 12 warns falsely on "literal" + std::string&&).
std::string point_text(std::array<double, 2> p) {
  std::string out = "(";
  out += io::format_short(p[0]);
  out += ", ";
  out += io::format_short(p[1]);
  return out += ")";
}

std::string obstacle_count_text(std::size_t n) {
  return std::to_string(n) + " boxes; a scene holds at most " +
         std::to_string(SceneLimits::kMaxObstacles);
}

}  // namespace

Scene load_scene_file(const std::string& path) {
  return parse_scene_yaml(read_file(path), path);
}

Scene parse_scene_yaml(const std::string& text, const std::string& source) {
  const YAML::Node root = io::parse_yaml(text, source);
  if (!root.IsMap()) {
    throw InputError(source + ": expected a scene map with room, home, object, obstacles, got " +
                     io::describe(root));
  }
  const MapReader top(root, source, "", {"room", "home", "object", "obstacles", "object_prior"});
  for (const char* name : {"room", "home", "object"}) top.require(name);

  Scene scene;
  if (!top["room"].IsMap())
    top.expected("room", "a map {width, height, wall_thickness, wall_height}");
  const MapReader room(top["room"], source, "room",
                       {"width", "height", "wall_thickness", "wall_height"});
  room.require("width");
  room.require("height");
  scene.width = room.positive("width");
  scene.height = room.positive("height");
  if (room.has("wall_thickness")) scene.wall_thickness = room.positive("wall_thickness");
  if (room.has("wall_height")) scene.wall_height = room.positive("wall_height");

  scene.home = top.point("home");
  scene.object = top.point("object");

  const YAML::Node obstacles = top["obstacles"];
  if (obstacles.IsDefined() && !obstacles.IsNull()) {
    if (!obstacles.IsSequence()) top.expected("obstacles", "a list of boxes");
    // Refused before the boxes are read: the checks and the world cost grows with their number.
    if (obstacles.size() > static_cast<std::size_t>(SceneLimits::kMaxObstacles))
      top.fail("obstacles", obstacle_count_text(obstacles.size()));
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      scene.obstacles.push_back(
          read_obstacle(obstacles[i], source, "obstacles[" + std::to_string(i) + "]"));
    }
  }
  if (top.has("object_prior")) scene.object_prior = read_object_prior(top, source);
  return scene;
}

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
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw InputError(source + ": " + key + ": " + what);
  };
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  const auto finite = [](std::array<double, 2> p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]);
  };
  using io::format_short;

  // Every length within SceneLimits: a 1e12 m room would pass the geometry checks and then
  // overflow the world and the figure.
  const auto length_text = [&](double hi) {
    return "expected a length from " + format_short(SceneLimits::kMinLength) + " to " +
           format_short(hi) + " m, got ";
  };
  const auto in_limits = [](double x, double hi) {
    return x >= SceneLimits::kMinLength && x <= hi;  // false for NaN
  };
  const auto length = [&](const std::string& key, double x, double hi) {
    if (!positive(x)) fail(key, "expected a positive number, got " + format_short(x));
    if (!in_limits(x, hi)) fail(key, length_text(hi) + format_short(x));
  };

  // The same value checks as the parser, for scenes built in code, and the limits.
  length("room.width", scene.width, SceneLimits::kMaxRoomSide);
  length("room.height", scene.height, SceneLimits::kMaxRoomSide);
  length("room.wall_thickness", scene.wall_thickness, SceneLimits::kMaxWall);
  length("room.wall_height", scene.wall_height, SceneLimits::kMaxWall);
  check_map_grid(config.map, scene.width, scene.height, source);
  // Walls no taller than the ray fan would be invisible to the rays, as a box would be.
  if (scene.wall_height <= config.robot.sensor_height) {
    fail("room.wall_height", format_short(scene.wall_height) +
                                 " is not above robot.sensor_height (" +
                                 format_short(config.robot.sensor_height) +
                                 "): the rays would not see the walls");
  }
  // A rectangle's footprint: a box's or a prior region's, the same limits for both.
  const auto check_size = [&](const std::string& key, std::array<double, 2> size) {
    if (!positive(size[0]) || !positive(size[1]))
      fail(key, "expected two positive numbers, got " + point_text(size));
    if (!in_limits(size[0], SceneLimits::kMaxBoxSide) || !in_limits(size[1], SceneLimits::kMaxBoxSide)) {
      fail(key, "expected two lengths from " + format_short(SceneLimits::kMinLength) + " to " +
                    format_short(SceneLimits::kMaxBoxSide) + " m, got " + point_text(size));
    }
  };
  const auto check_yaw = [&](const std::string& key, double yaw_deg) {
    if (!std::isfinite(yaw_deg)) fail(key, "expected a number, got " + format_short(yaw_deg));
    if (std::abs(yaw_deg) > SceneLimits::kMaxYawDeg) {
      fail(key, "expected an angle from -" + format_short(SceneLimits::kMaxYawDeg) + " to " +
                    format_short(SceneLimits::kMaxYawDeg) + " degrees, got " + format_short(yaw_deg));
    }
  };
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

  if (scene.object_prior) {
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

std::string scene_to_yaml(const Scene& scene) {
  using io::format_yaml_number;
  std::string out =
      "# aif scene: room extent (m), home and object positions (m), furniture boxes\n"
      "# (footprint centre and size in m, height in m, yaw about z in degrees).\n";
  out += "room: {width: " + format_yaml_number(scene.width) +
         ", height: " + format_yaml_number(scene.height) +
         ", wall_thickness: " + format_yaml_number(scene.wall_thickness) +
         ", wall_height: " + format_yaml_number(scene.wall_height) + "}\n";
  out += "home: " + io::format_yaml_pair(scene.home) + "\n";
  out += "object: " + io::format_yaml_pair(scene.object) + "\n";
  if (scene.obstacles.empty()) {
    out += "obstacles: []\n";
  } else {
    out += "obstacles:\n";
    for (const Obstacle& o : scene.obstacles) {
      out += "  - {center: " + io::format_yaml_pair(o.center) +
             ", size: " + io::format_yaml_pair(o.size) + ", height: " + format_yaml_number(o.height) +
             ", yaw_deg: " + format_yaml_number(o.yaw_deg) + "}\n";
    }
  }
  if (scene.object_prior) {
    const ObjectPrior& prior = *scene.object_prior;
    out += "object_prior:\n  background: " + format_yaml_number(prior.background) + "\n";
    if (prior.regions.empty()) return out + "  regions: []\n";
    out += "  regions:\n";
    for (const PriorRegion& r : prior.regions) {
      out += "    - {center: " + io::format_yaml_pair(r.center) +
             ", size: " + io::format_yaml_pair(r.size) + ", weight: " + format_yaml_number(r.weight) +
             ", yaw_deg: " + format_yaml_number(r.yaw_deg) + "}\n";
    }
  }
  return out;
}

}  // namespace aif
