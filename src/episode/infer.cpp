// Step 3 of sec 14: the belief takes in the observation. Pose is observed and velocity
// low-pass filtered (sec 6.1), the scan updates occupancy and uncertainty (6.2-6.3), the
// current cell is visited (6.4). Beyond the paper, in the object search the belief over the
// object's place takes in the detector's report (object_belief.hpp, docs/object-search.md).
#include "stages.hpp"

namespace aif::stages {

namespace {

// The belief over the object's place: its prediction, the cells the robot sees now, the
// detector's report (or its silence) and the estimate.
void update_object_belief(const EpisodeSetup& setup, EpisodeState& s) {
  const Config& cfg = setup.config;
  ObjectSearch& search = *s.search;
  ObjectBelief& b = search.belief;
  const DetectionConfig& det = cfg.task.detection;
  predict_object_belief(b, cfg.task.search.move_probability);
  visible_cells(b.grid, det, s.plant.pose(), setup.ray_fan, s.observation.ranges,
                0.5 * cfg.object.size, cfg.robot.radius, b.visible);
  if (search.detection.detected)
    update_with_detection(b, search.detection.position, b.visible.size(), det);
  else
    update_without_detection(b, b.visible, det.miss_probability);
  update_estimate(b, search.detection, b.visible, det);
}

}  // namespace

void infer(const EpisodeSetup& setup, EpisodeState& s) {
  const Config& cfg = setup.config;
  update_state_belief(s.belief, s.plant, cfg.belief.velocity_keep);
  {
    const PartTimer timer(s.profile, StepPart::kMap);
    integrate_scan(s.belief, cfg.map, s.plant.pose(), setup.ray_fan, s.observation.ranges,
                   cfg.sensing.range);
    update_visits(s.belief, cfg.map, {s.plant.x, s.plant.y});
  }
  // Only while seeking: once held, the object's place is the gripper's.
  if (s.search && !s.task.has_object) update_object_belief(setup, s);
}

}  // namespace aif::stages
