// Steps 1-2 of sec 14: the robot senses. Ranges come from the world's ray tests (world.rays; with
// any injected noise), the goal's distance and bearing from the task wrapper (sec 5). In the
// object search (task.object_known false) the wrapper gives no goal cue for the object: the
// detector reports what it sees instead, and the infer stage derives the goal from the belief.
#include "stages.hpp"

namespace aif::stages {

Vec2 current_goal(const EpisodeSetup& setup, const EpisodeState& s, const World& world) {
  if (s.task.has_object) return setup.start.home;  // sec 13
  if (s.search) return s.search->goal;             // what the robot believes
  const ObjectPose o = world.object_pose();
  return {o.x, o.y};
}

Vec2 observe(const EpisodeSetup& setup, EpisodeState& s, const World& world) {
  const SensingConfig& sensing = setup.config.sensing;
  const Vec2 goal = current_goal(setup, s, world);
  {
    const PartTimer timer(s.profile, StepPart::kRays);
    world.cast_fan(s.plant.pose(), setup.ray_fan, sensing.range, s.observation.ranges);
  }
  perturb_ranges(setup.config.faults, sensing.range, s.fault_rng, s.observation.ranges);
  complete_observation(s.observation, sensing, s.plant, goal);
  if (!s.search) {
    if (!s.task.has_object && s.observation.goal_distance < s.trace.closest_to_object_m)
      s.trace.closest_to_object_m = s.observation.goal_distance;
    return goal;
  }
  const ObjectPose o = world.object_pose();
  ObjectSearch& search = *s.search;
  search.detection = detect_object(setup.config.task.detection, s.plant.pose(), o,
                                   s.task.has_object, world, s.detection_rng);
  if (search.detection.of_object && s.summary.detection_step < 0)
    s.summary.detection_step = s.task.step;
  if (!s.task.has_object)
    s.trace.closest_to_object_m =
        std::min(s.trace.closest_to_object_m, distance({s.plant.x, s.plant.y}, {o.x, o.y}));
  return goal;
}

}  // namespace aif::stages
