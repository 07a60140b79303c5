// Step 3 of sec 14: the belief takes in the observation. Pose is observed and velocity
// low-pass filtered (sec 6.1), the scan updates occupancy and uncertainty (6.2-6.3), the
// current cell is visited (6.4); the progress monitor of sec 11 sees the new goal distance.
// Beyond the paper: the navigator's distance field over the map (distance_field.hpp).
#include "stages.hpp"

namespace aif::stages {

void infer(const EpisodeSetup& setup, EpisodeState& s, Vec2 goal) {
  const Config& cfg = setup.config;
  update_state_belief(s.belief, s.plant, cfg.belief.velocity_keep);
  {
    const PartTimer timer(s.profile, StepPart::kMap);
    integrate_scan(s.belief, cfg.map, s.plant.pose(), setup.ray_fan, s.observation.ranges,
                   cfg.sensing.range);
    update_visits(s.belief, cfg.map, {s.plant.x, s.plant.y});
  }
  update_progress(s.progress, cfg.escape, s.observation.goal_distance, s.observation.touch,
                  s.task.blocked_direction != 0);
  // The navigator's cost-to-go follows the map and the goal: its costs every step (so what is
  // blocked is always current), its values every navigation.repair_interval steps (repaired,
  // not recomputed), and at once when the goal moves. Not while grasping or disengaging: the
  // planner does not run then, and the object, the goal, moves with the fingers; the map's
  // changes wait in the journal.
  const bool planner_idle = s.grasp.active() || s.post_pickup.active();
  const PartTimer timer(s.profile, StepPart::kField);
  if (s.field && !planner_idle && s.field->follow(s.belief, goal, cfg.navigation.goal_move) &&
      s.task.step % cfg.navigation.repair_interval == 0)
    s.field->repair();
}

}  // namespace aif::stages
