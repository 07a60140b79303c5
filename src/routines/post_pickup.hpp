// The post-pickup routine of sec 12, to disengage from the pickup site: reverse, pivot toward
// home (until home is within pivot_tolerance_deg, at most pivot_max_steps), settle forward.
// The pivot steers through the learned model's inverse and brakes the reverse motion: an
// open-loop pivot at this plant's turning inertia coasts some 50 degrees past home.
#pragma once

#include "aif/config.hpp"
#include "aif/plant.hpp"

namespace aif {

enum class PostPickupStage { kIdle, kReverse, kPivot, kSettle };

struct PostPickupRoutine {
  PostPickupStage stage = PostPickupStage::kIdle;
  int step = 0;
  bool active() const { return stage != PostPickupStage::kIdle; }
};

void start_post_pickup(PostPickupRoutine& r);

// The command for this step from the plant state at the start of the step, the learned model
// and the current bearing to home (rad).
Command post_pickup_step(PostPickupRoutine& r, const Config& cfg, const PlanarState& state,
                         const MotionParams& model, double home_bearing);

const char* to_string(PostPickupStage s);

}  // namespace aif
