// The Bullet world (sec 2): static room, free object, kinematic robot bodies, and the two
// queries the plant and the sensor need (rays, sec 5; motion check, sec 4.2).
#include "aif/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "aif/observation.hpp"
#include "world/exact_rays.hpp"
#include "world/flat_bullet_rays.hpp"
#include "world/object_containment.hpp"
#include "world/static_queries.hpp"
#include "world/robot_geometry.hpp"

namespace aif {

namespace {

// Collision groups of our own (bit masks), so that every pair that may interact is explicit.
// Extra distance beyond the robot's reach at which a sleeping object is left alone (m).
constexpr double kIdleMargin = 0.05;
constexpr int kGroupFloor = 1 << 0;
constexpr int kGroupStatic = 1 << 1;  // walls and furniture
constexpr int kGroupObject = 1 << 2;
constexpr int kGroupRobot = 1 << 3;   // base, arm, fingers
constexpr int kGroupQuery = 1 << 4;   // rays and motion sweeps

// Who collides with whom (a pair collides when each group is in the other's mask):
// floor<->object, static<->object, static<->query, object<->robot. The robot's bodies never
// touch the static geometry through the solver; the motion check keeps them apart.
constexpr int kMaskFloor = kGroupObject;
constexpr int kMaskStatic = kGroupObject | kGroupQuery;
constexpr int kMaskObject = kGroupFloor | kGroupStatic | kGroupRobot;
constexpr int kMaskHeldObject = 0;  // a held object is slaved to the tip and touches nothing
constexpr int kMaskRobot = kGroupObject;

// Collision margins (m), ours. Bullet's default (0.04 m) would round a 0.08 m cube into a ball.
// A box's margin rounds its edges with that radius, so the motion sweep lets the footprint come
// margin x (sqrt 2 - 1) = 0.4 mm closer to a box corner than the sharp box allows.
constexpr btScalar kStaticMargin = btScalar(0.001);
constexpr btScalar kObjectMargin = btScalar(0.002);
constexpr btScalar kRobotMargin = btScalar(0.002);

constexpr double kFloorThickness = 1.0;     // (m), ours; its top face is z = 0
constexpr double kFloorOverhang = 1.0;      // floor reaches this far beyond the walls (m), ours
constexpr double kContainSlack = 0.002;      // intrusion into a wall or box that is tolerated (m)
constexpr btScalar kStaticFriction = 1.0f;  // floor, walls, furniture: the combined friction
                                            // (a product in Bullet) is then the object's own
constexpr double kFootprintClearance = 0.01;  // the sweep's straight part is this much shorter at
                                              // the top and the bottom than the body (m), ours
constexpr double kHeldLift = 0.005;  // a held object floats this far above the floor (m), ours
constexpr double kMinMotion = 1e-9;  // translations shorter than this are never blocked (m)
// A sweep hit with normal . direction >= -kLeaveTolerance is a contact being left or slid along.
// GJK's float normals carry a few 1e-6 of noise (a capsule touching a wall and driving exactly
// along it gets n . d ~ -3e-6). Distance is convex along a straight translation, so an accepted
// motion sinks into that obstacle by at most tolerance x length (0.03 mm for a 0.3 m step).
constexpr double kLeaveTolerance = 1e-4;

btVector3 vec(double x, double y, double z) {
  return btVector3(btScalar(x), btScalar(y), btScalar(z));
}

// Bullet's default pools (4096 manifolds and algorithms, several MB) cost ~10 ms of page faults
// per world; this world has a handful of pairs, and the pools fall back to the heap if exceeded.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

// Rotation about z by `yaw`, then translation.
btTransform planar_transform(double x, double y, double z, double yaw) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(vec(x, y, z));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw)));
  return t;
}

btTransform translation(double x, double y, double z) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(vec(x, y, z));
  return t;
}

// Convex sweep result that keeps only contacts the motion runs into: a hit whose normal (from
// the obstacle towards the robot) does not oppose the motion is a contact being left or slid
// along, and does not block. (Bullet's btContinuousConvexCollision already drops contacts it
// sees the motion leave, but only with a float-epsilon threshold.)
class ApproachingHitCallback : public btCollisionWorld::ClosestConvexResultCallback {
 public:
  ApproachingHitCallback(const btVector3& from, const btVector3& to, const btVector3& direction)
      : ClosestConvexResultCallback(from, to), direction_(direction) {}

  btScalar addSingleResult(btCollisionWorld::LocalConvexResult& result,
                           bool normal_in_world_space) override {
    const btVector3 n = normal_in_world_space
                            ? result.m_hitNormalLocal
                            : result.m_hitCollisionObject->getWorldTransform().getBasis() *
                                  result.m_hitNormalLocal;
    if (n.dot(direction_) >= btScalar(-kLeaveTolerance)) return m_closestHitFraction;
    return ClosestConvexResultCallback::addSingleResult(result, normal_in_world_space);
  }

 private:
  btVector3 direction_;
};

// Where the robot's bodies are: the planar pose and the gripper's two degrees of freedom.
struct RobotPlacement {
  Pose2 pose;
  double extension = 0.0;
  double gap = 0.0;
};

RobotPlacement interpolate(const RobotPlacement& a, const RobotPlacement& b, double s) {
  RobotPlacement r;
  r.pose.x = a.pose.x + (b.pose.x - a.pose.x) * s;
  r.pose.y = a.pose.y + (b.pose.y - a.pose.y) * s;
  r.pose.theta = a.pose.theta + wrap_angle(b.pose.theta - a.pose.theta) * s;
  r.extension = a.extension + (b.extension - a.extension) * s;
  r.gap = a.gap + (b.gap - a.gap) * s;
  return r;
}

// A kinematic body of the robot, driven through its motion state so that Bullet derives its
// velocity from one substep to the next and pushes the object accordingly.
struct KinematicPart {
  std::unique_ptr<btCollisionShape> shape;
  btDefaultMotionState motion;
  std::unique_ptr<btRigidBody> body;

  explicit KinematicPart(std::unique_ptr<btCollisionShape> s) : shape(std::move(s)) {
    shape->setMargin(kRobotMargin);
    btRigidBody::btRigidBodyConstructionInfo info(0.0f, &motion, shape.get());
    body = std::make_unique<btRigidBody>(info);
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
  }

  // Moves the body with a velocity (Bullet reads the motion state at the next substep).
  void drive(const btTransform& t) { motion.setWorldTransform(t); }

  // Moves the body without a velocity (first placement).
  void teleport(const btTransform& t) {
    motion.setWorldTransform(t);
    body->setWorldTransform(t);
    body->setInterpolationWorldTransform(t);
  }
};

}  // namespace

struct World::Impl {
  Impl(const Scene& scene, const Config& config, Vec2 object_start);
  ~Impl();

  // Constant model.
  RobotConfig robot;
  ObjectConfig object_config;
  WorldConfig world_config;
  double tip_offset;
  double reach;       // farthest any robot body gets from the base centre (m)
  bool sweep_motion;  // plant.collision == CollisionMode::kSweep
  RayBackend ray_backend;  // world.rays
  ArmGeometry arm;

  // Bullet pipeline; declared before the bodies, which ~Impl removes from the world first.
  btDefaultCollisionConfiguration collision_config{small_pools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};

  // Static room.
  std::vector<std::unique_ptr<btCollisionShape>> static_shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;  // floor first
  std::vector<std::unique_ptr<world_detail::BoxRayProxy>> ray_proxies;
  world_detail::FlatBulletRays flat_rays;     // walls and furniture as triangles (bullet)
  world_detail::StaticQueries ray_targets;    // the same through Bullet's API (bullet-api)
  world_detail::ExactRayTargets exact_rays;   // walls and furniture as boxes (exact)
  world_detail::StaticQueries sweep_targets;  // walls and furniture as boxes
  // The motion check's footprint: a vertical capsule of robot.radius whose straight part spans
  // the body's height less kFootprintClearance at each end. Against floor-standing boxes it acts
  // as the body's cylinder: its round ends reach below the floor, which no query sees, and above
  // the body, where any box also meets the straight part. A capsule rather than a
  // btCylinderShapeZ because GJK works on its core, a segment, and gets exact distances; on the
  // cylinder's curved side float GJK overestimates distances to box edges by up to ~1 mm, and
  // sweeps then end up to 1 mm inside box corners.
  btCapsuleShapeZ footprint;
  double footprint_z;

  // Free object.
  std::unique_ptr<btBoxShape> object_shape;
  std::unique_ptr<btRigidBody> object;
  btVector3 object_inertia;
  bool held = false;
  // Where a free object may be (see object_containment.hpp).
  double room_width, room_height;
  std::vector<Obstacle> furniture;

  // Robot: base, arm (a unit box scaled to the current length), two fingers.
  KinematicPart base;
  KinematicPart arm_part;
  KinematicPart finger_left;
  KinematicPart finger_right;
  double arm_length_applied = -1.0;
  bool robot_placed = false;
  RobotPlacement robot_now;     // where the bodies were at the end of the last step
  RobotPlacement robot_target;  // the latest set_robot
  // Steps that skip Bullet (dynamics_idle) leave the bodies' transforms behind robot_now; the
  // next step that runs Bullet teleports them there first. Nothing else reads them, and a
  // teleport sets all a body's transforms, so placing them once then equals placing them at
  // every idle step. (Their arm's length is applied at once: rescaling a shape rounds.)
  bool bodies_behind = false;

  void add_static_box(double cx, double cy, double z0, double sx, double sy, double sz,
                      double yaw, int group, int mask);
  void place_robot(const RobotPlacement& p, bool teleport);
  double apply_arm_length(const RobotPlacement& p);  // the arm box's scaling; returns the tip
  void place_held_object(const RobotPlacement& p);
  void set_object_transform(const btTransform& t);
  void contain_object();
  bool object_in_static();  // does the free object reach into a wall or a box?
  void readd_object(int mask);
  bool dynamics_idle() const;
  // Fraction of the horizontal segment from -> to at height z to its first wall or furniture
  // hit (1 when none), from the backend world.rays selects.
  double ray_fraction(Vec2 from, Vec2 to, double z) const;
  // The same from the float backends (bullet, bullet-api), which answer bit-identically.
  btScalar bullet_ray_fraction(const btVector3& from, const btVector3& to) const {
    return ray_backend == RayBackend::kBulletApi ? ray_targets.ray_fraction(from, to)
                                                 : flat_rays.ray_fraction(from, to);
  }
};

World::Impl::Impl(const Scene& scene, const Config& config, Vec2 object_start)
    : robot(config.robot),
      object_config(config.object),
      world_config(config.world),
      tip_offset(config.grasp.tip_offset),
      reach(tip_forward(config.robot, ArmGeometry{}, config.grasp.arm_max_extension) +
            ArmGeometry{}.finger_length +
            std::hypot(0.5 * config.grasp.finger_open_gap + ArmGeometry{}.finger_thickness,
                       config.robot.radius)),
      sweep_motion(config.plant.collision == CollisionMode::kSweep),
      ray_backend(config.world.rays),
      footprint(btScalar(config.robot.radius),
                btScalar(std::max(config.robot.height - 2.0 * kFootprintClearance,
                                  0.5 * config.robot.height))),
      footprint_z(0.5 * config.robot.height),
      base(std::make_unique<btCylinderShapeZ>(
          vec(config.robot.radius, config.robot.radius, 0.5 * config.robot.height))),
      arm_part(std::make_unique<btBoxShape>(btVector3(0.5f, 0.5f, 0.5f))),
      finger_left(std::make_unique<btBoxShape>(
          vec(0.5 * arm.finger_length, 0.5 * arm.finger_thickness, 0.5 * arm.finger_height))),
      finger_right(std::make_unique<btBoxShape>(
          vec(0.5 * arm.finger_length, 0.5 * arm.finger_thickness, 0.5 * arm.finger_height))) {
  room_width = scene.width;
  room_height = scene.height;
  furniture = scene.obstacles;
  dynamics.setGravity(vec(0.0, 0.0, -world_config.gravity));
  // Sleeping and static bodies keep their AABBs; only moving bodies are refreshed each substep.
  dynamics.setForceUpdateAllAabbs(false);

  // Floor: a slab whose top face is z = 0, reaching beyond the walls.
  const double t = scene.wall_thickness;
  add_static_box(0.5 * scene.width, 0.5 * scene.height, -kFloorThickness,
                 scene.width + 2.0 * (t + kFloorOverhang),
                 scene.height + 2.0 * (t + kFloorOverhang), kFloorThickness, 0.0, kGroupFloor,
                 kMaskFloor);
  // Walls outside [0, width] x [0, height]; the x-walls also cover the corners.
  const double wh = scene.wall_height;
  const double w = scene.width, h = scene.height;
  add_static_box(0.5 * w, -0.5 * t, 0.0, w + 2.0 * t, t, wh, 0.0, kGroupStatic, kMaskStatic);
  add_static_box(0.5 * w, h + 0.5 * t, 0.0, w + 2.0 * t, t, wh, 0.0, kGroupStatic, kMaskStatic);
  add_static_box(-0.5 * t, 0.5 * h, 0.0, t, h, wh, 0.0, kGroupStatic, kMaskStatic);
  add_static_box(w + 0.5 * t, 0.5 * h, 0.0, t, h, wh, 0.0, kGroupStatic, kMaskStatic);
  // Furniture.
  for (const Obstacle& o : scene.obstacles) {
    add_static_box(o.center[0], o.center[1], 0.0, o.size[0], o.size[1], o.height,
                   deg_to_rad(o.yaw_deg), kGroupStatic, kMaskStatic);
  }

  // The free object: a cube resting on the floor.
  const double half = 0.5 * object_config.size;
  object_shape = std::make_unique<btBoxShape>(vec(half, half, half));
  object_shape->setMargin(kObjectMargin);
  const btScalar mass = btScalar(object_config.mass);
  object_inertia = btVector3(0, 0, 0);
  object_shape->calculateLocalInertia(mass, object_inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, object_shape.get(), object_inertia);
  info.m_startWorldTransform = translation(object_start.x, object_start.y, half);
  info.m_friction = btScalar(object_config.friction);
  object = std::make_unique<btRigidBody>(info);
  dynamics.addRigidBody(object.get(), kGroupObject, kMaskObject);
  // At rest on the floor, as it would be after Bullet's 2 s of settling (world.object_starts_asleep):
  // the first touch wakes it (a kinematic robot body in contact activates what it touches).
  if (world_config.object_starts_asleep && !object_in_static()) object->setActivationState(ISLAND_SLEEPING);

  // The robot's bodies wait below the floor until the first set_robot.
  for (KinematicPart* part : {&base, &arm_part, &finger_left, &finger_right}) {
    part->teleport(translation(0.0, 0.0, -10.0));
    dynamics.addRigidBody(part->body.get(), kGroupRobot, kMaskRobot);
  }
}

World::Impl::~Impl() {
  for (KinematicPart* part : {&finger_right, &finger_left, &arm_part, &base})
    dynamics.removeRigidBody(part->body.get());
  dynamics.removeRigidBody(object.get());
  for (auto it = static_bodies.rbegin(); it != static_bodies.rend(); ++it)
    dynamics.removeRigidBody(it->get());
}

void World::Impl::add_static_box(double cx, double cy, double z0, double sx, double sy,
                                 double sz, double yaw, int group, int mask) {
  auto shape = std::make_unique<btBoxShape>(vec(0.5 * sx, 0.5 * sy, 0.5 * sz));
  shape->setMargin(kStaticMargin);
  btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, shape.get());
  info.m_startWorldTransform = planar_transform(cx, cy, z0 + 0.5 * sz, yaw);
  info.m_friction = kStaticFriction;
  auto body = std::make_unique<btRigidBody>(info);
  dynamics.addRigidBody(body.get(), group, mask);
  // The queries see exactly what the query group may hit.
  if (mask & kGroupQuery) {
    sweep_targets.add(body.get());
    if (ray_backend == RayBackend::kExact) {
      exact_rays.add_box(cx, cy, z0, sx, sy, sz, yaw);
    } else {
      ray_proxies.push_back(std::make_unique<world_detail::BoxRayProxy>(*body));
      if (ray_backend == RayBackend::kBulletApi)
        ray_targets.add(&ray_proxies.back()->object);
      else
        flat_rays.add(*ray_proxies.back());
    }
  }
  static_shapes.push_back(std::move(shape));
  static_bodies.push_back(std::move(body));
}

double World::Impl::ray_fraction(Vec2 from, Vec2 to, double z) const {
  if (ray_backend == RayBackend::kExact) return exact_rays.ray_fraction(from, to, z);
  return double(bullet_ray_fraction(vec(from.x, from.y, z), vec(to.x, to.y, z)));
}

void World::Impl::place_robot(const RobotPlacement& p, bool teleport) {
  const Pose2& pose = p.pose;
  // Every part shares the base's heading: its rotation, and the cos and sin that place the
  // parts (to_world's numbers), are computed once for the four.
  const btMatrix3x3 basis = planar_transform(0.0, 0.0, 0.0, pose.theta).getBasis();
  const double cos_t = std::cos(pose.theta), sin_t = std::sin(pose.theta);
  auto part_transform = [&](double fx, double fy, double z) {
    const Vec2 c = to_world(pose, cos_t, sin_t, fx, fy);
    return btTransform(basis, vec(c.x, c.y, z));
  };
  const double tip = apply_arm_length(p);
  const double arm_length = arm_length_applied;
  const double finger_y = 0.5 * p.gap + 0.5 * arm.finger_thickness;
  const double finger_x = tip + 0.5 * arm.finger_length;
  const btTransform tb = part_transform(0.0, 0.0, 0.5 * robot.height);
  const btTransform ta = part_transform(arm.base_x + 0.5 * arm_length, 0.0, arm.z);
  const btTransform tl = part_transform(finger_x, finger_y, arm.z);
  const btTransform tr = part_transform(finger_x, -finger_y, arm.z);
  if (teleport) {
    base.teleport(tb);
    arm_part.teleport(ta);
    finger_left.teleport(tl);
    finger_right.teleport(tr);
  } else {
    base.drive(tb);
    arm_part.drive(ta);
    finger_left.drive(tl);
    finger_right.drive(tr);
  }
}

double World::Impl::apply_arm_length(const RobotPlacement& p) {
  const double tip = tip_forward(robot, arm, p.extension);
  const double arm_length = std::max(tip - arm.base_x, 1e-3);
  if (arm_length != arm_length_applied) {
    arm_part.shape->setLocalScaling(vec(arm_length, arm.width, arm.width));
    arm_length_applied = arm_length;
  }
  return tip;
}

void World::Impl::place_held_object(const RobotPlacement& p) {
  const Vec2 c = held_object_position(p.pose, robot, arm, p.extension, tip_offset);
  set_object_transform(
      planar_transform(c.x, c.y, 0.5 * object_config.size + kHeldLift, p.pose.theta));
}

void World::Impl::contain_object() {
  // A sleeping object has not moved since it was last checked.
  if (held || !object->isActive()) return;
  btTransform t = object->getWorldTransform();
  const btVector3 at = t.getOrigin();
  const Vec2 p{at.x(), at.y()};
  // Only a real intrusion counts (a resting contact sits at the margin, in float).
  const double margin = 0.5 * object_config.size;
  const Vec2 inside = world_detail::contain_point(p, margin - kContainSlack, room_width,
                                                  room_height, furniture);
  if (inside.x == p.x && inside.y == p.y) return;
  const Vec2 q = world_detail::contain_point(p, margin, room_width, room_height, furniture);
  t.setOrigin(btVector3(btScalar(q.x), btScalar(q.y), at.z()));
  set_object_transform(t);
  object->setLinearVelocity(btVector3(0, 0, 0));
  object->setAngularVelocity(btVector3(0, 0, 0));
}

// Asleep, an object reaching into a wall or a box would stay there until something touched it
// (no contact is solved between a sleeping body and a static one, and contain_object skips it);
// such an object starts awake instead, for Bullet and contain_object to push it out as they
// always have. Overlap: a contact deeper than kContainSlack with anything but the floor.
bool World::Impl::object_in_static() {
  struct Probe : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* floor = nullptr;
    bool found = false;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      const bool floor_pair = a->getCollisionObject() == floor || b->getCollisionObject() == floor;
      if (!floor_pair && cp.getDistance() < -btScalar(kContainSlack)) found = true;
      return 0;
    }
  } probe;
  probe.floor = static_bodies.front().get();
  probe.m_collisionFilterGroup = kGroupObject;
  probe.m_collisionFilterMask = kMaskObject & ~kGroupRobot;
  dynamics.contactTest(object.get(), probe);
  return probe.found;
}

void World::Impl::set_object_transform(const btTransform& t) {
  object->setWorldTransform(t);
  object->setInterpolationWorldTransform(t);
  object->setLinearVelocity(btVector3(0, 0, 0));
  object->setAngularVelocity(btVector3(0, 0, 0));
  object->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  object->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  object->clearForces();
}

World::World(const Scene& scene, const Config& config, Vec2 object_start)
    : impl_(std::make_unique<Impl>(scene, config, object_start)) {}

World::~World() = default;

namespace {

// A fan's rays cast together, in chunks whose ends and fractions stay on the stack: end_of(i) is
// ray i's end in the backend's point type, fractions(ends, out) fills each ray's hit fraction,
// and each range is that fraction times `range`.
template <class Point, class Fraction, class EndOf, class Fractions>
void cast_fan_in_chunks(std::size_t n, double range, std::span<double> ranges_out, EndOf&& end_of,
                        Fractions&& fractions) {
  constexpr std::size_t kChunk = 32;
  Point to[kChunk];
  Fraction f[kChunk];
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t m = std::min(kChunk, n - first);
    for (std::size_t i = 0; i < m; ++i) to[i] = end_of(first + i);
    fractions(std::span<const Point>(to, m), std::span<Fraction>(f, m));
    for (std::size_t i = 0; i < m; ++i) ranges_out[first + i] = double(f[i]) * range;
  }
}

}  // namespace

void World::cast_rays(const Pose2& pose, std::span<const double> relative_angles, double range,
                      std::span<double> ranges_out) const {
  const std::size_t n = std::min(relative_angles.size(), ranges_out.size());
  if (impl_->world_config.fan_by_rotation) {
    // The fan's directions as make_ray_fan() forms them, turned as cast_fan() turns them.
    const double ch = std::cos(pose.theta), sh = std::sin(pose.theta);
    cast_along(pose, n, range, ranges_out, [&](std::size_t i) {
      return turn_direction(ch, sh, std::cos(relative_angles[i]), std::sin(relative_angles[i]));
    });
    return;
  }
  cast_along(pose, n, range, ranges_out, [&](std::size_t i) {
    const double a = pose.theta + relative_angles[i];
    return Vec2{std::cos(a), std::sin(a)};
  });
}

void World::cast_fan(const Pose2& pose, const RayFan& fan, double range,
                     std::span<double> ranges_out) const {
  // With fan_by_rotation, one sincos for the fan: each direction turned by the heading, as
  // integrate_scan() turns them, so the rays and the map walk one direction.
  const RayDirections directions(fan, pose.theta, impl_->world_config.fan_by_rotation);
  cast_along(pose, std::min(directions.size(), ranges_out.size()), range, ranges_out, directions);
}

template <class Direction>
void World::cast_along(const Pose2& pose, std::size_t n, double range,
                       std::span<double> ranges_out, Direction&& direction) const {
  const double z = impl_->robot.sensor_height;
  const Vec2 from{pose.x, pose.y};
  if (!(range > 0.0)) {
    std::fill_n(ranges_out.begin(), n, 0.0);
    return;
  }
  const auto end = [&](std::size_t i) {
    const Vec2 u = direction(i);
    return Vec2{pose.x + range * u.x, pose.y + range * u.y};
  };
  if (impl_->ray_backend == RayBackend::kExact) {
    cast_fan_in_chunks<Vec2, double>(
        n, range, ranges_out, [&](std::size_t i) { return end(i); },
        [&](std::span<const Vec2> to, std::span<double> fractions) {
          impl_->exact_rays.fan_fractions(from, to, z, fractions);
        });
    return;
  }
  const btVector3 bullet_from = vec(from.x, from.y, z);
  if (impl_->ray_backend == RayBackend::kBullet) {
    // The fan enters each box's frame once.
    cast_fan_in_chunks<btVector3, btScalar>(
        n, range, ranges_out,
        [&](std::size_t i) {
          const Vec2 e = end(i);
          return vec(e.x, e.y, z);
        },
        [&](std::span<const btVector3> to, std::span<btScalar> fractions) {
          impl_->flat_rays.fan_fractions(bullet_from, to, fractions);
        });
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 to = end(i);
    const btScalar f = impl_->bullet_ray_fraction(bullet_from, vec(to.x, to.y, z));
    ranges_out[i] = double(f) * range;
  }
}

bool World::line_of_sight(Vec2 from, Vec2 to, double z) const {
  return impl_->ray_fraction(from, to, z) >= 1.0;
}

bool World::motion_blocked(const Pose2& from, const Pose2& to) const {
  return check_motion(from, to).blocked;
}

World::MotionCheck World::check_motion(const Pose2& from, const Pose2& to) const {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double length = std::hypot(dx, dy);
  if (length < kMinMotion) return {};
  if (!impl_->sweep_motion) {
    // The paper's thin ray between the two centres (sec 4.2).
    const double f = impl_->ray_fraction({from.x, from.y}, {to.x, to.y},
                                         impl_->robot.sensor_height);
    if (!(f < 1.0)) return {};
    return {true, {from.x + f * dx, from.y + f * dy}};
  }
  const double z = impl_->footprint_z;
  const btTransform a = translation(from.x, from.y, z);
  const btTransform b = translation(to.x, to.y, z);
  ApproachingHitCallback hit(a.getOrigin(), b.getOrigin(), vec(dx / length, dy / length, 0.0));
  impl_->sweep_targets.sweep(impl_->footprint, a, b, hit);
  if (!(hit.hasHit() && hit.m_closestHitFraction < btScalar(1))) return {};
  return {true, {double(hit.m_hitPointWorld.x()), double(hit.m_hitPointWorld.y())}};
}

void World::set_robot(const Pose2& pose, double arm_extension, double finger_gap) {
  Impl& w = *impl_;
  w.robot_target = RobotPlacement{pose, arm_extension, finger_gap};
  if (!w.robot_placed) {
    // First placement: no velocity from the parking spot.
    w.place_robot(w.robot_target, true);
    w.robot_now = w.robot_target;
    w.robot_placed = true;
  }
  if (w.held) w.place_held_object(w.robot_target);
}

// Nothing in the world can move while the object is held (then nothing is dynamic) or asleep
// with every robot body clear of it: Bullet's step would change nothing, so it is skipped.
bool World::Impl::dynamics_idle() const {
  if (!robot_placed) return false;
  if (held) return true;
  if (object->isActive()) return false;
  const btVector3& o = object->getWorldTransform().getOrigin();
  const double clear = reach + object_config.size + kIdleMargin;  // size >= half-diagonal
  for (const RobotPlacement* p : {&robot_now, &robot_target})
    if (std::hypot(double(o.x()) - p->pose.x, double(o.y()) - p->pose.y) < clear) return false;
  return true;
}

void World::teleport_robot(const Pose2& pose, double arm_extension, double finger_gap) {
  Impl& w = *impl_;
  w.robot_target = RobotPlacement{pose, arm_extension, finger_gap};
  w.place_robot(w.robot_target, true);
  w.bodies_behind = false;
  w.robot_now = w.robot_target;
  w.robot_placed = true;
  if (w.held) w.place_held_object(w.robot_target);
}

void World::step_physics() {
  Impl& w = *impl_;
  if (w.dynamics_idle()) {
    // The bodies belong at the target, without a velocity from the skipped motion: they are
    // teleported there when Bullet next runs (bodies_behind).
    w.apply_arm_length(w.robot_target);
    w.bodies_behind = true;
    w.robot_now = w.robot_target;
    return;
  }
  if (w.bodies_behind) {
    w.place_robot(w.robot_now, true);
    w.bodies_behind = false;
  }
  const int n = std::max(1, w.world_config.substeps);
  const btScalar h = btScalar(w.world_config.dt / n);
  // One stepSimulation per substep, with the robot's bodies moved a fraction of the way each
  // time: Bullet derives their velocity per substep and the object is pushed, not tunnelled.
  // (A single stepSimulation(dt, n, dt/n) would move them the whole way in the first substep,
  // and its float clock can drop a substep when dt/n is not exact.)
  for (int i = 0; i < n; ++i) {
    if (w.robot_placed)
      w.place_robot(interpolate(w.robot_now, w.robot_target, double(i + 1) / n), false);
    w.dynamics.stepSimulation(h, 1, h);
    w.contain_object();
  }
  w.robot_now = w.robot_target;
}

ObjectPose World::object_pose() const {
  const btTransform& t = impl_->object->getWorldTransform();
  btScalar yaw, pitch, roll;
  t.getBasis().getEulerZYX(yaw, pitch, roll);
  const btVector3& p = t.getOrigin();
  return ObjectPose{double(p.x()), double(p.y()), double(p.z()), double(yaw)};
}

bool World::object_held() const { return impl_->held; }

void World::Impl::readd_object(int mask) {
  // Re-adding refreshes the broadphase proxy's mask and drops the object's contacts.
  dynamics.removeRigidBody(object.get());
  dynamics.addRigidBody(object.get(), kGroupObject, mask);
}

void World::hold_object() {
  Impl& w = *impl_;
  if (w.held) return;
  btRigidBody& o = *w.object;
  o.setMassProps(0.0f, btVector3(0, 0, 0));  // also sets CF_STATIC_OBJECT
  o.setCollisionFlags(o.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  o.forceActivationState(DISABLE_DEACTIVATION);
  w.held = true;
  w.place_held_object(w.robot_target);
  w.readd_object(kMaskHeldObject);
}

void World::release_object() {
  Impl& w = *impl_;
  if (!w.held) return;
  btRigidBody& o = *w.object;
  o.setCollisionFlags(o.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  o.setMassProps(btScalar(w.object_config.mass), w.object_inertia);  // clears CF_STATIC_OBJECT
  o.updateInertiaTensor();
  w.set_object_transform(o.getWorldTransform());
  o.forceActivationState(ACTIVE_TAG);
  o.setDeactivationTime(0.0f);
  w.held = false;
  // The tip sits inside a held cube (grasp.tip_offset < size / 2); Bullet's split impulse slides
  // the released cube off it (about 1 cm) without giving it a velocity.
  w.readd_object(kMaskObject);
}

void World::teleport_object(Vec2 position) {
  Impl& w = *impl_;
  if (w.held) release_object();
  btRigidBody& o = *w.object;
  const ObjectPose now = object_pose();
  w.set_object_transform(
      planar_transform(position.x, position.y, 0.5 * w.object_config.size, now.yaw));
  // Contacts from the old place are stale.
  w.dynamics.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      o.getBroadphaseHandle(), w.dynamics.getDispatcher());
  o.setDeactivationTime(0.0f);
  w.dynamics.updateSingleAabb(&o);
  // Placed at rest: asleep, as at the start (world.object_starts_asleep), or awake to settle.
  const bool asleep = w.world_config.object_starts_asleep && !w.object_in_static();
  o.forceActivationState(asleep ? ISLAND_SLEEPING : ACTIVE_TAG);
}

const ArmGeometry& World::arm() const { return impl_->arm; }

}  // namespace aif
