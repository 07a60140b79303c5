// Steps 9-10 of sec 14: the task's phases (sec 13). The goal is the object until the fingers
// capture it, then home; the episode succeeds when the robot is within the home radius with
// the object, and ends at the step cap otherwise. With task.place_at_home the robot then sets
// the object down.
#include <algorithm>

#include "stages.hpp"

namespace aif::stages {

void switch_goal(EpisodeState& s, GraspEvent event, int step) {
  switch (event) {
    case GraspEvent::kCaptured:
      s.task.has_object = true;  // the goal is home from the next step on
      s.summary.pickup_step = step;
      // Progress toward the old goal says nothing about the new one; the committed primitive
      // was chosen for the old goal.
      reset_progress(s.progress);
      s.commitment = CommitmentState{};
      break;
    case GraspEvent::kFinished:
      if (s.task.has_object) start_post_pickup(s.post_pickup);
      reset_progress(s.progress);
      break;
    case GraspEvent::kMissed:
    case GraspEvent::kNone:
      break;
  }
}

void check_done(const EpisodeSetup& setup, EpisodeState& s, int step) {
  const Config& cfg = setup.config;
  if (s.task.has_object && !s.grasp.active() &&
      distance({s.plant.x, s.plant.y}, setup.start.home) < cfg.task.goal_radius) {
    s.task.done = true;
    s.summary.success = true;
    s.summary.end = EndReason::kSuccess;
    s.summary.home_step = step;  // this step's row, like pickup_step
  } else if (step + 1 >= cfg.task.max_steps) {  // rows 0 .. max_steps - 1
    s.task.done = true;
    s.summary.end = EndReason::kStepCap;
  }
}

// Lower (extend) the arm a little, open the fingers and let Bullet drop the object; simulated
// until it rests (bounded).
void place_object(const EpisodeSetup& setup, EpisodeState& s, World& world) {
  const Config& cfg = setup.config;
  const int n = std::max(1, cfg.task.place_steps);
  const double ext = 0.5 * cfg.grasp.arm_max_extension;
  for (int k = 0; k < n; ++k) {
    const double f = static_cast<double>(k + 1) / n;
    const bool open = k >= n / 2;
    if (open && world.object_held()) world.release_object();
    world.set_robot(s.plant.pose(), ext * std::min(1.0, 2.0 * f),
                    open ? cfg.grasp.finger_open_gap : cfg.object.size);
    world.step_physics();
  }
  for (int k = 0; k < 60; ++k) world.step_physics();
  s.task.has_object = false;
  s.summary.placed_object = world.object_pose();
}

}  // namespace aif::stages
