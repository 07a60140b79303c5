#include "aif/routines/post_pickup.hpp"

#include <cmath>

#include "aif/math.hpp"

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
}  // namespace

Command post_pickup_step(PostPickupRoutine& r, const PostPickupConfig& cfg, double home_bearing) {
  const double tolerance = deg_to_rad(cfg.pivot_tolerance_deg);
  // Pass over stages that are already complete (zero length, or home already in view).
  for (;;) {
    if (r.stage == PostPickupStage::kReverse && r.step >= cfg.reverse_steps) next_stage(r);
    else if (r.stage == PostPickupStage::kPivot &&
             (r.step >= cfg.pivot_max_steps || std::abs(home_bearing) <= tolerance))
      next_stage(r);
    else if (r.stage == PostPickupStage::kSettle && r.step >= cfg.settle_steps) next_stage(r);
    else break;
  }
  Command u;
  switch (r.stage) {
    case PostPickupStage::kIdle: return u;
    case PostPickupStage::kReverse: u = {cfg.reverse_v, 0.0}; break;
    case PostPickupStage::kPivot: u = {0.0, sign(home_bearing) * cfg.pivot_omega}; break;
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
