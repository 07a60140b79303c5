// The task's observation and reward (include/aif/batch/collect_return.hpp).
#include "aif/batch/collect_return.hpp"

#include <cmath>

#include "aif/phase.hpp"
#include "aif/plant.hpp"
#include "aif/world.hpp"

namespace aif {

namespace {
double distance(Vec2 a, const PlanarState& s) { return std::hypot(a.x - s.x, a.y - s.y); }
}  // namespace

TaskObservation observe_task(const Episode& e) {
  const PlanarState& s = e.plant_state();
  const Vec2 goal = e.goal();
  const double dx = goal.x - s.x, dy = goal.y - s.y;
  TaskObservation o;
  o.goal_bearing = wrap_angle(std::atan2(dy, dx) - s.theta);
  o.goal_distance = std::hypot(dx, dy);
  o.has_object = e.has_object() ? 1 : 0;
  o.v = s.v;
  o.omega = s.omega;
  return o;
}

void current_rays(const Episode& e, std::span<double> out) {
  e.world().cast_fan(e.plant_state().pose(), e.ray_fan(), e.config().sensing.range, out);
}

double task_reward(const RewardWeights& w, double d_before, double d_after, bool picked_up,
                   bool succeeded, bool blocked) {
  double reward = w.progress * (d_before - d_after);
  if (picked_up) reward += w.pickup;
  if (succeeded) reward += w.home;
  if (blocked) reward -= w.blocked;
  return reward;
}

TaskStepStart task_step_start(const Episode& e) {
  const Vec2 goal = e.goal();
  return {goal, distance(goal, e.plant_state()), e.has_object()};
}

TaskStepResult task_step_result(const RewardWeights& w, const TaskStepStart& start,
                                const Episode& after, const StepRecord& r) {
  TaskStepResult out;
  out.reward = task_reward(w, start.distance, distance(start.goal, after.plant_state()),
                           after.has_object() && !start.had_object, after.success(), r.blocked);
  out.terminated = after.success();
  out.truncated = after.done() && !after.success();
  out.routine = r.routine;
  return out;
}

}  // namespace aif
