# aif effective configuration: every entry, with units and paper section.
# Load with --config FILE; override one entry with --set key=value.

world:
  dt: 0.03333333333333333         # control step (s), sec 2
  substeps: 2                     # Bullet physics substeps per control step (-), ours
  gravity: 9.81                   # gravity (m/s^2), ours

robot:
  radius: 0.2                     # body radius (m), sec 2
  height: 0.16                    # body height (m), ours (visual/collision only)
  sensor_height: 0.1              # height of the ray fan above the floor (m), ours

plant:
  a_v: 0.86                       # true plant: velocity retention per step (-), eq (2)
  b_v: 1.1                        # true plant: drive gain (m/s per unit command), eq (2)
  a_w: 0.82                       # true plant: angular-velocity retention per step (-), eq (3)
  b_w: 1.45                       # true plant: turn gain (rad/s per unit command), eq (3)
  d_turn: 0.16                    # true plant: turn-drag coefficient (-), eq (1)
  drag_floor: 0.2                 # lower bound of the turn drag (-), eq (1)
  v_cmd_max: 1.0                  # |v_cmd| clip (-), sec 3
  omega_cmd_max: 1.2              # |omega_cmd| clip (-), sec 3 ("approximately")
  collision: sweep                # sweep (Bullet convex sweep of the footprint) or ray (the paper's centre ray), sec 4.2
  blocked_v_factor: -0.25         # v <- factor * v on a blocked step (-), eq (9)
  blocked_omega_factor: 0.75      # omega <- factor * omega on a blocked step (-), eq (10)

sensing:
  rays: 17                        # number of range rays (-), sec 5
  fov_deg: 90.0                   # field of view of the fan (deg), sec 5
  range: 4.0                      # ray length (m), sec 5
  touch_range: 0.24               # touch = min range < this (m), sec 5

belief:
  velocity_keep: 0.7              # low-pass weight of the previous velocity belief (-), sec 6.1

map:
  cells: 72                       # grid cells per side (-), sec 6.2
  logodds_free: -0.05             # log-odds increment for traversed cells, eq (11)
  logodds_hit: 0.55               # log-odds increment for the hit cell, eq (12)
  logodds_min: -4.0               # lower log-odds clip, sec 6.2
  logodds_max: 4.0                # upper log-odds clip, sec 6.2
  uncertainty_decrement: 0.03     # uncertainty decrement per update of a cell (-), sec 6.3
  visit_decay: 0.995              # visit decay lambda per step (-), sec 6.4
  visit_increment: 1.0            # added to the current cell each step (-), sec 6.4 (ours)

model:
  initial:
    a_v: 0.82                     # learned model at start: velocity retention per step (-), eq (2)
    b_v: 1.05                     # learned model at start: drive gain (m/s per unit command), eq (2)
    a_w: 0.76                     # learned model at start: angular-velocity retention per step (-), eq (3)
    b_w: 1.35                     # learned model at start: turn gain (rad/s per unit command), eq (3)
    d_turn: 0.18                  # learned model at start: turn-drag coefficient (-), eq (1)
  eta: 0.025                      # learning rate (-), sec 7.1
  increment_clip: 0.5             # clip bound of each error x regressor term, eqs (20)-(23) (ours)
  d_turn_min_v_cmd: 0.2           # d_turn adapts only when |v_cmd| >= this (-), sec 7.1 (ours)
  d_turn_min_omega_cmd: 0.2       # ... and |omega_cmd| >= this (-), sec 7.1 (ours)
  min:
    a_v: 0.5                      # lower model bound: velocity retention per step (-), eq (2)
    b_v: 0.3                      # lower model bound: drive gain (m/s per unit command), eq (2)
    a_w: 0.5                      # lower model bound: angular-velocity retention per step (-), eq (3)
    b_w: 0.3                      # lower model bound: turn gain (rad/s per unit command), eq (3)
    d_turn: 0.0                   # lower model bound: turn-drag coefficient (-), eq (1)
  max:
    a_v: 0.99                     # upper model bound: velocity retention per step (-), eq (2)
    b_v: 2.5                      # upper model bound: drive gain (m/s per unit command), eq (2)
    a_w: 0.99                     # upper model bound: angular-velocity retention per step (-), eq (3)
    b_w: 3.0                      # upper model bound: turn gain (rad/s per unit command), eq (3)
    d_turn: 0.6                   # upper model bound: turn-drag coefficient (-), eq (1)
  adapt: true                     # online adaptation on/off (ablation), sec 7.1

calibration:
  enabled: true                   # run the calibration routine before the task, sec 7.2
  passes: 3                       # sweeps over all seed states x canonical actions (-), sec 7.2 (ours)
  rollout_steps: 6                # steps per short rollout (-), sec 7.2 (ours)
  seed_v: 2.0                     # forward speed of the moving seed states (m/s), sec 7.2 (ours)
  seed_omega: 2.0                 # turn rate of the turning seed states (rad/s), sec 7.2 (ours)

planner:
  horizon: 5                      # rollout horizon H (steps), sec 8
  voices: [goal, safety, epistemic, efficiency, memory]  # the voices the planner sums, by name, sec 9

voices:
  goal:
    enabled: true                 # goal voice on/off (ablation), sec 9.1
    weight: 2.2                   # w_goal (-), sec 9
    progress_gain: 2.8            # factor of progress (1/m), sec 9.1
    heading_gain: 0.18            # factor of |final heading error| (1/rad), sec 9.1
  safety:
    enabled: true                 # safety voice on/off (ablation), sec 9.2
    weight: 1.7                   # w_safety (-), sec 9
    quadratic: 5.0                # factor of P^2 (-), sec 9.2
    linear: 1.5                   # factor of P (-), sec 9.2
    window: 2                     # half-width w of the local window of (2w+1)^2 cells (cells), sec 9.2 (ours)
    touch_penalty: 2.0            # added when touching and driving forward (-), sec 9.2 (ours)
    near_range: 0.35              # "very small" minimum ray distance (m), sec 9.2 (ours)
    near_penalty: 1.0             # added when min ray < near_range and driving forward (-), sec 9.2 (ours)
    blocked_penalty: 3.0          # added when driving the same way as a step the plant just blocked (-), ours; 0 = paper
  epistemic:
    enabled: true                 # epistemic voice on/off (ablation), sec 9.3
    weight: 0.2                   # w_epistemic (-), sec 9
    gain: 0.25                    # J = -gain * EV (-), sec 9.3
    window: 1                     # half-width of the local window (cells), sec 9.3 (ours)
    novelty_new: 1.0              # nu_h for a cell new to the rollout (-), sec 9.3 (ours)
    novelty_repeat: 0.3           # nu_h for a cell already visited in the rollout (-), sec 9.3 (ours)
  efficiency:
    enabled: true                 # efficiency voice on/off (ablation), sec 9.4
    weight: 0.3                   # w_efficiency (-), sec 9
    v_gain: 0.12                  # factor of |v_cmd| (-), sec 9.4
    omega_gain: 0.1               # factor of |omega_cmd| (-), sec 9.4
    reverse_penalty: 0.25         # added when v_cmd < 0 (-), sec 9.4 (ours)
    pivot_penalty: 0.15           # added for a hard pivot (-), sec 9.4 (ours)
    pivot_v_max: 0.1              # a hard pivot has |v_cmd| below this (-), sec 9.4 (ours)
    pivot_omega_min: 0.9          # ... and |omega_cmd| at least this (-), sec 9.4 (ours)
  memory:
    enabled: true                 # memory voice on/off (ablation), sec 9.5
    weight: 0.55                  # w_memory (-), sec 9
    gamma: 0.45                   # gamma (-), sec 9.5
    repeat_factor: 0.3            # penalty factor for a cell repeated within a rollout (-), sec 9.5 (ours)

commitment:
  steps: 4                        # steps a chosen primitive is kept, sec 10
  margin: 0.15                    # a new best must beat the current by this (J units), sec 10 (ours)
  unsafe_safety: 2.5              # current primitive is unsafe above this raw safety (-), sec 10 (ours)

escape:
  progress_min: 0.03              # Delta r below this counts as no progress (m), sec 11
  progress_credit: 1              # counter decrement on a step with progress (-), sec 11 (ours)
  touch_penalty: 2                # counter increment added on a touch step (-), sec 11 (ours)
  trigger_count: 60               # counter value that, with a near obstacle, triggers escape (-), sec 11 (ours)
  trigger_min_ray: 0.5            # min ray below this counts as "small" (m), sec 11 (ours)
  blocked_is_contact: true        # a blocked step counts as contact for the counter and the trigger, sec 11 (ours)
  reverse_steps: 8                # escape phase 1: reverse for this many steps, sec 11 (ours)
  reverse_v: -0.6                 # v_cmd while reversing (-), sec 11 (ours)
  pivot_steps: 8                  # escape phase 2: pivot toward the more open side (steps), sec 11 (ours)
  pivot_omega: 0.95               # |omega_cmd| while pivoting (-), sec 11 (ours)
  advance_steps: 8                # escape phase 3: advance out of the trap (steps), sec 11 (ours)
  advance_v: 0.6                  # v_cmd while advancing (-), sec 11 (ours)

grasp:
  range: 0.42                     # pickup distance (m), sec 12
  bearing_deg: 40.0               # pickup bearing window +/- (deg), sec 12
  reach_steps: 6                  # shortest reach phase; the arm's full travel takes this long (steps), sec 12 (ours)
  reach_max_steps: 15             # longest reach phase, while the robot centres the object (steps), sec 12 (ours)
  align_tolerance: 0.03           # the arm extends while the object is this close to its axis (m), sec 12 (ours)
  close_steps: 4                  # close phase length (steps), sec 12 (ours)
  retract_steps: 6                # retract phase length (steps), sec 12 (ours)
  arm_max_extension: 0.3          # arm travel beyond the body front (m), sec 12 (ours)
  tip_offset: 0.03                # held object sits this far ahead of the tip (m), sec 12
  finger_open_gap: 0.2            # inner gap of the open fingers (m), sec 12 (ours)
  capture_depth: 0.07             # object centre must be within this of the fingers' line (m), sec 12 (ours)
  retry_cooldown: 20              # steps before a failed grasp may trigger again, sec 12 (ours)

post_pickup:
  reverse_steps: 6                # reverse for this many steps, sec 12 (ours)
  reverse_v: -0.6                 # v_cmd while reversing (-), sec 12 (ours)
  pivot_max_steps: 25             # then pivot toward home for at most this many steps, sec 12 (ours)
  pivot_omega: 0.95               # largest |omega_cmd| while pivoting (-), sec 12 (ours)
  pivot_aim_steps: 3              # the turn toward home is spread over this many steps, sec 12 (ours)
  pivot_tolerance_deg: 20.0       # ... until home is within this bearing (deg), sec 12 (ours)
  settle_steps: 5                 # then settle forward for this many steps, sec 12 (ours)
  settle_v: 0.5                   # v_cmd while settling (-), sec 12 (ours)

controller:
  kind: aif                       # decision rule when no routine acts: aif (the paper), reactive or random baselines
  reactive_goal_weight: 1.0       # reactive baseline: weight of cos(ray angle - goal bearing) (-), ours
  reactive_clearance_weight: 0.8  # reactive baseline: weight of a ray's free range / sensing.range (-), ours
  reactive_min_clearance: 0.45    # reactive baseline: rays shorter than this are not steered along (m), ours
  reactive_turn_gain: 1.5         # reactive baseline: omega_cmd per rad of steering angle (1/rad), ours
  reactive_max_v: 0.6             # reactive baseline: v_cmd with the way ahead clear (-), ours
  reactive_stop_range: 0.3        # reactive baseline: v_cmd is 0 when the way ahead is this short (m), ours
  reactive_slow_range: 2.0        # reactive baseline: v_cmd ramps up to full speed over this distance beyond the stop range (m), ours

faults:
  ray_noise_sigma: 0.0            # Gaussian noise on every range (m), fault injection (0 = off)
  ray_dropout: 0.0                # probability a ray returns max range (-), fault injection (0 = off)
  actuator_noise_v: 0.0           # Gaussian noise on v_cmd before the clip (-), fault injection (0 = off)
  actuator_noise_omega: 0.0       # Gaussian noise on omega_cmd before the clip (-), fault injection (0 = off)
  plant_change_step: -1           # step at which the plant changes, e.g. onto carpet (-1 = never)
  plant_change_a_v: 1.0           # factor on the plant's a_v at the change (-)
  plant_change_b_v: 1.0           # factor on the plant's b_v at the change (-)
  object_move_step: -1            # step at which the object (not yet picked up) is moved (-1 = never)
  object_move_distance: 1.0       # how far the object is moved, in a random free direction (m)
  kidnap_step: -1                 # step at which the robot is displaced (-1 = never)
  kidnap_distance: 1.0            # how far the robot is displaced, in a random free direction (m)
  slip_step: -1                   # step from which a held object slips out of the gripper, once (-1 = never)

task:
  goal_radius: 0.4                # success radius around home (m), sec 2 / 13
  max_steps: 3000                 # step cap of an episode (-), ours
  jitter: 0.2                     # +/- per-seed jitter of home and object (m), ours
  place_at_home: false            # after success lower the arm, open and let the object drop, ours
  place_steps: 20                 # steps simulated while placing, ours

object:
  size: 0.08                      # cube edge (m), ours
  mass: 0.15                      # mass (kg), ours
  friction: 0.8                   # Bullet friction coefficient (-), ours

primitives:
  forward: [1.0, 0.0]             # motor primitive [v_cmd, omega_cmd] (-), sec 8
  slow_forward: [0.6, 0.0]        # motor primitive [v_cmd, omega_cmd] (-), sec 8
  left_arc: [0.9, 0.45]           # motor primitive [v_cmd, omega_cmd] (-), sec 8
  right_arc: [0.9, -0.45]         # motor primitive [v_cmd, omega_cmd] (-), sec 8
  gentle_left: [0.55, 0.75]       # motor primitive [v_cmd, omega_cmd] (-), sec 8
  gentle_right: [0.55, -0.75]     # motor primitive [v_cmd, omega_cmd] (-), sec 8
  pivot_left: [0.0, 0.95]         # motor primitive [v_cmd, omega_cmd] (-), sec 8
  pivot_right: [0.0, -0.95]       # motor primitive [v_cmd, omega_cmd] (-), sec 8
  reverse: [-0.6, 0.0]            # motor primitive [v_cmd, omega_cmd] (-), sec 8

random_scene:
  width: 6.0                      # room extent along x (m), ours
  height: 6.0                     # room extent along y (m), ours
  obstacles: 6                    # furniture boxes (-), ours
  clutter: 0.12                   # floor fraction the furniture covers (-), ours; the default room has 0.10
  clutter_max: -1.0               # above clutter: the clutter is drawn per room in [clutter, clutter_max] (-1 = fixed), ours
  min_gap: 0.8                    # narrowest opening between two boxes or a box and a wall, unless flush (m), ours
  narrow_gaps: 0                  # boxes placed on purpose with a narrow opening to a neighbour (-), ours
  narrow_gap: 0.55                # width of those openings, more than 2 x robot.radius (m), ours
  dead_ends: 0                    # U-shaped traps across the way home -> object (-), ours
  flush_fraction: 0.35            # share of boxes pushed flush against a wall (-), ours
  min_separation: 3.0             # home-object distance at least (m), ours
  clearance: 0.1                  # free margin around home and object beyond the robot and the jitter, also for the oracle's path (m), ours
