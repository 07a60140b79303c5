#include "routines/grasp.hpp"

#include <algorithm>
#include <cmath>

#include "aif/observation.hpp"
#include "routines/motion_helpers.hpp"
#include "world/robot_geometry.hpp"

namespace aif {

GraspRoutine make_grasp_routine(const GraspConfig& cfg) {
  GraspRoutine g;
  g.finger_gap = cfg.finger_open_gap;
  return g;
}

bool grasp_in_reach(const GraspConfig& cfg, double d, double bearing) {
  return d < cfg.range && std::abs(bearing) <= deg_to_rad(cfg.bearing_deg);
}

bool object_between_fingers(const Pose2& pose, Vec2 object, double object_size, double extension,
                            const RobotConfig& robot, const ArmGeometry& arm,
                            const GraspConfig& cfg) {
  const Vec2 local = to_robot(pose, object);
  const double ahead_of_tip = local.x - tip_forward(robot, arm, extension);
  const double lateral_room = 0.5 * (cfg.finger_open_gap - object_size);
  return std::abs(ahead_of_tip - cfg.tip_offset) <= cfg.capture_depth &&
         std::abs(local.y) <= lateral_room;
}

void start_grasp(GraspRoutine& g) {
  g.stage = GraspStage::kReach;
  g.step = 0;
  g.captured = false;
}

void tick_grasp_cooldown(GraspRoutine& g) {
  if (g.cooldown > 0) --g.cooldown;
}

namespace {
// Moves x toward target so that it arrives after `steps_left` more steps.
double approach(double x, double target, int steps_left) {
  return x + (target - x) / std::max(1, steps_left);
}
}  // namespace

GraspStepResult grasp_step(GraspRoutine& g, const Config& cfg, const ArmGeometry& arm,
                           const PlanarState& s, const MotionParams& model, Vec2 object,
                           bool in_sight) {
  const GraspConfig& gc = cfg.grasp;
  const double dt = cfg.world.dt;
  GraspStepResult out;
  const Pose2 pose = s.pose();
  switch (g.stage) {
    case GraspStage::kIdle: return out;
    case GraspStage::kReach: {
      // Face the object. The arm extends (at most arm_max_extension / reach_steps per step)
      // toward the length that puts the object tip_offset ahead of the tip, but only while the
      // object is centred between the fingers: an arm swung sideways into the object knocks it
      // away. Where no extension can reach (an object knocked ahead, or one pressed against the
      // body), the base closes the remaining gap over reach_steps instead of braking. The
      // phase ends once the arm is in place (after reach_steps at least), or after
      // reach_max_steps.
      const Vec2 local = to_robot(pose, object);
      const int left = std::max(1, gc.reach_steps - g.step);
      out.command.omega = turn_omega_command(model, s.omega, std::atan2(local.y, local.x), left, dt,
                                             cfg.plant.omega_cmd_max);
      const double wanted = local.x - tip_forward(cfg.robot, arm, 0.0) - gc.tip_offset;
      const double target = std::clamp(wanted, 0.0, gc.arm_max_extension);
      const double base_gap = wanted - target;  // what the arm cannot cover (m)
      out.command.v = speed_v_command(model, s.v, base_gap / (gc.reach_steps * dt), out.command.omega,
                                      cfg.plant.drag_floor, cfg.plant.v_cmd_max);
      const bool centred = std::abs(local.y) <= gc.align_tolerance;
      if (centred) {
        const double rate = gc.arm_max_extension / gc.reach_steps;
        g.arm_extension += std::clamp(target - g.arm_extension, -rate, rate);
      }
      ++g.step;
      const bool in_place = centred && std::abs(base_gap) <= gc.capture_depth &&
                            std::abs(g.arm_extension - target) <= 1e-9;
      if ((g.step >= gc.reach_steps && in_place) || g.step >= gc.reach_max_steps) {
        g.stage = GraspStage::kClose;
        g.step = 0;
      }
      break;
    }
    case GraspStage::kClose: {
      out.command.omega = turn_omega_command(model, s.omega, 0.0, 1, dt, cfg.plant.omega_cmd_max);
      out.command.v = brake_v_command(model, s.v, out.command.omega, cfg.plant.drag_floor, cfg.plant.v_cmd_max);
      g.finger_gap = approach(g.finger_gap, cfg.object.size, gc.close_steps - g.step);
      if (++g.step >= gc.close_steps) {
        g.captured = in_sight && object_between_fingers(pose, object, cfg.object.size,
                                                        g.arm_extension, cfg.robot, arm, gc);
        out.event = g.captured ? GraspEvent::kCaptured : GraspEvent::kMissed;
        if (!g.captured) g.finger_gap = gc.finger_open_gap;
        g.stage = GraspStage::kRetract;
        g.step = 0;
      }
      break;
    }
    case GraspStage::kRetract: {
      out.command.omega = turn_omega_command(model, s.omega, 0.0, 1, dt, cfg.plant.omega_cmd_max);
      out.command.v = brake_v_command(model, s.v, out.command.omega, cfg.plant.drag_floor, cfg.plant.v_cmd_max);
      g.arm_extension = approach(g.arm_extension, 0.0, gc.retract_steps - g.step);
      if (++g.step >= gc.retract_steps) {
        g.stage = GraspStage::kIdle;
        g.step = 0;
        if (!g.captured) g.cooldown = gc.retry_cooldown;
        out.event = GraspEvent::kFinished;
      }
      break;
    }
  }
  return out;
}

const char* to_string(GraspStage s) {
  switch (s) {
    case GraspStage::kIdle: return "idle";
    case GraspStage::kReach: return "reach";
    case GraspStage::kClose: return "close";
    case GraspStage::kRetract: return "retract";
  }
  return "?";
}

}  // namespace aif
