#include "aif/episode.hpp"

#include <algorithm>
#include <cmath>

#include "aif/controllers/reactive.hpp"
#include "aif/error.hpp"
#include "aif/model.hpp"
#include "aif/rng.hpp"

namespace aif {

namespace {

bool position_clear(const Scene& scene, Vec2 p, double clearance) {
  if (p.x < clearance || p.y < clearance || p.x > scene.width - clearance ||
      p.y > scene.height - clearance)
    return false;
  for (const Obstacle& o : scene.obstacles)
    if (obstacle_contains(o, {p.x, p.y}, clearance)) return false;
  return true;
}

GridGeometry grid_for(const Config& cfg, const Scene& scene) {
  return GridGeometry{cfg.map.cells, cfg.map.cells, scene.width, scene.height};
}

}  // namespace

EpisodeStart draw_episode_start(const Config& cfg, const Scene& scene, uint64_t seed) {
  Rng rng(seed);
  EpisodeStart s;
  s.heading = rng.uniform(-kPi, kPi);
  const double j = cfg.task.jitter;
  auto jittered = [&](std::array<double, 2> nominal, double clearance) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Vec2 p{nominal[0] + rng.uniform(-j, j), nominal[1] + rng.uniform(-j, j)};
      if (position_clear(scene, p, clearance)) return p;
    }
    return Vec2{nominal[0], nominal[1]};  // validated by validate_scene
  };
  s.home = jittered(scene.home, cfg.robot.radius);
  s.object = jittered(scene.object, 0.5 * cfg.object.size);
  return s;
}

Episode::Episode(const Config& config, const Scene& scene, uint64_t seed)
    : config_(config),
      scene_(scene),
      seed_(seed),
      start_(draw_episode_start(config, scene, seed)),
      world_(scene_, config_, start_.object),
      belief_(make_belief(grid_for(config, scene), config.map)),
      ray_fan_(make_ray_fan(config.sensing)),
      model_(config.model.initial),
      planner_(config_, make_primitives(config.primitives)),
      controller_(config.controller.kind == aif::ControllerKind::kReactive ? ControllerKind::kReactive
                  : config.controller.kind == aif::ControllerKind::kRandom ? ControllerKind::kRandom
                                                                           : ControllerKind::kActiveInference),
      decision_rng_(seed ^ 0x6A09E667F3BCC909ull),
      fault_rng_(seed ^ 0xBB67AE8584CAA73Bull),
      plant_params_(config.plant.params),
      grasp_(make_grasp_routine(config.grasp)),
      true_map_(true_occupancy(scene, belief_.grid)) {
  plant_ = PlanarState{start_.home.x, start_.home.y, start_.heading, 0.0, 0.0};
  observation_.ranges.assign(ray_fan_.angles.size(), config.sensing.range);
  for (size_t m = 0; m < planner_.voices().size(); ++m)
    if (planner_.voices()[m]->name() == "safety") safety_index_ = static_cast<int>(m);
  world_.set_robot(plant_.pose(), grasp_.arm_extension, grasp_.finger_gap);

  summary_.reason = "running";
  summary_.seed = seed;
  summary_.home = start_.home;
  summary_.object_start = start_.object;
  summary_.start_heading = start_.heading;
  summary_.plant = config.plant.params;
  summary_.plant_final = config.plant.params;
  summary_.model_initial = model_;
  summary_.model_calibrated = model_;
}

Vec2 Episode::goal() const {
  if (has_object_) return start_.home;  // sec 13
  const ObjectPose o = world_.object_pose();
  return {o.x, o.y};
}

void Episode::calibrate() {
  if (summary_.calibrated || step_ > 0) return;
  const CalibrationConfig& c = config_.calibration;
  const PlantConfig& plant = config_.plant;
  const double dt = config_.world.dt;
  const PlanarState seeds[] = {{plant_.x, plant_.y, plant_.theta, 0.0, 0.0},
                               {plant_.x, plant_.y, plant_.theta, c.seed_v, 0.0},
                               {plant_.x, plant_.y, plant_.theta, 0.0, c.seed_omega},
                               {plant_.x, plant_.y, plant_.theta, c.seed_v, -c.seed_omega}};
  for (int pass = 0; pass < c.passes; ++pass)
    for (const PlanarState& seed : seeds)
      for (const Primitive& action : planner_.primitives()) {
        PlanarState s = seed;
        for (int k = 0; k < c.rollout_steps; ++k) {
          const PlanarState next = motion_step(plant.params, s, action.command, dt, plant.drag_floor);
          // Transitions that hit the room are not clean evidence of the motion model.
          if (world_.motion_blocked(s.pose(), next.pose())) {
            ++summary_.calibration.blocked;
            break;
          }
          model_adapt(model_, config_.model, s, action.command, next, plant.drag_floor);
          ++summary_.calibration.transitions;
          s = next;
        }
      }
  summary_.calibrated = true;
  summary_.model_calibrated = model_;
}

void Episode::run() {
  if (config_.calibration.enabled) calibrate();
  while (!done_) step();
}

const StepRecord& Episode::step() { return advance(nullptr, true); }

const StepRecord& Episode::step_with(Command u, bool routines) {
  const External e{u, "external"};
  return advance(&e, routines);
}

const StepRecord& Episode::step_primitive(const std::string& name, bool routines) {
  for (const Primitive& p : planner_.primitives())
    if (p.name == name) {
      const External e{p.command, p.name};
      return advance(&e, routines);
    }
  throw InputError("step_primitive: no primitive named \"" + name + "\"");
}

const StepRecord& Episode::advance(const External* external, bool routines) {
  if (done_) return record_;
  // A step that throws part-way (a Python voice raising, say) has already integrated the scan,
  // decayed the visits and fed the progress monitor, but not counted itself: stepping again
  // would apply them twice. So it ends the episode; the caller sees the exception once.
  try {
    return advance_once(external, routines);
  } catch (const std::exception& e) {
    end_with_error(e.what());
    throw;
  } catch (...) {
    end_with_error("unknown exception");
    throw;
  }
}

void Episode::end_with_error(const std::string& message) {
  done_ = true;
  summary_.success = false;
  // One line, as every other reason (a Python message may carry a traceback after it).
  summary_.reason = "error: " + message.substr(0, message.find('\n'));
}

const StepRecord& Episode::advance_once(const External* external, bool routines) {
  StepRecord& rec = record_;
  const double dt = config_.world.dt;
  rec.step = step_;
  rec.t = step_ * dt;
  rec.planned = false;
  rec.primitive = -1;
  rec.commitment = "";
  rec.voice_terms.clear();
  rec.total = 0.0;

  // Faults first, so the row's state is the one the robot senses and acts from this step
  // (a kidnap or slip shows as a jump between rows, not as rays cast from elsewhere).
  apply_scheduled_faults();
  rec.state = plant_;
  rec.has_object = has_object_;

  // 1-2. Observe: rays from the Bullet world, goal from the task wrapper (sec 5).
  const Vec2 goal = this->goal();
  world_.cast_rays(plant_.pose(), ray_fan_.angles, config_.sensing.range, observation_.ranges);
  perturb_ranges();
  complete_observation(observation_, config_.sensing, plant_, goal);
  rec.goal = goal;
  rec.goal_distance = observation_.goal_distance;
  rec.goal_bearing = observation_.goal_bearing;
  rec.min_ray = observation_.min_range;
  rec.touch = observation_.touch;

  // 3. Infer: state belief, occupancy and uncertainty, visit memory (sec 6).
  update_state_belief(belief_, plant_, config_.belief.velocity_keep);
  integrate_scan(belief_, config_.map, plant_.pose(), ray_fan_, observation_.ranges,
                 config_.sensing.range);
  update_visits(belief_, config_.map, {plant_.x, plant_.y});
  update_progress(progress_, config_.escape, observation_.goal_distance, observation_.touch,
                  blocked_direction_ != 0);

  // 4-6. Decide: a scripted routine, or the planner.
  const Command u = clip_command(decide(rec, external, routines), config_.plant.v_cmd_max,
                                 config_.plant.omega_cmd_max);
  rec.command = u;

  // 7. Act: the plant (sec 4.1), accepted only if Bullet finds the motion free (sec 4.2).
  const PlantConfig& pc = config_.plant;
  const Command applied = perturb_command(u);
  const PlanarState proposed = motion_step(plant_params_, plant_, applied, dt, pc.drag_floor);
  const bool blocked = world_.motion_blocked(plant_.pose(), proposed.pose());
  const PlanarState next =
      blocked ? blocked_step(plant_, proposed, pc.blocked_v_factor, pc.blocked_omega_factor)
              : proposed;
  rec.blocked = blocked;
  blocked_direction_ = blocked ? static_cast<int>(sign(u.v)) : 0;

  // 8. Adapt the learned model from the observed transition (sec 7.1), not on blocked steps.
  if (!blocked && config_.model.adapt) model_adapt(model_, config_.model, plant_, u, next, pc.drag_floor);
  rec.model = model_;

  summary_.path_length_m += distance({plant_.x, plant_.y}, {next.x, next.y});
  if (blocked) ++summary_.blocked_steps;
  plant_ = next;
  world_.set_robot(plant_.pose(), grasp_.arm_extension, grasp_.finger_gap);
  world_.step_physics();
  ++step_;

  // 9-10. Goal switching happened on capture; stop at home with the object (sec 13).
  if (has_object_ && !grasp_.active() &&
      distance({plant_.x, plant_.y}, start_.home) < config_.task.goal_radius) {
    done_ = true;
    summary_.success = true;
    summary_.reason = "success";
    summary_.home_step = rec.step;  // this step's row, like pickup_step (not step_, the next)
    if (config_.task.place_at_home) place_object();
  } else if (step_ >= config_.task.max_steps) {
    done_ = true;
    summary_.reason = "step_cap";
  }
  return rec;
}

Command Episode::decide(StepRecord& rec, const External* external, bool routines) {
  rec.phase = has_object_ ? "return" : "seek";
  if (!grasp_.active()) tick_grasp_cooldown(grasp_);
  auto outside = [&] {
    rec.policy = external->policy;
    return external->command;
  };
  if (external && !routines) return outside();

  // The object in reach and in sight: nothing between (the gripper does not reach through).
  const auto in_sight = [&] {
    return world_.line_of_sight({plant_.x, plant_.y}, goal(), world_.object_pose().z);
  };
  const bool can_grasp = !has_object_ && !grasp_.active() && grasp_.cooldown == 0 &&
                         grasp_in_reach(config_.grasp, observation_.goal_distance,
                                        observation_.goal_bearing) &&
                         in_sight();
  if (can_grasp && !post_pickup_.active()) {
    start_grasp(grasp_);
    escape_ = EscapeRoutine{};  // the object is in reach: no more need to escape
    ++summary_.grasp_attempts;
  }
  if (grasp_.active()) {
    rec.phase = "grasp";
    rec.policy = std::string("grasp:") + to_string(grasp_.stage);
    const bool closing = grasp_.stage == GraspStage::kClose;
    const GraspStepResult r =
        grasp_step(grasp_, config_, world_.arm(), plant_, model_, goal(), !closing || in_sight());
    on_grasp_event(r.event);
    return r.command;
  }
  if (post_pickup_.active()) {
    rec.phase = "post_pickup";
    rec.policy = std::string("post_pickup:") + to_string(post_pickup_.stage);
    const Command u = post_pickup_step(post_pickup_, config_, plant_, model_,
                                       bearing_to(plant_.pose(), start_.home));
    if (!post_pickup_.active()) reset_progress(progress_);
    return u;
  }
  if (!escape_.active() &&
      escape_triggered(progress_, config_.escape, observation_.min_range, blocked_direction_ != 0)) {
    start_escape(escape_);
    ++summary_.escapes;
  }
  if (escape_.active()) {
    rec.phase = "escape";
    rec.policy = std::string("escape:") + to_string(escape_.stage);
    const Command u = escape_step(escape_, config_.escape, ray_fan_.angles, observation_.ranges);
    if (!escape_.active()) {
      reset_progress(progress_);
      commitment_ = CommitmentState{};
    }
    return u;
  }
  if (external) return outside();
  switch (controller_) {
    case ControllerKind::kActiveInference: return plan(rec);
    case ControllerKind::kRandom: return plan_random(rec);
    case ControllerKind::kReactive:
      rec.policy = "reactive";
      return reactive_command(config_.controller, config_.sensing, ray_fan_, observation_);
  }
  return plan(rec);
}

Command Episode::plan_random(StepRecord& rec) {
  // A uniformly random primitive, kept for commitment.steps steps like the planner's choices.
  if (commitment_.current < 0 || commitment_.remaining <= 0) {
    const auto n = planner_.primitives().size();
    commitment_.current = static_cast<int>(decision_rng_.next_u64() % n);
    commitment_.remaining = config_.commitment.steps;
  }
  --commitment_.remaining;
  const Primitive& p = planner_.primitives()[static_cast<size_t>(commitment_.current)];
  rec.primitive = commitment_.current;
  rec.policy = p.name;
  return p.command;
}

Command Episode::plan(StepRecord& rec) {
  const PlanningContext ctx{belief_, observation_, goal(), blocked_direction_};
  const Evaluation& e = planner_.evaluate(ctx, model_);
  const CommitmentDecision d = commit(commitment_, e, config_.commitment, safety_index_);
  const auto k = static_cast<size_t>(d.primitive);
  rec.planned = true;
  rec.primitive = d.primitive;
  rec.policy = planner_.primitives()[k].name;
  rec.commitment = to_string(d.reason);
  rec.voice_terms.assign(e.weighted_row(k), e.weighted_row(k) + e.voices);
  rec.total = e.total[k];
  return planner_.primitives()[k].command;
}

void Episode::on_grasp_event(GraspEvent event) {
  switch (event) {
    case GraspEvent::kCaptured:
      world_.hold_object();
      has_object_ = true;  // the goal switches to home (sec 13)
      summary_.pickup_step = step_;  // the row of the step being decided (not yet counted)
      reset_progress(progress_);
      commitment_ = CommitmentState{};
      break;
    case GraspEvent::kFinished:
      if (has_object_) start_post_pickup(post_pickup_);
      reset_progress(progress_);
      break;
    case GraspEvent::kMissed:
    case GraspEvent::kNone:
      break;
  }
}

void Episode::perturb_ranges() {
  const FaultsConfig& f = config_.faults;
  if (f.ray_noise_sigma <= 0.0 && f.ray_dropout <= 0.0) return;
  const double range = config_.sensing.range;
  for (double& d : observation_.ranges) {
    if (f.ray_dropout > 0.0 && fault_rng_.uniform01() < f.ray_dropout) {
      d = range;
      continue;
    }
    if (f.ray_noise_sigma > 0.0) d = clip(d + f.ray_noise_sigma * fault_rng_.normal(), 0.0, range);
  }
}

Command Episode::perturb_command(Command u) {
  const FaultsConfig& f = config_.faults;
  if (f.actuator_noise_v <= 0.0 && f.actuator_noise_omega <= 0.0) return u;
  // The agent believes it sent `u` (its model adapts on that); the plant gets the noisy one.
  if (f.actuator_noise_v > 0.0) u.v += f.actuator_noise_v * fault_rng_.normal();
  if (f.actuator_noise_omega > 0.0) u.omega += f.actuator_noise_omega * fault_rng_.normal();
  return clip_command(u, config_.plant.v_cmd_max, config_.plant.omega_cmd_max);
}

std::optional<Vec2> Episode::random_free_position(Vec2 from, double distance, double clearance) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double a = fault_rng_.uniform(-kPi, kPi);
    const Vec2 p{from.x + distance * std::cos(a), from.y + distance * std::sin(a)};
    if (position_clear(scene_, p, clearance)) return p;
  }
  return std::nullopt;
}

void Episode::apply_scheduled_faults() {
  const FaultsConfig& f = config_.faults;
  auto record = [&](const char* kind, Vec2 where) {
    summary_.faults.push_back(FaultEvent{step_, kind, where});
  };
  if (step_ == f.plant_change_step) {
    plant_params_.a_v *= f.plant_change_a_v;
    plant_params_.b_v *= f.plant_change_b_v;
    summary_.plant_final = plant_params_;
    record("plant_change", {plant_.x, plant_.y});
  }
  if (step_ == f.object_move_step && !has_object_ && !grasp_.active()) {
    const ObjectPose o = world_.object_pose();
    if (auto p = random_free_position({o.x, o.y}, f.object_move_distance,
                                      0.5 * config_.object.size + 0.05)) {
      world_.teleport_object(*p);
      record("object_move", *p);
    }
  }
  if (step_ == f.kidnap_step) {
    if (auto p = random_free_position({plant_.x, plant_.y}, f.kidnap_distance,
                                      config_.robot.radius + 0.05)) {
      plant_.x = p->x;
      plant_.y = p->y;
      plant_.v = plant_.omega = 0.0;
      world_.teleport_robot(plant_.pose(), grasp_.arm_extension, grasp_.finger_gap);
      reset_progress(progress_);
      commitment_ = CommitmentState{};
      escape_ = EscapeRoutine{};
      record("kidnap", *p);
    }
  }
  // The slip happens at slip_step, or, if the object is not held then, as soon as it is.
  const bool slipped_before = std::any_of(summary_.faults.begin(), summary_.faults.end(),
                                          [](const FaultEvent& e) { return e.kind == "slip"; });
  if (f.slip_step >= 0 && step_ >= f.slip_step && has_object_ && !grasp_.active() &&
      !slipped_before) {
    // The object drops where the gripper holds it; the agent has to go back for it.
    world_.release_object();
    has_object_ = false;
    grasp_ = make_grasp_routine(config_.grasp);
    post_pickup_ = PostPickupRoutine{};
    reset_progress(progress_);
    commitment_ = CommitmentState{};
    const ObjectPose o = world_.object_pose();
    record("slip", {o.x, o.y});
  }
}

void Episode::place_object() {
  // Lower (extend) the arm a little, open the fingers, let Bullet drop the object.
  const int n = std::max(1, config_.task.place_steps);
  const double ext = 0.5 * config_.grasp.arm_max_extension;
  for (int k = 0; k < n; ++k) {
    const double f = static_cast<double>(k + 1) / n;
    const bool open = k >= n / 2;
    if (open && world_.object_held()) world_.release_object();
    world_.set_robot(plant_.pose(), ext * std::min(1.0, 2.0 * f),
                     open ? config_.grasp.finger_open_gap : config_.object.size);
    world_.step_physics();
  }
  // Keep simulating until the object rests (bounded).
  for (int k = 0; k < 60; ++k) world_.step_physics();
  has_object_ = false;
  summary_.placed_object = world_.object_pose();
}

EpisodeSummary Episode::summary() const {
  EpisodeSummary s = summary_;
  s.steps = step_;
  s.sim_time_s = step_ * config_.world.dt;
  s.model_final = model_;
  s.map = score_map(belief_, true_map_);
  return s;
}

}  // namespace aif
