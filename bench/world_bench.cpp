// The Bullet world's per-step costs: the ray fan (sec 5), the motion check (sec 4.2) and the
// physics step, in the default 6 m x 6 m room with five boxes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "aif/config.hpp"
#include "aif/observation.hpp"
#include "aif/rng.hpp"
#include "aif/scene.hpp"
#include "aif/scene_io.hpp"
#include "aif/world.hpp"

namespace aif {
namespace {

// Free robot positions on a 0.25 m grid (clear of walls and boxes by the robot radius).
std::vector<Pose2> free_poses(const Scene& scene, double radius) {
  std::vector<Pose2> poses;
  int k = 0;
  for (double x = radius + 0.05; x < scene.width - radius; x += 0.25) {
    for (double y = radius + 0.05; y < scene.height - radius; y += 0.25) {
      bool free = true;
      for (const Obstacle& o : scene.obstacles) free = free && !obstacle_contains(o, {x, y}, radius);
      if (free) poses.push_back({x, y, 0.7 * k++});
    }
  }
  return poses;
}


// One observation: 17 rays over 90 deg, 4 m.
void BM_Rays17(benchmark::State& state) {
  const Config c;
  const Scene scene = default_scene();
  const World world(scene, c, {scene.object[0], scene.object[1]});
  const std::vector<Pose2> poses = free_poses(scene, c.robot.radius);
  const RayFan fan = make_ray_fan(c.sensing);  // as the episode casts them
  std::vector<double> ranges(fan.angles.size());
  size_t k = 0;
  for (auto _ : state) {
    world.cast_fan(poses[k++ % poses.size()], fan, c.sensing.range, ranges);
    benchmark::DoNotOptimize(ranges.data());
    benchmark::ClobberMemory();
  }
  state.counters["poses"] = static_cast<double>(poses.size());
}
BENCHMARK(BM_Rays17);

// One motion check per iteration: from each pose in turn, a step of 0.02-0.26 m in a heading
// that turns 0.3 rad per check; "blocked" counts the checks that hit something.
void sweep_from(benchmark::State& state, const World& world, const std::vector<Pose2>& poses) {
  size_t k = 0;
  int blocked = 0;
  for (auto _ : state) {
    const Pose2& a = poses[k % poses.size()];
    const double len = 0.02 + 0.24 * static_cast<double>(k % 13) / 12.0;
    const Pose2 b{a.x + len * std::cos(a.theta + 0.3 * k), a.y + len * std::sin(a.theta + 0.3 * k),
                  a.theta};
    ++k;
    blocked += world.motion_blocked(a, b) ? 1 : 0;
  }
  benchmark::DoNotOptimize(blocked);
  state.counters["blocked"] =
      benchmark::Counter(static_cast<double>(blocked), benchmark::Counter::kAvgIterations);
}

// One motion check of a plant step (up to 0.26 m, the top speed's step) in many directions;
// Arg 0: "sweep" (default), 1: "ray".
void BM_MotionSweep(benchmark::State& state) {
  Config c;
  if (state.range(0) == 1) c.plant.collision = CollisionMode::kRay;
  const Scene scene = default_scene();
  const World world(scene, c, {scene.object[0], scene.object[1]});
  const std::vector<Pose2> poses = free_poses(scene, c.robot.radius);
  sweep_from(state, world, poses);
}
BENCHMARK(BM_MotionSweep)->Arg(0)->Arg(1);

// The same motion checks beside the walls of the largest room (100 m x 100 m, empty): the
// footprint 0.05-0.3 m from a wall, anywhere along it, where every sweep meets a long wall as its
// window (box_window.hpp).
void BM_MotionSweepLargestRoom(benchmark::State& state) {
  const Config c;
  Scene scene;
  scene.width = scene.height = 100.0;
  scene.home = {50.0, 50.0};
  scene.object = {60.0, 60.0};
  const World world(scene, c, {scene.object[0], scene.object[1]});
  std::vector<Pose2> poses;
  int k = 0;
  for (double along = 1.0; along < 99.0; along += 0.25) {
    const double off = c.robot.radius + 0.05 + 0.25 * static_cast<double>(k % 5) / 4.0;
    poses.push_back({along, off, 0.7 * k++});
    poses.push_back({along, 100.0 - off, 0.7 * k++});
    poses.push_back({off, along, 0.7 * k++});
    poses.push_back({100.0 - off, along, 0.7 * k++});
  }
  sweep_from(state, world, poses);
}
BENCHMARK(BM_MotionSweepLargestRoom);

// One control step of physics while the robot drives circles away from the object, which
// sleeps on the floor: the common case.
void BM_StepPhysics(benchmark::State& state) {
  const Config c;
  const Scene scene = default_scene();
  World world(scene, c, {scene.object[0], scene.object[1]});
  for (int i = 0; i < 120; ++i) world.step_physics();  // let the object fall asleep
  Pose2 p{1.0, 1.0, 0.0};
  for (auto _ : state) {
    p.theta += 0.05;
    p.x = 1.2 + 0.4 * std::cos(p.theta);
    p.y = 1.2 + 0.4 * std::sin(p.theta);
    world.set_robot(p, 0.0, c.grasp.finger_open_gap);
    world.step_physics();
  }
  benchmark::DoNotOptimize(world.object_pose());
}
BENCHMARK(BM_StepPhysics);

// One control step while the robot's base pushes the object across the floor (the object
// awake and in contact).
void BM_StepPhysicsPushing(benchmark::State& state) {
  const Config c;
  Scene scene;  // an empty 6 m x 6 m room: long straight pushes
  Pose2 p;
  std::unique_ptr<World> world;
  auto start = [&] {
    world = std::make_unique<World>(scene, c, Vec2{0.85, 3.0});
    p = {0.5, 3.0, kPi};  // reversing, so that the base (not the gripper) pushes
    world->set_robot(p, 0.0, c.grasp.finger_open_gap);
  };
  start();
  for (auto _ : state) {
    p.x += 0.02;
    if (p.x > 5.0) {
      state.PauseTiming();
      start();
      state.ResumeTiming();
    }
    world->set_robot(p, 0.0, c.grasp.finger_open_gap);
    world->step_physics();
  }
  benchmark::DoNotOptimize(world->object_pose());
}
BENCHMARK(BM_StepPhysicsPushing);


// validate_scene on the most boxes a scene may hold (SceneLimits::kMaxObstacles): stacked in one
// place (Arg 0) and spread over a 40 m room (Arg 1), the scenes of the test
// SceneIo.AThousandBoxesValidate. The reachability search dominates the spread room.
void BM_ValidateScene(benchmark::State& state) {
  Scene scene;
  if (state.range(0) == 0) {
    scene.obstacles.assign(SceneLimits::kMaxObstacles, Obstacle{{3.0, 3.0}, {0.5, 0.5}, 0.6, 0.0});
  } else {
    Rng rng(5);
    scene.width = scene.height = 40.0;
    scene.object = {39.0, 39.0};
    while (scene.obstacles.size() < static_cast<size_t>(SceneLimits::kMaxObstacles))
      scene.obstacles.push_back(Obstacle{{rng.uniform(2.0, 38.0), rng.uniform(2.0, 38.0)},
                                              {rng.uniform(0.1, 0.6), rng.uniform(0.1, 0.6)}, 0.6,
                                              rng.uniform(-90.0, 90.0)});
  }
  const Config config;
  for (auto _ : state) validate_scene(scene, config, "many.yaml");
}
BENCHMARK(BM_ValidateScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aif
