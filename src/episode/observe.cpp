// Steps 1-2 of sec 14: the robot senses. Ranges come from Bullet ray tests in the world (with
// any injected noise), the goal's distance and bearing from the task wrapper (sec 5).
#include "stages.hpp"

namespace aif::stages {

Vec2 current_goal(const EpisodeSetup& setup, const EpisodeState& s, const World& world) {
  if (s.task.has_object) return setup.start.home;  // sec 13
  const ObjectPose o = world.object_pose();
  return {o.x, o.y};
}

Vec2 observe(const EpisodeSetup& setup, EpisodeState& s, const World& world) {
  const SensingConfig& sensing = setup.config.sensing;
  const Vec2 goal = current_goal(setup, s, world);
  {
    const PartTimer timer(s.profile, StepPart::kRays);
    world.cast_rays(s.plant.pose(), setup.ray_fan.angles, sensing.range, s.observation.ranges);
  }
  perturb_ranges(setup.config.faults, sensing.range, s.fault_rng, s.observation.ranges);
  complete_observation(s.observation, sensing, s.plant, goal);
  if (!s.task.has_object && s.observation.goal_distance < s.trace.closest_to_object_m)
    s.trace.closest_to_object_m = s.observation.goal_distance;
  return goal;
}

}  // namespace aif::stages
