#include "routines/post_pickup.hpp"

#include <algorithm>
#include <cmath>

#include "aif/math.hpp"
#include "routines/motion_helpers.hpp"

namespace aif {

void start_post_pickup(PostPickupRoutine& r) {
  r.stage = PostPickupStage::kReverse;
  r.step = 0;
}

namespace {
void next_stage(PostPickupRoutine& r) {
  r.step = 0;
  r.stage = r.stage == PostPickupStage::kReverse ? PostPickupStage::kPivot
            : r.stage == PostPickupStage::kPivot ? PostPickupStage::kSettle
                                                 : PostPickupStage::kIdle;
}

// Rotation still to come if omega_cmd were 0 from now on, by the model: sum of a_w^k omega dt.
double coasting_turn(const MotionParams& model, double omega, double dt) {
  if (model.a_w >= 1.0) return omega == 0.0 ? 0.0 : 1e9;  // never settles
  return std::abs(omega) * dt * model.a_w / (1.0 - model.a_w);
}
}  // namespace

Command post_pickup_step(PostPickupRoutine& r, const Config& config, const PlanarState& s,
                         const MotionParams& model, double home_bearing) {
  const PostPickupConfig& cfg = config.post_pickup;
  const double dt = config.world.dt;
  const double tolerance = deg_to_rad(cfg.pivot_tolerance_deg);
  const bool facing_home =
      std::abs(home_bearing) <= tolerance && coasting_turn(model, s.omega, dt) <= tolerance;
  // Pass over stages that are already complete (zero length, or home already in view).
  for (;;) {
    if (r.stage == PostPickupStage::kReverse && r.step >= cfg.reverse_steps) next_stage(r);
    else if (r.stage == PostPickupStage::kPivot && (r.step >= cfg.pivot_max_steps || facing_home))
      next_stage(r);
    else if (r.stage == PostPickupStage::kSettle && r.step >= cfg.settle_steps) next_stage(r);
    else break;
  }
  Command u;
  switch (r.stage) {
    case PostPickupStage::kIdle: return u;
    case PostPickupStage::kReverse: u = {cfg.reverse_v, 0.0}; break;
    case PostPickupStage::kPivot:
      u.omega = turn_omega_command(model, s.omega, home_bearing, cfg.pivot_aim_steps, dt,
                                   std::min(cfg.pivot_omega, config.plant.omega_cmd_max));
      u.v = brake_v_command(model, s.v, u.omega, config.plant.drag_floor, config.plant.v_cmd_max);
      break;
    case PostPickupStage::kSettle: u = {cfg.settle_v, 0.0}; break;
  }
  ++r.step;
  if (r.stage == PostPickupStage::kSettle && r.step >= cfg.settle_steps) next_stage(r);
  return u;
}

const char* to_string(PostPickupStage s) {
  switch (s) {
    case PostPickupStage::kIdle: return "idle";
    case PostPickupStage::kReverse: return "reverse";
    case PostPickupStage::kPivot: return "pivot";
    case PostPickupStage::kSettle: return "settle";
  }
  return "?";
}

}  // namespace aif
