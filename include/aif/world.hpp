// The physical world on Bullet (sec 2): a btDiscreteDynamicsWorld holding the static room
// (floor, walls, furniture boxes), the free object (a dynamic box under gravity) and the robot's
// kinematic bodies (base, arm, two fingers) that follow the planar state (placed before every
// Bullet step; a step that needs none leaves them until the next). Bullet types stay behind this interface (pimpl), so the agent code never sees them.
//
// Collision roles:
//   - range rays and the motion check see only walls and furniture (not the floor, the robot's
//     own bodies, or the object);
//   - the robot's bodies push the free object through Bullet's contact solver;
//   - a held object is kinematic and follows the gripper tip.
#pragma once

#include <array>
#include <memory>
#include <span>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/scene.hpp"

namespace aif {

struct ArmGeometry;  // world/robot_geometry.hpp: only referred to here

struct RayFan;  // observation.hpp

struct ObjectPose {
  double x = 0.0, y = 0.0, z = 0.0;
  double yaw = 0.0;  // rotation about z (rad)
};

class World {
 public:
  // `object_start` is the (jittered) start position of the object's centre on the floor.
  World(const Scene& scene, const Config& config, Vec2 object_start);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Casts one horizontal ray per entry of `relative_angles` (rad, relative to pose.theta) from
  // the robot centre at the sensor height; writes the hit distance, or `range` when nothing is
  // hit, into `ranges_out` (same size). Sees walls and furniture only.
  // The rays point along pose.theta + angle (world.fan_by_rotation false), or along the
  // angle's direction turned by the heading (true: see cast_fan()).
  void cast_rays(const Pose2& pose, std::span<const double> relative_angles, double range,
                 std::span<double> ranges_out) const;
  // The same rays for a fan whose cos and sin are known (make_ray_fan): with
  // world.fan_by_rotation, each ray's direction is (cos a, sin a) turned by the heading, one
  // sincos for the whole fan, as the map update takes it (integrate_scan()).
  void cast_fan(const Pose2& pose, const RayFan& fan, double range,
                std::span<double> ranges_out) const;

  // Does the horizontal segment from `from` to `to` at height z (m) meet no wall or furniture?
  // The grasp asks it of the robot centre and the object: the gripper does not reach through.
  bool line_of_sight(Vec2 from, Vec2 to, double z) const;

  // Is the straight motion of the robot from `from` to `to` (positions; headings ignored)
  // blocked by walls or furniture? plant.collision "sweep": a Bullet convex sweep of the
  // robot's footprint (a cylinder of robot.radius); contacts that the motion leaves are not a
  // block, so a robot touching a wall can move away or along it. "ray": the paper's thin ray
  // between the two centres (sec 4.2).
  bool motion_blocked(const Pose2& from, const Pose2& to) const;
  // The same check, with where the motion first meets the obstacle (a point on its surface)
  // when it is blocked: what a bumper would feel.
  struct MotionCheck {
    bool blocked = false;
    Vec2 contact;
  };
  MotionCheck check_motion(const Pose2& from, const Pose2& to) const;

  // Repositions the robot's kinematic bodies: base at `pose`, arm extension (m, 0 = retracted),
  // inner gap between the fingers (m). A held object is moved with the tip.
  void set_robot(const Pose2& pose, double arm_extension, double finger_gap);
  // Moves the robot's bodies without sweeping through the space between (a kidnapping): no
  // velocity is derived from the jump, so nothing on the way is pushed.
  void teleport_robot(const Pose2& pose, double arm_extension, double finger_gap);

  // Advances the dynamics by one control step (world.dt, in world.substeps substeps).
  void step_physics();

  ObjectPose object_pose() const;
  bool object_held() const;
  // Makes the object kinematic and slaves it to the gripper tip (sec 12).
  void hold_object();
  // Makes the object dynamic again where it is, at rest.
  void release_object();
  // Moves the free object (at rest) to a new floor position (used by fault injection).
  void teleport_object(Vec2 position);

  const ArmGeometry& arm() const;

 private:
  // The n rays of cast_rays() and cast_fan(), ray i along the unit vector direction(i).
  template <class Direction>
  void cast_along(const Pose2& pose, std::size_t n, double range, std::span<double> ranges_out,
                  Direction&& direction) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aif
