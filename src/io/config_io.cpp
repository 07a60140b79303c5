// The config key registry and everything built on it: reading YAML files and --set overrides,
// validation and printing. Each Config field has exactly one registry entry (its dotted key, an
// accessor, its allowed range and a one-line doc); the defaults stay in the struct initialisers
// of config.hpp, so no number of the paper is repeated here.
#include "aif/config_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>
#include <type_traits>
#include <variant>

#include "aif/belief.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/voice_registry.hpp"
#include "io/yaml_read.hpp"

namespace aif {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Allowed interval of a number (an int entry uses it with integer bounds; a pair entry applies it
// to both elements).
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;  // true: lo itself is excluded
};
constexpr Range in(double lo, double hi) { return {lo, hi, false}; }    // [lo, hi]
constexpr Range above(double lo, double hi) { return {lo, hi, true}; }  // (lo, hi]

// Ranges shared by many entries.
constexpr Range kFraction = in(0.0, 1.0);    // probabilities, low-pass weights
constexpr Range kWeight = in(0.0, 100.0);    // voice weights, gains, penalties
constexpr Range kSteps = in(0.0, 10000.0);   // step counts where zero is a valid "skip"
constexpr Range kPhase = in(1.0, 10000.0);   // step counts of phases that must last a step
constexpr Range kCommand = in(-10.0, 10.0);  // commands (unitless, clipped by the plant anyway)
constexpr Range kRetention = in(0.0, 1.5);   // a_v, a_w: above 1 is unstable but still testable
constexpr Range kGain = in(0.0, 10.0);       // b_v, b_w
constexpr Range kDrag = in(0.0, 5.0);        // d_turn
constexpr Range kNone{};                     // bool and text entries

// A typed pointer to one field of a Config. Captureless lambdas (see AT) convert to exactly one
// of these, which selects the entry's type.
using Field = std::variant<double* (*)(Config&), int* (*)(Config&), bool* (*)(Config&),
                           std::string* (*)(Config&), std::array<double, 2>* (*)(Config&),
                           std::vector<std::string>* (*)(Config&)>;

// The accessor of the field at `path` inside a Config.
#define AT(path) +[](Config& c) { return &c.path; }

struct Entry {
  std::string_view key;  // dotted YAML path, e.g. "plant.a_v"
  Field field;
  Range range;           // numbers only
  std::string_view doc;  // units and paper section, printed as the YAML comment
  std::vector<std::string_view> choices = {};  // text entries only: the allowed values
};

// The five entries of one MotionParams block. The block is flattened into its parent section
// (plant.a_v, not plant.params.a_v); `what` prefixes each doc.
// clang-format off
#define MOTION_ENTRIES(prefix, block, what)                                                   \
  {prefix ".a_v", AT(block.a_v), kRetention, what "velocity retention per step (-), eq (2)"}, \
  {prefix ".b_v", AT(block.b_v), kGain, what "drive gain (m/s per unit command), eq (2)"},    \
  {prefix ".a_w", AT(block.a_w), kRetention,                                                  \
   what "angular-velocity retention per step (-), eq (3)"},                                   \
  {prefix ".b_w", AT(block.b_w), kGain, what "turn gain (rad/s per unit command), eq (3)"},   \
  {prefix ".d_turn", AT(block.d_turn), kDrag, what "turn-drag coefficient (-), eq (1)"}
// clang-format on

// Every config entry, in print order. Sections must stay contiguous (config_to_yaml relies on it).
const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      {"world.dt", AT(world.dt), above(0.0, 1.0), "control step (s), sec 2"},
      {"world.substeps", AT(world.substeps), in(1, 100),
       "Bullet physics substeps per control step (-), ours"},
      {"world.gravity", AT(world.gravity), in(0.0, 100.0), "gravity (m/s^2), ours"},

      {"robot.radius", AT(robot.radius), above(0.0, 2.0), "body radius (m), sec 2"},
      {"robot.height", AT(robot.height), above(0.0, 2.0),
       "body height (m), ours (visual/collision only)"},
      {"robot.sensor_height", AT(robot.sensor_height), in(0.0, 2.0),
       "height of the ray fan above the floor (m), ours"},

      MOTION_ENTRIES("plant", plant.params, "true plant: "),
      {"plant.drag_floor", AT(plant.drag_floor), kFraction,
       "lower bound of the turn drag (-), eq (1)"},
      {"plant.v_cmd_max", AT(plant.v_cmd_max), above(0.0, 10.0), "|v_cmd| clip (-), sec 3"},
      {"plant.omega_cmd_max", AT(plant.omega_cmd_max), above(0.0, 10.0),
       "|omega_cmd| clip (-), sec 3 (\"approximately\")"},
      {"plant.collision",
       AT(plant.collision),
       kNone,
       "sweep (convex sweep of the footprint) or ray (centre ray), sec 4.2",
       {"sweep", "ray"}},
      {"plant.blocked_v_factor", AT(plant.blocked_v_factor), in(-1.0, 1.0),
       "v <- factor * v on a blocked step (-), eq (9)"},
      {"plant.blocked_omega_factor", AT(plant.blocked_omega_factor), in(-1.0, 1.0),
       "omega <- factor * omega on a blocked step (-), eq (10)"},

      {"sensing.rays", AT(sensing.rays), in(1, 1024), "number of range rays (-), sec 5"},
      {"sensing.fov_deg", AT(sensing.fov_deg), above(0.0, 360.0),
       "field of view of the fan (deg), sec 5"},
      {"sensing.range", AT(sensing.range), above(0.0, 100.0), "ray length (m), sec 5"},
      {"sensing.touch_range", AT(sensing.touch_range), in(0.0, 100.0),
       "touch = min range < this (m), sec 5"},

      {"belief.velocity_keep", AT(belief.velocity_keep), kFraction,
       "low-pass weight of the previous velocity belief (-), sec 6.1"},

      {"map.cells", AT(map.cells), in(2, 4096), "grid cells per side (-), sec 6.2"},
      {"map.logodds_free", AT(map.logodds_free), in(-10.0, 0.0),
       "log-odds increment for traversed cells, eq (11)"},
      {"map.logodds_hit", AT(map.logodds_hit), in(0.0, 10.0),
       "log-odds increment for the hit cell, eq (12)"},
      {"map.logodds_min", AT(map.logodds_min), in(-100.0, 0.0), "lower log-odds clip, sec 6.2"},
      {"map.logodds_max", AT(map.logodds_max), in(0.0, 100.0), "upper log-odds clip, sec 6.2"},
      {"map.uncertainty_decrement", AT(map.uncertainty_decrement), kFraction,
       "uncertainty decrement per update of a cell (-), sec 6.3"},
      {"map.visit_decay", AT(map.visit_decay), kFraction,
       "visit decay lambda per step (-), sec 6.4"},
      {"map.visit_increment", AT(map.visit_increment), kWeight,
       "added to the current cell each step (-), sec 6.4 (ours)"},

      MOTION_ENTRIES("model.initial", model.initial, "learned model at start: "),
      {"model.eta", AT(model.eta), kFraction, "learning rate (-), sec 7.1"},
      {"model.increment_clip", AT(model.increment_clip), above(0.0, 100.0),
       "clip bound of each error x regressor term, eqs (20)-(23) (ours)"},
      {"model.d_turn_min_v_cmd", AT(model.d_turn_min_v_cmd), in(0.0, 10.0),
       "d_turn adapts only when |v_cmd| >= this (-), sec 7.1 (ours)"},
      {"model.d_turn_min_omega_cmd", AT(model.d_turn_min_omega_cmd), in(0.0, 10.0),
       "... and |omega_cmd| >= this (-), sec 7.1 (ours)"},
      MOTION_ENTRIES("model.min", model.min, "lower model bound: "),
      MOTION_ENTRIES("model.max", model.max, "upper model bound: "),
      {"model.adapt", AT(model.adapt), kNone, "online adaptation on/off (ablation), sec 7.1"},

      {"calibration.enabled", AT(calibration.enabled), kNone,
       "run the calibration routine before the task, sec 7.2"},
      {"calibration.passes", AT(calibration.passes), in(0, 100),
       "sweeps over all seed states x canonical actions (-), sec 7.2 (ours)"},
      {"calibration.rollout_steps", AT(calibration.rollout_steps), in(1, 1000),
       "steps per short rollout (-), sec 7.2 (ours)"},
      {"calibration.seed_v", AT(calibration.seed_v), in(0.0, 10.0),
       "forward speed of the moving seed states (m/s), sec 7.2 (ours)"},
      {"calibration.seed_omega", AT(calibration.seed_omega), in(0.0, 10.0),
       "turn rate of the turning seed states (rad/s), sec 7.2 (ours)"},

      {"planner.horizon", AT(planner.horizon), in(1, 100), "rollout horizon H (steps), sec 8"},
      {"planner.voices", AT(planner.voices), kNone,
       "the voices of J = sum_m w_m J_m, in summation order, sec 9"},

      {"voices.goal.enabled", AT(voices.goal.enabled), kNone,
       "goal voice on/off (ablation), sec 9.1"},
      {"voices.goal.weight", AT(voices.goal.weight), kWeight, "w_goal (-), sec 9"},
      {"voices.goal.progress_gain", AT(voices.goal.progress_gain), kWeight,
       "factor of progress (1/m), sec 9.1"},
      {"voices.goal.heading_gain", AT(voices.goal.heading_gain), kWeight,
       "factor of |final heading error| (1/rad), sec 9.1"},
      {"voices.safety.enabled", AT(voices.safety.enabled), kNone,
       "safety voice on/off (ablation), sec 9.2"},
      {"voices.safety.weight", AT(voices.safety.weight), kWeight, "w_safety (-), sec 9"},
      {"voices.safety.quadratic", AT(voices.safety.quadratic), kWeight,
       "factor of P^2 (-), sec 9.2"},
      {"voices.safety.linear", AT(voices.safety.linear), kWeight, "factor of P (-), sec 9.2"},
      {"voices.safety.window", AT(voices.safety.window), in(0, 50),
       "half-width of the local window (cells), sec 9.2 (ours)"},
      {"voices.safety.touch_penalty", AT(voices.safety.touch_penalty), kWeight,
       "added when touching and driving forward (-), sec 9.2 (ours)"},
      {"voices.safety.near_range", AT(voices.safety.near_range), in(0.0, 100.0),
       "\"very small\" minimum ray distance (m), sec 9.2 (ours)"},
      {"voices.safety.near_penalty", AT(voices.safety.near_penalty), kWeight,
       "added when min ray < near_range and driving forward (-), sec 9.2 (ours)"},
      {"voices.safety.blocked_penalty", AT(voices.safety.blocked_penalty), kWeight,
       "added when driving the same way as a step the plant just blocked (-), ours; 0 = paper"},
      {"voices.epistemic.enabled", AT(voices.epistemic.enabled), kNone,
       "epistemic voice on/off (ablation), sec 9.3"},
      {"voices.epistemic.weight", AT(voices.epistemic.weight), kWeight, "w_epistemic (-), sec 9"},
      {"voices.epistemic.gain", AT(voices.epistemic.gain), kWeight, "J = -gain * EV (-), sec 9.3"},
      {"voices.epistemic.window", AT(voices.epistemic.window), in(0, 50),
       "half-width of the local window (cells), sec 9.3 (ours)"},
      {"voices.epistemic.novelty_new", AT(voices.epistemic.novelty_new), kWeight,
       "nu_h for a cell new to the rollout (-), sec 9.3 (ours)"},
      {"voices.epistemic.novelty_repeat", AT(voices.epistemic.novelty_repeat), kWeight,
       "nu_h for a cell already visited in the rollout (-), sec 9.3 (ours)"},
      {"voices.efficiency.enabled", AT(voices.efficiency.enabled), kNone,
       "efficiency voice on/off (ablation), sec 9.4"},
      {"voices.efficiency.weight", AT(voices.efficiency.weight), kWeight,
       "w_efficiency (-), sec 9"},
      {"voices.efficiency.v_gain", AT(voices.efficiency.v_gain), kWeight,
       "factor of |v_cmd| (-), sec 9.4"},
      {"voices.efficiency.omega_gain", AT(voices.efficiency.omega_gain), kWeight,
       "factor of |omega_cmd| (-), sec 9.4"},
      {"voices.efficiency.reverse_penalty", AT(voices.efficiency.reverse_penalty), kWeight,
       "added when v_cmd < 0 (-), sec 9.4 (ours)"},
      {"voices.efficiency.pivot_penalty", AT(voices.efficiency.pivot_penalty), kWeight,
       "added for a hard pivot (-), sec 9.4 (ours)"},
      {"voices.efficiency.pivot_v_max", AT(voices.efficiency.pivot_v_max), in(0.0, 10.0),
       "a hard pivot has |v_cmd| below this (-), sec 9.4 (ours)"},
      {"voices.efficiency.pivot_omega_min", AT(voices.efficiency.pivot_omega_min), in(0.0, 10.0),
       "... and |omega_cmd| at least this (-), sec 9.4 (ours)"},
      {"voices.memory.enabled", AT(voices.memory.enabled), kNone,
       "memory voice on/off (ablation), sec 9.5"},
      {"voices.memory.weight", AT(voices.memory.weight), kWeight, "w_memory (-), sec 9"},
      {"voices.memory.gamma", AT(voices.memory.gamma), kWeight, "gamma (-), sec 9.5"},
      {"voices.memory.repeat_factor", AT(voices.memory.repeat_factor), kWeight,
       "penalty factor for a cell repeated within a rollout (-), sec 9.5 (ours)"},
      {"voices.clearance.enabled", AT(voices.clearance.enabled), kNone,
       "clearance voice on/off when listed in planner.voices, ours (docs/voices.md)"},
      {"voices.clearance.weight", AT(voices.clearance.weight), kWeight, "w_clearance (-), ours"},
      {"voices.clearance.radius", AT(voices.clearance.radius), above(0.0, 5.0),
       "distance to a believed obstacle below which J grows (m), ours"},
      {"voices.clearance.occupied", AT(voices.clearance.occupied), kFraction,
       "occupancy probability from which a cell is an obstacle (-), ours"},

      {"commitment.steps", AT(commitment.steps), kPhase,
       "steps a chosen primitive is kept, sec 10"},
      {"commitment.margin", AT(commitment.margin), kWeight,
       "a new best must beat the current by this (J units), sec 10 (ours)"},
      {"commitment.unsafe_safety", AT(commitment.unsafe_safety), kWeight,
       "current primitive is unsafe above this raw safety (-), sec 10 (ours)"},

      {"escape.progress_min", AT(escape.progress_min), in(0.0, 10.0),
       "Delta r below this counts as no progress (m), sec 11"},
      {"escape.progress_credit", AT(escape.progress_credit), kSteps,
       "counter decrement on a step with progress (-), sec 11 (ours)"},
      {"escape.touch_penalty", AT(escape.touch_penalty), kSteps,
       "counter increment added on a touch step (-), sec 11 (ours)"},
      {"escape.trigger_count", AT(escape.trigger_count), kPhase,
       "counter value that, with a near obstacle, triggers escape (-), sec 11 (ours)"},
      {"escape.trigger_min_ray", AT(escape.trigger_min_ray), in(0.0, 100.0),
       "min ray below this counts as \"small\" (m), sec 11 (ours)"},
      {"escape.blocked_is_contact", AT(escape.blocked_is_contact), kNone,
       "a blocked step counts as contact for the counter and the trigger, sec 11 (ours)"},
      {"escape.reverse_steps", AT(escape.reverse_steps), kSteps,
       "escape phase 1: reverse for this many steps, sec 11 (ours)"},
      {"escape.reverse_v", AT(escape.reverse_v), in(-10.0, 0.0),
       "v_cmd while reversing (-), sec 11 (ours)"},
      {"escape.pivot_steps", AT(escape.pivot_steps), kSteps,
       "escape phase 2: pivot toward the more open side (steps), sec 11 (ours)"},
      {"escape.pivot_omega", AT(escape.pivot_omega), in(0.0, 10.0),
       "|omega_cmd| while pivoting (-), sec 11 (ours)"},
      {"escape.advance_steps", AT(escape.advance_steps), kSteps,
       "escape phase 3: advance out of the trap (steps), sec 11 (ours)"},
      {"escape.advance_v", AT(escape.advance_v), in(0.0, 10.0),
       "v_cmd while advancing (-), sec 11 (ours)"},

      {"grasp.range", AT(grasp.range), above(0.0, 10.0), "pickup distance (m), sec 12"},
      {"grasp.bearing_deg", AT(grasp.bearing_deg), above(0.0, 180.0),
       "pickup bearing window +/- (deg), sec 12"},
      {"grasp.reach_steps", AT(grasp.reach_steps), kPhase,
       "shortest reach phase; the arm's full travel takes this long (steps), sec 12 (ours)"},
      {"grasp.reach_max_steps", AT(grasp.reach_max_steps), kPhase,
       "longest reach phase, while the robot centres the object (steps), sec 12 (ours)"},
      {"grasp.align_tolerance", AT(grasp.align_tolerance), in(0.0, 1.0),
       "the arm extends while the object is this close to its axis (m), sec 12 (ours)"},
      {"grasp.close_steps", AT(grasp.close_steps), kPhase,
       "close phase length (steps), sec 12 (ours)"},
      {"grasp.retract_steps", AT(grasp.retract_steps), kPhase,
       "retract phase length (steps), sec 12 (ours)"},
      {"grasp.arm_max_extension", AT(grasp.arm_max_extension), in(0.0, 2.0),
       "arm travel beyond the body front (m), sec 12 (ours)"},
      {"grasp.tip_offset", AT(grasp.tip_offset), in(0.0, 1.0),
       "held object sits this far ahead of the tip (m), sec 12"},
      {"grasp.finger_open_gap", AT(grasp.finger_open_gap), above(0.0, 2.0),
       "inner gap of the open fingers (m), sec 12 (ours)"},
      {"grasp.capture_depth", AT(grasp.capture_depth), in(0.0, 1.0),
       "object centre must be within this of the fingers' line (m), sec 12 (ours)"},
      {"grasp.retry_cooldown", AT(grasp.retry_cooldown), kSteps,
       "steps before a failed grasp may trigger again, sec 12 (ours)"},

      {"post_pickup.reverse_steps", AT(post_pickup.reverse_steps), kSteps,
       "reverse for this many steps, sec 12 (ours)"},
      {"post_pickup.reverse_v", AT(post_pickup.reverse_v), in(-10.0, 0.0),
       "v_cmd while reversing (-), sec 12 (ours)"},
      {"post_pickup.pivot_max_steps", AT(post_pickup.pivot_max_steps), kSteps,
       "then pivot toward home for at most this many steps, sec 12 (ours)"},
      {"post_pickup.pivot_omega", AT(post_pickup.pivot_omega), in(0.0, 10.0),
       "largest |omega_cmd| while pivoting (-), sec 12 (ours)"},
      {"post_pickup.pivot_aim_steps", AT(post_pickup.pivot_aim_steps), kPhase,
       "the turn toward home is spread over this many steps, sec 12 (ours)"},
      {"post_pickup.pivot_tolerance_deg", AT(post_pickup.pivot_tolerance_deg), above(0.0, 180.0),
       "... until home is within this bearing (deg), sec 12 (ours)"},
      {"post_pickup.settle_steps", AT(post_pickup.settle_steps), kSteps,
       "then settle forward for this many steps, sec 12 (ours)"},
      {"post_pickup.settle_v", AT(post_pickup.settle_v), in(0.0, 10.0),
       "v_cmd while settling (-), sec 12 (ours)"},

      {"controller.kind",
       AT(controller.kind),
       kNone,
       "decision rule when no routine acts: aif (the paper), reactive or random baselines",
       {"aif", "reactive", "random"}},
      {"controller.reactive_goal_weight", AT(controller.reactive_goal_weight), kWeight,
       "reactive baseline: weight of the goal direction (-), ours"},
      {"controller.reactive_clearance_weight", AT(controller.reactive_clearance_weight), kWeight,
       "reactive baseline: weight of a ray's free range (-), ours"},
      {"controller.reactive_min_clearance", AT(controller.reactive_min_clearance),
       in(0.0, 100.0), "reactive baseline: rays shorter than this are avoided (m), ours"},
      {"controller.reactive_turn_gain", AT(controller.reactive_turn_gain), in(0.0, 100.0),
       "reactive baseline: omega_cmd per rad of steering angle (1/rad), ours"},
      {"controller.reactive_max_v", AT(controller.reactive_max_v), in(0.0, 10.0),
       "reactive baseline: v_cmd with the way ahead clear (-), ours"},
      {"controller.reactive_stop_range", AT(controller.reactive_stop_range), in(0.0, 100.0),
       "reactive baseline: v_cmd is 0 when the way ahead is this short (m), ours"},
      {"controller.reactive_slow_range", AT(controller.reactive_slow_range), above(0.0, 100.0),
       "reactive baseline: distance over which v_cmd ramps up (m), ours"},

      {"faults.ray_noise_sigma", AT(faults.ray_noise_sigma), in(0.0, 10.0),
       "Gaussian noise on every range (m), fault injection (0 = off)"},
      {"faults.ray_dropout", AT(faults.ray_dropout), kFraction,
       "probability a ray returns max range (-), fault injection (0 = off)"},
      {"faults.actuator_noise_v", AT(faults.actuator_noise_v), in(0.0, 10.0),
       "Gaussian noise on v_cmd before the clip (-), fault injection (0 = off)"},
      {"faults.actuator_noise_omega", AT(faults.actuator_noise_omega), in(0.0, 10.0),
       "Gaussian noise on omega_cmd before the clip (-), fault injection (0 = off)"},
      {"faults.plant_change_step", AT(faults.plant_change_step), in(-1, 1000000),
       "step at which the plant changes, e.g. onto carpet (-1 = never)"},
      {"faults.plant_change_a_v", AT(faults.plant_change_a_v), in(0.0, 2.0),
       "factor on the plant's a_v at the change (-)"},
      {"faults.plant_change_b_v", AT(faults.plant_change_b_v), in(0.0, 2.0),
       "factor on the plant's b_v at the change (-)"},
      {"faults.object_move_step", AT(faults.object_move_step), in(-1, 1000000),
       "step at which the object (not yet picked up) is moved (-1 = never)"},
      {"faults.object_move_distance", AT(faults.object_move_distance), in(0.0, 100.0),
       "how far the object is moved, in a random free direction (m)"},
      {"faults.kidnap_step", AT(faults.kidnap_step), in(-1, 1000000),
       "step at which the robot is displaced (-1 = never)"},
      {"faults.kidnap_distance", AT(faults.kidnap_distance), in(0.0, 100.0),
       "how far the robot is displaced, in a random free direction (m)"},
      {"faults.slip_step", AT(faults.slip_step), in(-1, 1000000),
       "step from which a held object slips out of the gripper, once (-1 = never)"},

      {"task.goal_radius", AT(task.goal_radius), above(0.0, 10.0),
       "success radius around home (m), sec 2 / 13"},
      {"task.max_steps", AT(task.max_steps), in(1, 10000000), "step cap of an episode (-), ours"},
      {"task.jitter", AT(task.jitter), in(0.0, 1.0),
       "+/- per-seed jitter of home and object (m), ours"},
      {"task.place_at_home", AT(task.place_at_home), kNone,
       "after success lower the arm, open and let the object drop, ours"},
      {"task.place_steps", AT(task.place_steps), kSteps, "steps simulated while placing, ours"},

      {"object.size", AT(object.size), above(0.0, 1.0), "cube edge (m), ours"},
      {"object.mass", AT(object.mass), above(0.0, 100.0), "mass (kg), ours"},
      {"object.friction", AT(object.friction), in(0.0, 10.0),
       "Bullet friction coefficient (-), ours"},

      {"primitives.forward", AT(primitives.forward), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.slow_forward", AT(primitives.slow_forward), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.left_arc", AT(primitives.left_arc), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.right_arc", AT(primitives.right_arc), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.gentle_left", AT(primitives.gentle_left), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.gentle_right", AT(primitives.gentle_right), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.pivot_left", AT(primitives.pivot_left), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.pivot_right", AT(primitives.pivot_right), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
      {"primitives.reverse", AT(primitives.reverse), kCommand,
       "motor primitive [v_cmd, omega_cmd] (-), sec 8"},
  };
  return entries;
}

#undef MOTION_ENTRIES
#undef AT

const Entry* find_entry(std::string_view key) {
  for (const Entry& e : registry()) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

// A section is a proper prefix of some key: "plant", "voices", "voices.goal", "model.min".
bool is_section(std::string_view path) {
  for (const Entry& e : registry()) {
    if (e.key.size() > path.size() && e.key.substr(0, path.size()) == path &&
        e.key[path.size()] == '.') {
      return true;
    }
  }
  return false;
}

// The entry's field in a const Config. The accessors only form a pointer, and every caller of
// this function only reads through it, so dropping const here is safe.
template <class T>
const T* read_field(const Entry& e, const Config& config) {
  return std::get<T* (*)(Config&)>(e.field)(const_cast<Config&>(config));
}

// ---- ranges and messages ----

bool in_range(double x, const Range& r) { return (r.lo_open ? x > r.lo : x >= r.lo) && x <= r.hi; }

std::string range_text(const Range& r) {
  using io::format_short;
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string out = r.lo_open ? (r.hi == kInf ? "> " : "(") : (r.hi == kInf ? ">= " : "[");
  out += format_short(r.lo);
  if (r.hi == kInf) return out;
  out += ", ";
  out += format_short(r.hi);
  return out += "]";
}

// What an entry accepts, for "expected ..." (`finite` adds the word when a non-finite was given).
std::string expected_text(const Entry& e, bool finite = false) {
  const std::string number = finite ? "a finite number" : "a number";
  return std::visit(
      [&](auto accessor) -> std::string {
        using T = std::remove_pointer_t<std::invoke_result_t<decltype(accessor), Config&>>;
        if constexpr (std::is_same_v<T, double>) return number + " in " + range_text(e.range);
        if constexpr (std::is_same_v<T, int>) return "an integer in " + range_text(e.range);
        if constexpr (std::is_same_v<T, bool>) return "true or false";
        if constexpr (std::is_same_v<T, std::array<double, 2>>) {
          return "a list [v_cmd, omega_cmd] of two numbers in " + range_text(e.range);
        }
        if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          return "a list of names like [goal, safety]";
        }
        if constexpr (std::is_same_v<T, std::string>) {
          std::string out = "one of ";
          for (std::size_t i = 0; i < e.choices.size(); ++i) (out += i ? "|" : "") += e.choices[i];
          return out;
        }
      },
      e.field);
}

// `lead` is the text before the key: "<file>: " for a file, "--set " for an override, so
// messages read "config.yaml: plant.a_v: ..." and "--set plant.a_v: ...".
[[noreturn]] void fail(const std::string& lead, std::string_view key, const std::string& what) {
  throw InputError(lead + std::string(key) + ": " + what);
}

// ---- assignment from YAML ----

// Reads `node` into the entry's field of `config`, or throws naming the key after `lead`.
void assign(const Entry& e, const YAML::Node& node, Config& config, const std::string& lead) {
  const auto reject = [&](bool finite = false) {
    fail(lead, e.key, "expected " + expected_text(e, finite) + ", got " + io::describe(node));
  };
  std::visit(
      [&](auto accessor) {
        auto* field = accessor(config);
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, double>) {
          const auto x = io::read_number(node);
          if (!x) reject();
          if (!std::isfinite(*x)) reject(true);
          if (!in_range(*x, e.range)) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, int>) {
          const auto x = io::read_integer(node);
          if (!x || !in_range(static_cast<double>(*x), e.range)) reject();
          *field = static_cast<int>(*x);
        } else if constexpr (std::is_same_v<T, bool>) {
          const auto x = io::read_bool(node);
          if (!x) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, std::array<double, 2>>) {
          const auto x = io::read_pair(node);
          if (!x || !in_range((*x)[0], e.range) || !in_range((*x)[1], e.range)) reject();
          *field = *x;
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          auto x = io::read_names(node);
          if (!x) reject();
          *field = std::move(*x);
        } else {
          static_assert(std::is_same_v<T, std::string>);
          // Choices are plain words, so a quoted "ray" is accepted as well.
          bool ok = node.IsScalar();
          if (ok)
            ok = std::find(e.choices.begin(), e.choices.end(), node.Scalar()) != e.choices.end();
          if (!ok) reject();
          *field = node.Scalar();
        }
      },
      e.field);
}

// Walks one YAML map whose keys extend `prefix`, assigning entries and descending into sections.
void read_map(const YAML::Node& map, const std::string& prefix, Config& config,
              const std::string& lead, std::set<std::string>& seen) {
  for (const auto& item : map) {
    if (!item.first.IsScalar())
      fail(lead, prefix.empty() ? "(top level)" : prefix,
           "expected plain key names, got " + io::describe(item.first));
    const std::string path =
        prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
    // yaml-cpp keeps duplicate keys; the second one would silently win, so refuse it.
    if (!seen.insert(path).second) fail(lead, path, "given twice");
    if (const Entry* e = find_entry(path)) {
      assign(*e, item.second, config, lead);
    } else if (is_section(path)) {
      if (item.second.IsNull()) continue;  // "plant:" with nothing under it
      if (!item.second.IsMap()) {
        fail(lead, path,
             "expected a map of " + path + ".* entries, got " + io::describe(item.second));
      }
      read_map(item.second, path, config, lead, seen);
    } else {
      fail(lead, path, "unknown key (`aif config` lists them all)");
    }
  }
}

// ---- printing ----

std::string yaml_value(const Entry& e, const Config& config) {
  return std::visit(
      [&](auto accessor) -> std::string {
        using T = std::remove_pointer_t<std::invoke_result_t<decltype(accessor), Config&>>;
        const T& v = *read_field<T>(e, config);
        if constexpr (std::is_same_v<T, double>) return io::format_yaml_number(v);
        if constexpr (std::is_same_v<T, int>) return std::to_string(v);
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        if constexpr (std::is_same_v<T, std::array<double, 2>>) {
          return io::format_yaml_pair(v);
        }
        if constexpr (std::is_same_v<T, std::string>) return io::format_yaml_string(v);
        if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          return io::format_yaml_names(v);
        }
      },
      e.field);
}

std::vector<std::string_view> split_key(std::string_view key) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t") - first + 1));
}

}  // namespace

void load_config_file(const std::string& path, Config& config) {
  parse_config_yaml(read_file(path), path, config);
}

void parse_config_yaml(const std::string& text, const std::string& source, Config& config) {
  const YAML::Node root = io::parse_yaml(text, source);
  if (root.IsNull()) return;  // empty or comment-only file: nothing to override
  if (!root.IsMap())
    throw InputError(source + ": expected a map of config sections, got " + io::describe(root));
  // Assign into a copy so a bad file leaves `config` untouched.
  Config updated = config;
  std::set<std::string> seen;
  read_map(root, "", updated, source + ": ", seen);
  config = updated;
}

void apply_config_override(const std::string& assignment, Config& config) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw InputError("--set " + assignment + ": expected key=value");
  const std::string key = trim(std::string_view(assignment).substr(0, eq));
  const Entry* e = find_entry(key);
  if (e == nullptr) fail("--set ", key, "unknown key (`aif config` lists them all)");
  const YAML::Node node = io::parse_yaml(assignment.substr(eq + 1), "--set " + key);
  assign(*e, node, config, "--set ");
}

void validate_config(const Config& config, const std::string& source) {
  const std::string lead = source + ": ";
  // Every entry's own range again, for a Config built in code: print each value and read it back
  // through the checks a file goes through (printing is exact), so the messages match too.
  Config scratch;
  for (const Entry& e : registry()) {
    assign(e, io::parse_yaml(yaml_value(e, config), lead + std::string(e.key)), scratch, lead);
  }

  // Every listed voice exists, once (the planner refuses the list otherwise, too).
  if (const std::string why = builtin_voices().problem(config.planner.voices); !why.empty())
    fail(lead, "planner.voices", why);

  using io::format_short;
  // Checks between entries.
  if (!(config.map.logodds_min < config.map.logodds_max)) {
    fail(lead, "map.logodds_min",
         "expected less than map.logodds_max (" + format_short(config.map.logodds_max) + "), got " +
             format_short(config.map.logodds_min));
  }
  // The occupancy map sums log-odds exactly on a lattice of step 1/D (D <= 10000).
  try {
    (void)make_lattice(config.map);
  } catch (const InputError& e) {
    throw InputError(lead + e.what());
  }
  if (!(config.sensing.touch_range < config.sensing.range)) {
    fail(lead, "sensing.touch_range",
         "expected less than sensing.range (" + format_short(config.sensing.range) + "), got " +
             format_short(config.sensing.touch_range));
  }
  // The open fingers must fit around the cube, or no grasp can ever close on it.
  if (!(config.grasp.finger_open_gap > config.object.size)) {
    fail(lead, "grasp.finger_open_gap",
         "expected more than object.size (" + format_short(config.object.size) + "), got " +
             format_short(config.grasp.finger_open_gap));
  }
  if (!(config.grasp.reach_max_steps >= config.grasp.reach_steps)) {
    fail(lead, "grasp.reach_max_steps",
         "expected at least grasp.reach_steps (" + std::to_string(config.grasp.reach_steps) +
             "), got " + std::to_string(config.grasp.reach_max_steps));
  }
  // The learned model starts inside its own bounds, which are a non-empty interval.
  const char* names[] = {"a_v", "b_v", "a_w", "b_w", "d_turn"};
  const auto values = [](const MotionParams& p) {
    return std::array<double, 5>{p.a_v, p.b_v, p.a_w, p.b_w, p.d_turn};
  };
  const auto lo = values(config.model.min);
  const auto init = values(config.model.initial);
  const auto hi = values(config.model.max);
  for (std::size_t i = 0; i < 5; ++i) {
    const std::string n = names[i];
    if (!(lo[i] <= hi[i])) {
      fail(lead, "model.min." + n,
           "expected at most model.max." + n + " (" + format_short(hi[i]) + "), got " +
               format_short(lo[i]));
    }
    if (!(lo[i] <= init[i] && init[i] <= hi[i])) {
      fail(lead, "model.initial." + n,
           "expected a value in [model.min." + n + ", model.max." + n + "] = [" +
               format_short(lo[i]) + ", " + format_short(hi[i]) + "], got " +
               format_short(init[i]));
    }
  }
}

std::string config_to_yaml(const Config& config) {
  // Lay out every line first, then align the comments in one column.
  struct Line {
    std::string text;
    std::string_view comment;
  };
  std::vector<Line> lines;
  std::vector<std::string_view> previous;
  for (const Entry& e : registry()) {
    const auto parts = split_key(e.key);
    // Open every section that differs from the previous key's path.
    std::size_t common = 0;
    while (common + 1 < parts.size() && common + 1 < previous.size() &&
           parts[common] == previous[common])
      ++common;
    for (std::size_t depth = common; depth + 1 < parts.size(); ++depth) {
      if (depth == 0 && !lines.empty())
        lines.push_back({"", {}});  // blank line between top-level sections
      lines.push_back({std::string(2 * depth, ' ') + std::string(parts[depth]) + ":", {}});
    }
    lines.push_back({std::string(2 * (parts.size() - 1), ' ') + std::string(parts.back()) + ": " +
                         yaml_value(e, config),
                     e.doc});
    previous = parts;
  }
  // Comments align in one column after the longest line of at most this many characters; a
  // longer one (a list of voices) has its comment two spaces after it instead of pushing them all.
  constexpr std::size_t kAlignUpTo = 40;
  std::size_t column = 0;
  for (const Line& l : lines) {
    if (!l.comment.empty() && l.text.size() <= kAlignUpTo) column = std::max(column, l.text.size());
  }
  std::string out =
      "# aif effective configuration: every entry, with units and paper section.\n"
      "# Load with --config FILE; override one entry with --set key=value.\n\n";
  for (const Line& l : lines) {
    out += l.text;
    if (!l.comment.empty())
      out += std::string(std::max(column, l.text.size()) - l.text.size() + 2, ' ') + "# " +
             std::string(l.comment);
    out += '\n';
  }
  return out;
}

std::vector<std::string> config_keys() {
  std::vector<std::string> keys;
  for (const Entry& e : registry()) keys.emplace_back(e.key);
  return keys;
}

}  // namespace aif
