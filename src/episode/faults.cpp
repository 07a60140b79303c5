// Fault injection (faults.* in the config, all off by default): scheduled one-off faults at the
// start of a step, noise on the ranges the robot senses and on the command the plant receives.
// Every draw comes from the episode's own fault stream, so a fault never shifts other draws.
#include <cmath>
#include <optional>

#include "aif/math.hpp"
#include "stages.hpp"

namespace aif {

const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::kPlantChange: return "plant_change";
    case FaultKind::kObjectMove: return "object_move";
    case FaultKind::kKidnap: return "kidnap";
    case FaultKind::kSlip: return "slip";
  }
  return "?";
}

namespace stages {

namespace {

// A position `distance` away from `from` in a random direction, clear of walls and boxes by
// `clearance`; nullopt if 64 directions fail.
std::optional<Vec2> random_free_position(const Scene& scene, Rng& rng, Vec2 from,
                                         double distance, double clearance) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    const double a = rng.uniform(-kPi, kPi);
    const Vec2 p{from.x + distance * std::cos(a), from.y + distance * std::sin(a)};
    if (position_clear(scene, {p.x, p.y}, clearance)) return p;
  }
  return std::nullopt;
}

// What a fault that moves the robot or takes the object away invalidates: the progress
// history, the committed primitive.
void forget_recent_motion(EpisodeState& s) {
  reset_progress(s.progress);
  s.commitment = CommitmentState{};
}

}  // namespace

void inject_faults(const EpisodeSetup& setup, EpisodeState& s, World& world) {
  const Config& cfg = setup.config;
  const FaultsConfig& f = cfg.faults;
  const int step = s.task.step;
  auto record = [&](FaultKind kind, Vec2 where) {
    s.summary.faults.push_back(FaultEvent{step, kind, where});
  };
  if (step == f.plant_change_step) {
    s.plant_params.a_v *= f.plant_change_a_v;
    s.plant_params.b_v *= f.plant_change_b_v;
    s.summary.plant_final = s.plant_params;
    record(FaultKind::kPlantChange, {s.plant.x, s.plant.y});
  }
  if (step == f.object_move_step && !s.task.has_object && !s.grasp.active()) {
    const ObjectPose o = world.object_pose();
    if (auto p = random_free_position(setup.scene, s.fault_rng, {o.x, o.y},
                                      f.object_move_distance, 0.5 * cfg.object.size + 0.05)) {
      world.teleport_object(*p);
      record(FaultKind::kObjectMove, *p);
    }
  }
  if (step == f.kidnap_step) {
    if (auto p = random_free_position(setup.scene, s.fault_rng, {s.plant.x, s.plant.y},
                                      f.kidnap_distance, cfg.robot.radius + 0.05)) {
      s.plant.x = p->x;
      s.plant.y = p->y;
      s.plant.v = s.plant.omega = 0.0;
      world.teleport_robot(s.plant.pose(), s.grasp.arm_extension, s.grasp.finger_gap);
      forget_recent_motion(s);
      s.escape = EscapeRoutine{};
      record(FaultKind::kKidnap, *p);
    }
  }
  // The slip happens at slip_step, or, if the object is not held then, as soon as it is.
  if (f.slip_step >= 0 && step >= f.slip_step && s.task.has_object && !s.grasp.active() &&
      !s.task.slipped) {
    // The object drops where the gripper holds it; the agent has to go back for it.
    world.release_object();
    s.task.has_object = false;
    s.task.slipped = true;
    s.grasp = make_grasp_routine(cfg.grasp);
    s.post_pickup = PostPickupRoutine{};
    forget_recent_motion(s);
    const ObjectPose o = world.object_pose();
    // In the object search the robot felt the object leave its gripper, so it knows where it
    // was: the estimate starts there, and the detections take it from there.
    if (s.search) {
      ObjectBelief& b = s.search->belief;
      b.tracking = true;
      b.estimate = {o.x, o.y};
      b.estimate_count = 1;
      b.missed_looks = 0;
      s.search->goal = b.estimate;
      s.search->searching = false;  // the goal is an estimate now, not a search goal to keep
    }
    record(FaultKind::kSlip, {o.x, o.y});
  }
}

void perturb_ranges(const FaultsConfig& f, double range, Rng& rng, std::vector<double>& ranges) {
  if (f.ray_noise_sigma <= 0.0 && f.ray_dropout <= 0.0) return;
  for (double& d : ranges) {
    if (f.ray_dropout > 0.0 && rng.uniform01() < f.ray_dropout) {
      d = range;
      continue;
    }
    if (f.ray_noise_sigma > 0.0) d = clip(d + f.ray_noise_sigma * rng.normal(), 0.0, range);
  }
}

Command perturb_command(const Config& cfg, Rng& rng, Command u) {
  const FaultsConfig& f = cfg.faults;
  if (f.actuator_noise_v <= 0.0 && f.actuator_noise_omega <= 0.0) return u;
  if (f.actuator_noise_v > 0.0) u.v += f.actuator_noise_v * rng.normal();
  if (f.actuator_noise_omega > 0.0) u.omega += f.actuator_noise_omega * rng.normal();
  return clip_command(u, cfg.plant.v_cmd_max, cfg.plant.omega_cmd_max);
}

}  // namespace stages
}  // namespace aif
