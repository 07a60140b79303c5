// Procedural rooms (see include/aif/random_scene.hpp). One draw: home and object, the dead
// ends between them, then the furniture box by box; any check that fails rejects the whole draw.
// Every coordinate is rounded to the millimetre (sizes to 2 mm, yaws to 0.1 degree) as it is
// drawn, and checked after rounding, so the room printed as YAML reads back bit for bit.
#include "aif/random_scene.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/math.hpp"
#include "aif/oracle.hpp"
#include "aif/rng.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

constexpr double kFlushTol = 1e-9;       // a box this close to a wall is flush against it (m)
constexpr uint64_t kRoomDrawStream = 0x5CE7E5CE7E5CE7E5ull;  // the draws of a room from its seed
constexpr int kMaxAttempts = 2000;
constexpr int kPlacementTries = 60;
constexpr int kShrinkRounds = 3;

// x rounded to a multiple of 1 / per_unit; dividing the integer count by per_unit gives the
// double nearest to the decimal, so it prints short ("3.066", not "3.0660000000000003").
double round_to(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }
double mm(double x) { return round_to(x, 1000.0); }

// A box with the group it belongs to: the boxes of one dead end touch each other on purpose.
struct Placed {
  Obstacle box;
  int group = 0;
};

class Draw {
 public:
  Draw(const Config& c, Rng& rng, double clutter) : p_(c.random_scene), rng_(rng), clutter_(clutter) {
    radius_ = c.robot.radius;
    // Home and the object may jitter by +/- task.jitter on each axis: keep that whole square,
    // grown by the robot and the clearance, free of walls and boxes.
    place_margin_ = radius_ + c.task.jitter * std::sqrt(2.0) + p_.clearance;
    wall_margin_ = radius_ + c.task.jitter + p_.clearance;
  }

  bool run(Scene& scene) {
    scene = Scene{};
    scene.width = p_.width;
    scene.height = p_.height;
    scene.obstacles.clear();
    placed_.clear();
    if (!draw_home_and_object(scene)) return false;
    for (int k = 0; k < p_.dead_ends; ++k)
      if (!draw_dead_end(scene, k)) return false;
    if (!draw_furniture(scene)) return false;
    for (const Placed& pl : placed_) scene.obstacles.push_back(pl.box);
    // The robot, grown by the clearance, must get from home to the object.
    const Oracle oracle(scene, radius_ + p_.clearance);
    const Vec2 home{scene.home[0], scene.home[1]}, object{scene.object[0], scene.object[1]};
    if (!oracle.free(home) || !oracle.free(object)) return false;
    return oracle.shortest_path(home, object).reachable;
  }

 private:
  Vec2 random_point(double margin) {
    return {mm(rng_.uniform(margin, p_.width - margin)), mm(rng_.uniform(margin, p_.height - margin))};
  }

  bool draw_home_and_object(Scene& scene) {
    const Vec2 home = random_point(wall_margin_);
    for (int t = 0; t < 100; ++t) {
      const Vec2 object = random_point(wall_margin_);
      if (distance(home, object) >= p_.min_separation) {
        scene.home = {home.x, home.y};
        scene.object = {object.x, object.y};
        home_ = home;
        object_ = object;
        return true;
      }
    }
    return false;
  }

  // Is `o` (of `group`) an acceptable addition: inside the room, each wall either flush or at
  // least min_gap away, every other group's box at least min_gap away (`narrow_with` may be as
  // close as narrow_gap), and home and the object clear?
  bool acceptable(const Obstacle& o, int group, int narrow_with = -1, bool narrow_wall = false) const {
    const auto walls = footprint_wall_distances(o, p_.width, p_.height);
    for (double d : walls) {
      if (std::abs(d) <= kFlushTol) continue;
      if (d < 0.0) return false;
      if (d < p_.min_gap && !(narrow_wall && d >= p_.narrow_gap - 0.002)) return false;
    }
    for (size_t i = 0; i < placed_.size(); ++i) {
      if (placed_[i].group == group) continue;
      const double d = footprint_distance(o, placed_[i].box);
      const bool narrow = static_cast<int>(i) == narrow_with;
      if (d < (narrow ? p_.narrow_gap - 0.002 : p_.min_gap)) return false;
    }
    for (const auto& pt : {home_, object_})
      if (obstacle_contains(o, {pt.x, pt.y}, place_margin_)) return false;
    return true;
  }

  // A U of three thin walls, opening toward home, centred on the way home -> object.
  bool draw_dead_end(Scene&, int k) {
    const double lo = 0.3 + 0.4 * k / std::max(1, p_.dead_ends);
    const double hi = 0.3 + 0.4 * (k + 1) / std::max(1, p_.dead_ends);
    for (int t = 0; t < kPlacementTries; ++t) {
      const double f = rng_.uniform(lo, hi);
      const double inner = round_to(rng_.uniform(0.8, 1.2), 500.0);   // opening width
      const double depth = round_to(rng_.uniform(0.7, 1.1), 500.0);   // arm length
      const double wall = round_to(rng_.uniform(0.08, 0.14), 250.0);  // thickness
      const Vec2 c{home_.x + f * (object_.x - home_.x), home_.y + f * (object_.y - home_.y)};
      // Axis u points from the U's centre toward home; the back wall lies on the object's side.
      const double axis = std::atan2(home_.y - c.y, home_.x - c.x) + rng_.uniform(-0.3, 0.3);
      const double yaw_deg = round_to(rad_to_deg(axis), 10.0);
      const double ca = std::cos(deg_to_rad(yaw_deg)), sa = std::sin(deg_to_rad(yaw_deg));
      auto at = [&](double u, double v) {
        return std::array<double, 2>{mm(c.x + ca * u - sa * v), mm(c.y + sa * u + ca * v)};
      };
      // The arms reach half a wall thickness into the back wall, so the three overlap.
      const std::vector<Obstacle> parts = {
          {at(-0.5 * depth - 0.5 * wall, 0.0), {wall, round_to(inner + 2.0 * wall, 500.0)}, 0.5, yaw_deg},
          {at(-0.25 * wall, 0.5 * (inner + wall)), {round_to(depth + 0.5 * wall, 500.0), wall}, 0.5, yaw_deg},
          {at(-0.25 * wall, -0.5 * (inner + wall)), {round_to(depth + 0.5 * wall, 500.0), wall}, 0.5, yaw_deg},
      };
      const int group = next_group_++;
      bool ok = true;
      for (const Obstacle& o : parts) ok = ok && acceptable(o, group);
      if (!ok) continue;
      for (const Obstacle& o : parts) placed_.push_back({o, group});
      return true;
    }
    return false;
  }

  Obstacle furniture_box(double area) {
    const double aspect = rng_.uniform(1.0, 3.0);
    const double limit = 0.5 * std::min(p_.width, p_.height);
    Obstacle o;
    o.size[0] = round_to(std::clamp(std::sqrt(area * aspect), 0.2, limit), 500.0);
    o.size[1] = round_to(std::clamp(area / o.size[0], 0.2, limit), 500.0);
    o.height = round_to(rng_.uniform(0.4, 0.9), 100.0);
    return o;
  }

  bool draw_furniture(Scene&) {
    const int n = p_.obstacles;
    if (n == 0) return true;
    std::vector<double> weights(static_cast<size_t>(n));
    double sum = 0.0;
    for (double& w : weights) sum += (w = rng_.uniform(0.5, 1.5));
    // Largest first: they are the hardest to fit. A box that finds no place in a round of
    // tries is shrunk (its area by a fifth) and tried again, a few times.
    std::sort(weights.begin(), weights.end(), std::greater<>());
    const double total = clutter_ * p_.width * p_.height;
    for (int k = 0; k < n; ++k) {
      double area = total * weights[static_cast<size_t>(k)] / sum;
      Obstacle o = furniture_box(area);
      const bool narrow = k < p_.narrow_gaps;
      bool placed = false;
      for (int t = 0; t < kPlacementTries * kShrinkRounds && !placed; ++t) {
        if (t > 0 && t % kPlacementTries == 0) o = furniture_box(area *= 0.8);
        int narrow_with = -1;
        bool narrow_wall = false;
        if (narrow) {
          placed = place_narrow(o, narrow_with, narrow_wall);
        } else if (rng_.uniform01() < p_.flush_fraction) {
          place_flush(o);
          placed = true;
        } else {
          o.yaw_deg = round_to(rng_.uniform(0.0, 180.0), 10.0);
          o.center = {mm(rng_.uniform(0.0, p_.width)), mm(rng_.uniform(0.0, p_.height))};
          placed = true;
        }
        placed = placed && acceptable(o, next_group_, narrow_with, narrow_wall);
      }
      if (!placed) return false;
      placed_.push_back({o, next_group_++});
    }
    return true;
  }

  // Axis-aligned against one of the four walls, touching it.
  void place_flush(Obstacle& o) {
    const int wall = static_cast<int>(rng_.uniform01() * 4.0) % 4;
    o.yaw_deg = 0.0;
    if (rng_.uniform01() < 0.5) std::swap(o.size[0], o.size[1]);
    const double hx = 0.5 * o.size[0], hy = 0.5 * o.size[1];
    if (wall < 2) {  // left or right wall
      o.center[0] = mm(wall == 0 ? hx : p_.width - hx);
      o.center[1] = mm(rng_.uniform(hy, p_.height - hy));
    } else {  // bottom or top wall
      o.center[1] = mm(wall == 2 ? hy : p_.height - hy);
      o.center[0] = mm(rng_.uniform(hx, p_.width - hx));
    }
  }

  // Beside a random earlier box (same yaw, a narrow_gap away across one of its sides) or, with
  // none yet, parallel to a wall a narrow_gap away from it.
  bool place_narrow(Obstacle& o, int& narrow_with, bool& narrow_wall) {
    std::vector<int> candidates;
    for (size_t i = 0; i < placed_.size(); ++i) candidates.push_back(static_cast<int>(i));
    if (candidates.empty() || rng_.uniform01() < 0.25) {
      place_flush(o);
      // Move it off the wall by the gap.
      const auto d = footprint_wall_distances(o, p_.width, p_.height);
      if (std::abs(d[0]) <= kFlushTol) o.center[0] = mm(o.center[0] + p_.narrow_gap);
      else if (std::abs(d[1]) <= kFlushTol) o.center[0] = mm(o.center[0] - p_.narrow_gap);
      else if (std::abs(d[2]) <= kFlushTol) o.center[1] = mm(o.center[1] + p_.narrow_gap);
      else o.center[1] = mm(o.center[1] - p_.narrow_gap);
      narrow_wall = true;
      return true;
    }
    narrow_with = candidates[static_cast<size_t>(rng_.uniform01() * candidates.size()) % candidates.size()];
    const Obstacle& n = placed_[static_cast<size_t>(narrow_with)].box;
    o.yaw_deg = n.yaw_deg;
    const int side = static_cast<int>(rng_.uniform01() * 4.0) % 4;
    const double ca = std::cos(deg_to_rad(n.yaw_deg)), sa = std::sin(deg_to_rad(n.yaw_deg));
    double u = 0.0, v = 0.0;
    if (side < 2) {
      u = (side == 0 ? 1.0 : -1.0) * (0.5 * (n.size[0] + o.size[0]) + p_.narrow_gap);
      v = rng_.uniform(-0.5, 0.5) * n.size[1];
    } else {
      v = (side == 2 ? 1.0 : -1.0) * (0.5 * (n.size[1] + o.size[1]) + p_.narrow_gap);
      u = rng_.uniform(-0.5, 0.5) * n.size[0];
    }
    o.center = {mm(n.center[0] + ca * u - sa * v), mm(n.center[1] + sa * u + ca * v)};
    return true;
  }

  const RandomSceneConfig& p_;
  Rng& rng_;
  double clutter_;
  double radius_ = 0.2, place_margin_ = 0.0, wall_margin_ = 0.0;
  Vec2 home_, object_;
  std::vector<Placed> placed_;
  int next_group_ = 0;
};

}  // namespace

void validate_random_scene_params(const Config& config) {
  // Each knob's own range (the config table), then the checks between knobs and the robot.
  validate_config_section(config, "random_scene", "random scene");
  const RandomSceneConfig& p = config.random_scene;
  auto fail = [](const std::string& key, const std::string& what) {
    throw InputError("random scene: random_scene." + key + ": " + what);
  };
  using io::format_short;
  if (p.clutter_max >= 0.0 && p.clutter_max < p.clutter)
    fail("clutter_max", "expected at least random_scene.clutter (" + format_short(p.clutter) +
                            ") or -1 (no range), got " + format_short(p.clutter_max));
  if (p.clutter > 0.0 && p.obstacles == 0) fail("obstacles", "clutter > 0 needs at least one box");
  if (p.narrow_gaps > p.obstacles)
    fail("narrow_gaps", "expected at most random_scene.obstacles (" + std::to_string(p.obstacles) +
                            "), got " + std::to_string(p.narrow_gaps));
  if (p.narrow_gap <= 2.0 * config.robot.radius)
    fail("narrow_gap", "expected more than 2 x robot.radius (" +
                           format_short(2.0 * config.robot.radius) + " m), got " +
                           format_short(p.narrow_gap));
  const double margin = config.robot.radius + config.task.jitter + p.clearance;
  const double span = std::hypot(p.width - 2.0 * margin, p.height - 2.0 * margin);
  if (p.width <= 2.0 * margin || p.height <= 2.0 * margin)
    fail("width", "the room leaves no place for home and the object");
  if (p.min_separation > 0.9 * span)
    fail("min_separation", "expected a distance in [0, " + format_short(0.9 * span) +
                               "] m in this room, got " + format_short(p.min_separation));
}

RandomSceneResult random_scene(const Config& config, uint64_t seed) {
  validate_random_scene_params(config);
  const RandomSceneConfig& p = config.random_scene;
  Rng rng(seed ^ kRoomDrawStream);
  RandomSceneResult out;
  out.clutter = p.clutter_max > p.clutter ? rng.uniform(p.clutter, p.clutter_max) : p.clutter;
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    Draw draw(config, rng, out.clutter);
    if (draw.run(out.scene)) {
      out.attempts = attempt;
      return out;
    }
  }
  throw InputError("random scene: seed " + std::to_string(seed) + ": no valid room in " +
                   std::to_string(kMaxAttempts) +
                   " draws; ask for less clutter, fewer boxes, smaller gaps or less separation");
}

}  // namespace aif
