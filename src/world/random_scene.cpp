// Procedural rooms (see include/aif/random_scene.hpp): the knob checks and the draws. Each room
// family's generator lives in src/world/families/ and fills one draw; any check that fails
// rejects the whole draw, and the next is drawn from the same stream. Every coordinate is
// rounded to the millimetre (sizes to 2 mm, yaws to 0.1 degree) as it is drawn, and checked
// after rounding, so the room printed as YAML reads back bit for bit.
#include "aif/random_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/rng.hpp"
#include "io/yaml_read.hpp"
#include "world/families/family.hpp"

namespace aif {

namespace {

constexpr uint64_t kRoomDrawStream = 0x5CE7E5CE7E5CE7E5ull;  // the draws of a room from its seed
constexpr int kMaxAttempts = 2000;

// The knobs only the furnished family reads: the others draw their own furniture.
struct FurnitureKnob {
  const char* key;
  bool (*differs)(const RandomSceneConfig& p, const RandomSceneConfig& defaults);
};
const std::vector<FurnitureKnob>& furniture_knobs() {
  static const std::vector<FurnitureKnob> knobs = {
      {"obstacles", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.obstacles != d.obstacles; }},
      {"clutter", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.clutter != d.clutter; }},
      {"clutter_max", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.clutter_max != d.clutter_max; }},
      {"narrow_gaps", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.narrow_gaps != d.narrow_gaps; }},
      {"narrow_gap", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.narrow_gap != d.narrow_gap; }},
      {"dead_ends", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.dead_ends != d.dead_ends; }},
      {"flush_fraction", [](const RandomSceneConfig& p, const RandomSceneConfig& d) { return p.flush_fraction != d.flush_fraction; }},
  };
  return knobs;
}

// The checks of the families other than furnished: knobs they do not read left at their
// defaults, a room the keys give that holds the family's structure, doors the robot fits.
void validate_family(const Config& config) {
  const RandomSceneConfig& p = config.random_scene;
  const families::FamilySpec& f = families::family_spec(p.family);
  const std::string name = to_string(p.family);
  const RandomSceneConfig defaults;
  auto fail = [](const std::string& key, const std::string& what) {
    throw InputError("random scene: " + key + ": " + what);
  };
  using io::format_short;
  for (const FurnitureKnob& k : furniture_knobs())
    if (k.differs(p, defaults))
      fail(std::string("random_scene.") + k.key,
           "the " + name + " family draws its own " + f.own_text + "; leave this knob at its default");
  if (f.own_size) {
    if (p.width != defaults.width || p.height != defaults.height)
      fail(p.width != defaults.width ? "random_scene.width" : "random_scene.height",
           "the " + name + " family draws its own room size (" + f.own_size_text +
               "); leave width and height at " + format_short(defaults.width));
  } else {
    const double longer = std::max(p.width, p.height), shorter = std::min(p.width, p.height);
    const std::string key = p.width >= p.height ? "random_scene.width" : "random_scene.height";
    const std::string other = p.width >= p.height ? "random_scene.height" : "random_scene.width";
    if (longer < f.min_long_side)
      fail(key, "the " + name + " family needs a room at least " + format_short(f.min_long_side) +
                    " m along one side, got " + format_short(p.width) + " x " + format_short(p.height));
    if (shorter < f.min_short_side)
      fail(other, "the " + name + " family needs a room at least " + format_short(f.min_short_side) +
                      " m along its shorter side, got " + format_short(p.width) + " x " +
                      format_short(p.height));
  }
  if (f.narrowest_door > 0.0 && 2.0 * config.robot.radius >= f.narrowest_door)
    fail("robot.radius", "the " + name + " family's doors are " + format_short(f.narrowest_door) +
                             " m wide at the narrowest; a robot " + format_short(2.0 * config.robot.radius) +
                             " m across does not fit through");
}

}  // namespace

void validate_random_scene_params(const Config& config) {
  // Each knob's own range (the config table), then the checks between knobs and the robot.
  validate_config_section(config, "random_scene", "random scene");
  const RandomSceneConfig& p = config.random_scene;
  auto fail = [](const std::string& key, const std::string& what) {
    throw InputError("random scene: random_scene." + key + ": " + what);
  };
  using io::format_short;
  // The other families leave the furniture knobs at their defaults, which pass the checks below.
  if (p.family != RoomFamily::kFurnished) validate_family(config);
  if (p.clutter_max >= 0.0 && p.clutter_max < p.clutter)
    fail("clutter_max", "expected at least random_scene.clutter (" + format_short(p.clutter) +
                            ") or -1 (no range), got " + format_short(p.clutter_max));
  if (p.clutter > 0.0 && p.obstacles == 0) fail("obstacles", "clutter > 0 needs at least one box");
  if (p.narrow_gaps > p.obstacles)
    fail("narrow_gaps", "expected at most random_scene.obstacles (" + std::to_string(p.obstacles) +
                            "), got " + std::to_string(p.narrow_gaps));
  if (p.family == RoomFamily::kFurnished && p.narrow_gap <= 2.0 * config.robot.radius)
    fail("narrow_gap", "expected more than 2 x robot.radius (" +
                           format_short(2.0 * config.robot.radius) + " m), got " +
                           format_short(p.narrow_gap));
  // Home and the object need room; the families with their own size draw rooms of at least
  // own_size_min.
  const families::FamilySpec& f = families::family_spec(p.family);
  const double w = f.own_size ? f.own_size_min[0] : p.width, h = f.own_size ? f.own_size_min[1] : p.height;
  const double margin = config.robot.radius + config.task.jitter + p.clearance;
  const double span = std::hypot(w - 2.0 * margin, h - 2.0 * margin);
  if (w <= 2.0 * margin || h <= 2.0 * margin)
    fail("width", "the room leaves no place for home and the object");
  if (p.min_separation > 0.9 * span)
    fail("min_separation", "expected a distance in [0, " + format_short(0.9 * span) +
                               "] m in this room, got " + format_short(p.min_separation));
}

bool family_draws_own_size(RoomFamily family) { return families::family_spec(family).own_size; }

namespace families {

double path_margin(const Config& config) {
  const FamilySpec& f = family_spec(config.random_scene.family);
  const double clearance = config.random_scene.clearance;
  if (f.narrowest_door <= 0.0) return clearance;
  return std::min(clearance, 0.25 * (f.narrowest_door - 2.0 * config.robot.radius));
}

}  // namespace families

RandomSceneResult random_scene(const Config& config, uint64_t seed) {
  validate_random_scene_params(config);
  const RandomSceneConfig& p = config.random_scene;
  const families::FamilySpec& family = families::family_spec(p.family);
  const double path_margin = families::path_margin(config);
  Rng rng(seed ^ kRoomDrawStream);
  RandomSceneResult out;
  // The furnished family's target clutter, drawn first as it always was (the others draw their
  // own furniture: 0).
  if (p.family == RoomFamily::kFurnished)
    out.clutter = p.clutter_max > p.clutter ? rng.uniform(p.clutter, p.clutter_max) : p.clutter;
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    families::RoomDraw draw(config, rng, p.width, p.height);
    draw.clutter = out.clutter;
    if (family.draw(draw) && draw.finish(path_margin)) {
      out.scene = std::move(draw.scene);
      out.attempts = attempt;
      return out;
    }
  }
  throw InputError("random scene: seed " + std::to_string(seed) + ": no valid room in " +
                   std::to_string(kMaxAttempts) +
                   " draws; ask for less clutter, fewer boxes, smaller gaps or less separation");
}

}  // namespace aif
