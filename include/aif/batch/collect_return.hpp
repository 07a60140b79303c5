// The collect-and-return task as an RL environment sees it: its observation and its reward,
// written once for aif.gym's CollectReturnEnv (one episode) and the EpisodeBatch underneath
// aif.vector's CollectReturnVectorEnv (many), so the two cannot drift apart.
#pragma once

#include <cstdint>
#include <span>

#include "aif/episode.hpp"
#include "aif/math.hpp"
#include "aif/step_record.hpp"

namespace aif {

// The reward's weights (aif.gym's reward_weights), per step.
struct RewardWeights {
  double progress = 1.0;  // per metre of progress toward the goal in effect at the step's start
  double pickup = 5.0;    // once, on the step the object is captured
  double home = 10.0;     // once, on the step the robot is home with the object (success)
  double blocked = 0.1;   // subtracted on a step the plant refused the motion
};

// The observation without the rays (their source differs: BatchRays), one episode's values.
struct TaskObservation {
  double goal_bearing = 0.0;   // to the current goal, wrapped to [-pi, pi) (rad)
  double goal_distance = 0.0;  // to the current goal (m)
  int8_t has_object = 0;       // 1 once the object is held
  double v = 0.0, omega = 0.0; // the plant's measured velocities (m/s, rad/s)
};
TaskObservation observe_task(const Episode& e);

// The ranges of every ray from the current pose into `out` (size: the fan's rays): a fresh ray
// test of the world that leaves the belief alone.
void current_rays(const Episode& e, std::span<double> out);

// The reward of one step: progress * (d_before - d_after) (the distances to the goal in effect
// at the step's start), + pickup on the step the object is captured, + home on the step the
// episode succeeds, - blocked on a step the plant refused, added in that order.
double task_reward(const RewardWeights& w, double d_before, double d_after, bool picked_up,
                   bool succeeded, bool blocked);

// What the reward needs from before a step: the goal then in effect (so the switch from the
// object to home gives no jump), its distance, and whether the object was held.
struct TaskStepStart {
  Vec2 goal;
  double distance = 0.0;
  bool had_object = false;
};
TaskStepStart task_step_start(const Episode& e);

// A step's reward and flags, from its start and the episode after it.
struct TaskStepResult {
  double reward = 0.0;      // progress * (d_before - d_after) + pickup + home - blocked
  bool terminated = false;  // success: home with the object
  bool truncated = false;   // it ended otherwise (the step cap, an error)
  bool routine = false;     // StepRecord::routine: a scripted routine acted
};
TaskStepResult task_step_result(const RewardWeights& w, const TaskStepStart& start,
                                const Episode& after, const StepRecord& r);

}  // namespace aif
