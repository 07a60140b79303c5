// Sec 7.2, the calibration phase before the task: from four seed states at the start pose
// (at rest, moving, turning, moving and turning the other way) every primitive is run for a
// short rollout through the true plant, and each clean transition adapts the learned model.
// A transition the Bullet world would block is not clean evidence and ends that rollout.
// The robot itself does not move.
#include "aif/model.hpp"
#include "stages.hpp"

namespace aif::stages {

void calibrate(const EpisodeSetup& setup, EpisodeState& st, const World& world,
               const std::vector<Primitive>& primitives) {
  const CalibrationConfig& c = setup.config.calibration;
  const PlantConfig& plant = setup.config.plant;
  const double dt = setup.config.world.dt;
  const PlanarState& p = st.plant;
  const PlanarState seeds[] = {{p.x, p.y, p.theta, 0.0, 0.0},
                               {p.x, p.y, p.theta, c.seed_v, 0.0},
                               {p.x, p.y, p.theta, 0.0, c.seed_omega},
                               {p.x, p.y, p.theta, c.seed_v, -c.seed_omega}};
  CalibrationReport& report = st.summary.calibration;
  for (int pass = 0; pass < c.passes; ++pass)
    for (const PlanarState& seed : seeds)
      for (const Primitive& action : primitives) {
        PlanarState s = seed;
        for (int k = 0; k < c.rollout_steps; ++k) {
          const PlanarState next = motion_step(plant.params, s, action.command, dt, plant.drag_floor);
          if (world.motion_blocked(s.pose(), next.pose())) {
            ++report.blocked;
            break;
          }
          model_adapt(st.model, setup.config.model, s, action.command, next, plant.drag_floor);
          ++report.transitions;
          s = next;
        }
      }
  st.summary.calibrated = true;
  st.summary.model_calibrated = st.model;
}

}  // namespace aif::stages
