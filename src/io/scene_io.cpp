// Scene YAML: reading (strict: unknown keys and bad values are errors naming the key) and
// printing in the same format; the geometry checks against the robot are scene_validation.cpp's.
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
#include <set>
#include <utility>
#include <vector>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/nearest_name.hpp"
#include "io/scene_text.hpp"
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
