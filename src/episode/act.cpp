// Step 7 of sec 14: the command moves the robot. The plant (sec 4.1) proposes the next state
// under the true parameters; Bullet checks the motion (sec 4.2) and a blocked step stays put
// with damped, partly reflected velocities (eqs 7-10). The robot's bodies follow and Bullet
// steps the object's dynamics.
#include <cmath>

#include "stages.hpp"

namespace aif::stages {

Transition act(const EpisodeSetup& setup, EpisodeState& s, World& world, Command u,
               GraspEvent grasp_event) {
  const Config& cfg = setup.config;
  const PlantConfig& pc = cfg.plant;
  // The fingers closed on the object this step: from now on it follows the gripper (sec 12).
  if (grasp_event == GraspEvent::kCaptured) world.hold_object();

  const Command applied = perturb_command(cfg, s.fault_rng, u);
  const PlanarState proposed = motion_step(s.plant_params, s.plant, applied, cfg.world.dt,
                                           pc.drag_floor);
  const World::MotionCheck check = [&] {
    const PartTimer timer(s.profile, StepPart::kSweep);
    return world.check_motion(s.plant.pose(), proposed.pose());
  }();
  const bool blocked = check.blocked;
  if (blocked && cfg.map.contact_evidence) {
    // A bump is sensed where it happens: the obstacle the footprint met goes into the map.
    const double dx = proposed.x - s.plant.x, dy = proposed.y - s.plant.y;
    const double r = std::hypot(dx, dy);
    integrate_contact(s.belief, cfg.map, check.contact, {dx / r, dy / r});
  }
  const PlanarState next =
      blocked ? blocked_step(s.plant, proposed, pc.blocked_v_factor, pc.blocked_omega_factor)
              : proposed;
  const Transition t{s.plant, next, u, blocked};

  s.task.blocked_direction = blocked ? static_cast<int>(sign(u.v)) : 0;
  s.plant = next;
  {
    const PartTimer timer(s.profile, StepPart::kPhysics);
    world.set_robot(s.plant.pose(), s.grasp.arm_extension, s.grasp.finger_gap);
    world.step_physics();
  }
  return t;
}

}  // namespace aif::stages
