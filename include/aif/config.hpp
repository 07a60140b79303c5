// The run's constant model (MuJoCo's mjModel idea): every number of the paper lives here exactly
// once, as a commented default with its units and the paper section it comes from. Where the paper
// says "approximately" or gives no number, the value is ours and the comment says so ("ours").
// `aif config` prints this structure as YAML; a config file or `--set key=value` overrides it.
// The key of each field in YAML is its path below, e.g. `plant.a_v`, `voices.goal.weight`.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace aif {

// Five parameters of the first-order velocity model shared by the plant (sec 4.1) and the
// learned model (sec 7).
struct MotionParams {
  double a_v = 0.86;     // velocity retention per step (-), eq (2)
  double b_v = 1.10;     // drive gain (m/s per unit command), eq (2)
  double a_w = 0.82;     // angular-velocity retention per step (-), eq (3)
  double b_w = 1.45;     // turn gain (rad/s per unit command), eq (3)
  double d_turn = 0.16;  // turn-drag coefficient (-), eq (1)
};

struct WorldConfig {
  double dt = 1.0 / 30.0;  // control step (s), sec 2
  int substeps = 2;        // Bullet physics substeps per control step (-), ours
  double gravity = 9.81;   // gravity (m/s^2), ours
};

struct RobotConfig {
  double radius = 0.20;         // body radius (m), sec 2
  double height = 0.16;         // body height (m), ours (visual/collision only)
  double sensor_height = 0.10;  // height of the ray fan above the floor (m), ours
};

struct PlantConfig {
  MotionParams params;            // true plant parameters, sec 4.1
  double drag_floor = 0.2;        // lower bound of the turn drag, eq (1)
  double v_cmd_max = 1.0;         // |v_cmd| clip (-), sec 3
  double omega_cmd_max = 1.2;     // |omega_cmd| clip (-), sec 3 ("approximately")
  std::string collision = "sweep";  // "sweep": Bullet convex sweep of the footprint (default);
                                    // "ray": the paper's thin centre ray, sec 4.2
  double blocked_v_factor = -0.25;     // v <- factor * v on a blocked step, eq (9)
  double blocked_omega_factor = 0.75;  // omega <- factor * omega on a blocked step, eq (10)
};

struct SensingConfig {
  int rays = 17;              // number of range rays, sec 5
  double fov_deg = 90.0;      // field of view of the fan (deg), sec 5
  double range = 4.0;         // ray length (m), sec 5
  double touch_range = 0.24;  // touch = min range < this (m), sec 5
};

struct BeliefConfig {
  double velocity_keep = 0.70;  // low-pass weight of the previous velocity belief, sec 6.1
                                // (the new measurement gets 1 - keep = 0.30)
};

struct MapConfig {
  int cells = 72;                       // grid cells per side, sec 6.2
  double logodds_free = -0.05;          // increment for traversed cells, eq (11)
  double logodds_hit = 0.55;            // increment for the hit cell, eq (12)
  double logodds_min = -4.0;            // log-odds clip, sec 6.2
  double logodds_max = 4.0;             // log-odds clip, sec 6.2
  double uncertainty_decrement = 0.03;  // per update of a cell, sec 6.3
  double visit_decay = 0.995;           // lambda, sec 6.4
  double visit_increment = 1.0;         // added to the current cell each step, sec 6.4 (ours)
};

struct ModelConfig {
  MotionParams initial{0.82, 1.05, 0.76, 1.35, 0.18};  // learned model at start, sec 7
  double eta = 0.025;               // learning rate, sec 7.1
  double increment_clip = 0.5;      // clip bound of each error x regressor term, eqs (20)-(23) (ours)
  double d_turn_min_v_cmd = 0.2;    // d_turn adapts only when |v_cmd| >= this ... (ours)
  double d_turn_min_omega_cmd = 0.2;  // ... and |omega_cmd| >= this (ours), sec 7.1
  // Bounds that keep the model sane, sec 7.1 ("sensible bounds"; values ours).
  MotionParams min{0.50, 0.30, 0.50, 0.30, 0.00};
  MotionParams max{0.99, 2.50, 0.99, 3.00, 0.60};
  bool adapt = true;                // online adaptation on/off (ablation)
};

struct CalibrationConfig {
  bool enabled = true;         // run the calibration routine before the task, sec 7.2
  int passes = 3;              // sweeps over all seed states x canonical actions (ours)
  int rollout_steps = 6;       // steps per short rollout (ours)
  double seed_v = 2.0;         // forward speed of the moving seed states (m/s) (ours)
  double seed_omega = 2.0;     // turn rate of the turning seed states (rad/s) (ours)
};

struct PlannerConfig {
  int horizon = 5;  // rollout horizon H (steps), sec 8
  // The voices of J = sum_m w_m J_m by name, in the order of the sum, sec 9: the paper's five.
  // Each has its parameters under voices.<name>; docs/voices.md lists the others.
  std::vector<std::string> voices{"goal", "safety", "epistemic", "efficiency", "memory"};
};

struct GoalVoiceConfig {
  bool enabled = true;
  double weight = 2.2;         // w_goal, sec 9
  double progress_gain = 2.8;  // factor of progress, sec 9.1
  double heading_gain = 0.18;  // factor of |final heading error| (1/rad), sec 9.1
};

struct SafetyVoiceConfig {
  bool enabled = true;
  double weight = 1.7;           // w_safety, sec 9
  double quadratic = 5.0;        // 5 P^2, sec 9.2
  double linear = 1.5;           // 1.5 P, sec 9.2
  int window = 2;                // half-width of the local window (cells): (2w+1)^2 cells (ours)
  double touch_penalty = 2.0;    // added when touching and the candidate drives forward (ours)
  double near_range = 0.35;      // "very small" minimum ray distance (m) (ours)
  double near_penalty = 1.0;     // added when min ray < near_range and driving forward (ours)
  // The plant's refusal of the last step is a tactile cue the rays (which look forward only)
  // cannot give: a candidate driving the same way (forward or back) as that blocked step gets
  // this penalty. Ours; 0 reproduces the paper's two direct penalties only.
  double blocked_penalty = 3.0;
};

struct EpistemicVoiceConfig {
  bool enabled = true;
  double weight = 0.20;          // w_epistemic, sec 9
  double gain = 0.25;            // J = -gain * EV, sec 9.3
  int window = 1;                // half-width of the local window (cells) (ours)
  double novelty_new = 1.0;      // nu_h for a cell new to the rollout (ours)
  double novelty_repeat = 0.3;   // nu_h for a cell already visited in the rollout (ours)
};

struct EfficiencyVoiceConfig {
  bool enabled = true;
  double weight = 0.30;            // w_efficiency, sec 9
  double v_gain = 0.12;            // 0.12 |v_cmd|, sec 9.4
  double omega_gain = 0.10;        // 0.10 |omega_cmd|, sec 9.4
  double reverse_penalty = 0.25;   // added when v_cmd < 0 (ours)
  double pivot_penalty = 0.15;     // added for a hard pivot (ours) ...
  double pivot_v_max = 0.1;        // ... |v_cmd| below this ...
  double pivot_omega_min = 0.9;    // ... and |omega_cmd| at least this (ours)
};

struct MemoryVoiceConfig {
  bool enabled = true;
  double weight = 0.55;          // w_memory, sec 9
  double gamma = 0.45;           // gamma, sec 9.5
  double repeat_factor = 0.3;    // penalty factor for a cell repeated within a rollout (ours)
};

// Not one of the paper's voices: the worked example of docs/voices.md (list it in
// planner.voices to use it).
struct ClearanceVoiceConfig {
  bool enabled = true;
  double weight = 1.0;     // w_clearance (ours)
  double radius = 0.6;     // distance to a believed obstacle below which J grows (m) (ours)
  double occupied = 0.65;  // a cell counts as an obstacle at this occupancy probability (ours)
};

struct VoicesConfig {
  GoalVoiceConfig goal;
  SafetyVoiceConfig safety;
  EpistemicVoiceConfig epistemic;
  EfficiencyVoiceConfig efficiency;
  MemoryVoiceConfig memory;
  ClearanceVoiceConfig clearance;  // example, off by default (not in planner.voices)
};

struct CommitmentConfig {
  int steps = 4;               // steps a chosen primitive is kept, sec 10
  double margin = 0.15;        // a new best must beat the current by this (J units) (ours)
  double unsafe_safety = 2.5;  // current primitive is unsafe when its raw safety exceeds this (ours)
};

struct EscapeConfig {
  double progress_min = 0.03;  // Delta r below this counts as no progress (m), sec 11
  int progress_credit = 1;     // counter decrement on a step with progress (ours)
  int touch_penalty = 2;       // counter increment added on a touch step (ours)
  int trigger_count = 60;      // counter value that, with a near obstacle, triggers escape (ours)
  double trigger_min_ray = 0.5;  // min ray below this counts as "small" (m) (ours)
  // A blocked step is contact too (a bumper): it adds touch_penalty to the counter and stands in
  // for a small min ray in the trigger, so traps behind the robot are noticed (ours).
  bool blocked_is_contact = true;
  int reverse_steps = 8;       // escape: reverse ... (ours)
  double reverse_v = -0.6;
  int pivot_steps = 8;         // ... pivot toward the more open side ...
  double pivot_omega = 0.95;
  int advance_steps = 8;       // ... advance out of the trap (ours)
  double advance_v = 0.6;
};

struct GraspConfig {
  double range = 0.42;           // pickup distance (m), sec 12
  double bearing_deg = 40.0;     // pickup bearing window +/- (deg), sec 12
  int reach_steps = 6;           // shortest reach phase; the arm's full travel takes this long (steps) (ours)
  int reach_max_steps = 15;      // longest reach phase, while the robot centres the object (steps) (ours)
  double align_tolerance = 0.03; // the arm extends while the object is this close to its axis (m) (ours)
  int close_steps = 4;           // close phase length (steps) (ours)
  int retract_steps = 6;         // retract phase length (steps) (ours)
  double arm_max_extension = 0.30;  // arm travel beyond the body front (m) (ours)
  double tip_offset = 0.03;      // held object sits this far ahead of the tip (m), sec 12
  double finger_open_gap = 0.20; // inner gap of the open fingers (m) (ours)
  double capture_depth = 0.07;   // object centre must be within this of the fingers' line (m) (ours)
  int retry_cooldown = 20;       // steps before a failed grasp may trigger again (ours)
};

struct PostPickupConfig {
  int reverse_steps = 6;          // reverse ... (ours)
  double reverse_v = -0.6;
  int pivot_max_steps = 25;       // ... pivot toward home (at most) ...
  double pivot_omega = 0.95;       // largest |omega_cmd| while pivoting
  int pivot_aim_steps = 3;        // the turn toward home is spread over this many steps
  double pivot_tolerance_deg = 20.0;  // ... until home is within this bearing ...
  int settle_steps = 5;           // ... settle forward (ours), sec 12
  double settle_v = 0.5;
};

// Which decision rule acts when no scripted routine does (sec 14, step 6). The baselines share
// the world, sensing, belief, grasp and escape machinery; only this rule differs.
struct ControllerConfig {
  std::string kind = "aif";  // "aif": the paper's planner with its five voices;
                             // "reactive": goal attraction + ray repulsion, no map, no model;
                             // "random": a random primitive, held for commitment.steps
  // Reactive baseline (ours): steer toward the ray that best trades goal direction for room.
  double reactive_goal_weight = 1.0;       // weight of cos(ray angle - goal bearing)
  double reactive_clearance_weight = 0.8;  // weight of the ray's free range / sensing.range
  double reactive_min_clearance = 0.45;    // rays shorter than this (m) are not steered along
  double reactive_turn_gain = 1.5;         // omega_cmd per rad of steering angle
  double reactive_max_v = 0.6;             // v_cmd with the way ahead clear
  double reactive_stop_range = 0.3;        // v_cmd falls to 0 as the way ahead shrinks to this (m)
  double reactive_slow_range = 2.0;        // ... from full speed at stop + slow range (m)
};

// Faults injected into the world to test robustness (issue "trust it"); all off by default.
// A step of -1 disables a one-off fault. Random draws come from the episode's own fault stream.
struct FaultsConfig {
  double ray_noise_sigma = 0.0;     // Gaussian noise added to every range (m)
  double ray_dropout = 0.0;         // probability that a ray returns max range (-)
  double actuator_noise_v = 0.0;    // Gaussian noise added to v_cmd before the clip (-)
  double actuator_noise_omega = 0.0;  // ... and to omega_cmd (-)
  int plant_change_step = -1;       // at this step the plant changes (e.g. carpet): ...
  double plant_change_a_v = 1.0;    // ... a_v is multiplied by this (-)
  double plant_change_b_v = 1.0;    // ... b_v is multiplied by this (-)
  int object_move_step = -1;        // at this step (before pickup) the object is moved ...
  double object_move_distance = 1.0;  // ... this far, in a random free direction (m)
  int kidnap_step = -1;             // at this step the robot is displaced ...
  double kidnap_distance = 1.0;     // ... this far, in a random free direction (m)
  int slip_step = -1;               // a held object slips out of the gripper at this step, or
                                    // at the first later step at which it is held
};

struct TaskConfig {
  double goal_radius = 0.40;   // success radius around home (m), sec 2 / 13
  int max_steps = 3000;        // step cap of an episode (ours)
  double jitter = 0.2;         // +/- per-seed jitter of home and object (m) (ours)
  bool place_at_home = false;  // after success lower the arm, open and let the object drop
  int place_steps = 20;        // steps simulated while placing (ours)
};

struct ObjectConfig {
  double size = 0.08;       // cube edge (m) (ours)
  double mass = 0.15;       // (kg) (ours)
  double friction = 0.8;    // Bullet friction coefficient (-) (ours)
};

// Motor primitives [v_cmd, omega_cmd], sec 8.
struct PrimitivesConfig {
  std::array<double, 2> forward{1.00, 0.00};
  std::array<double, 2> slow_forward{0.60, 0.00};
  std::array<double, 2> left_arc{0.90, 0.45};
  std::array<double, 2> right_arc{0.90, -0.45};
  std::array<double, 2> gentle_left{0.55, 0.75};
  std::array<double, 2> gentle_right{0.55, -0.75};
  std::array<double, 2> pivot_left{0.00, 0.95};
  std::array<double, 2> pivot_right{0.00, -0.95};
  std::array<double, 2> reverse{-0.60, 0.00};
};

struct Config {
  WorldConfig world;
  RobotConfig robot;
  PlantConfig plant;
  SensingConfig sensing;
  BeliefConfig belief;
  MapConfig map;
  ModelConfig model;
  CalibrationConfig calibration;
  PlannerConfig planner;
  VoicesConfig voices;
  CommitmentConfig commitment;
  EscapeConfig escape;
  GraspConfig grasp;
  PostPickupConfig post_pickup;
  ControllerConfig controller;
  FaultsConfig faults;
  TaskConfig task;
  ObjectConfig object;
  PrimitivesConfig primitives;
};

}  // namespace aif
