// Integration: the whole loop of sec 14 on the default room.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "aif/config_io.hpp"
#include "aif/episode.hpp"
#include "aif/model.hpp"
#include "aif/outputs.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

TEST(Episode, DefaultSceneSucceedsForAtLeast19Of20Seeds) {
  const Config cfg;
  const Scene scene = default_scene();
  int successes = 0;
  std::string failures;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    Episode e(cfg, scene, seed);
    e.run();
    const EpisodeSummary s = e.summary();
    if (s.success) ++successes;
    else failures += " " + std::to_string(seed) + "(" + s.reason() + ")";
    EXPECT_LE(s.steps, cfg.task.max_steps);
  }
  EXPECT_GE(successes, 19) << "failed seeds:" << failures;
}

TEST(Episode, CalibrationLowersModelError) {
  const Config cfg;
  Episode e(cfg, default_scene(), 7);
  e.calibrate();
  const EpisodeSummary s = e.summary();
  const double before = params_distance(s.model_initial, s.plant);
  const double after = params_distance(s.model_calibrated, s.plant);
  EXPECT_GT(s.calibration.transitions, 0);
  EXPECT_LT(after, 0.5 * before);
  // Calibration leaves the robot where it started.
  EXPECT_DOUBLE_EQ(e.plant_state().x, s.home.x);
  EXPECT_DOUBLE_EQ(e.plant_state().v, 0.0);
}

TEST(Episode, PickupThenReturnHome) {
  const Config cfg;
  Episode e(cfg, default_scene(), 3);
  e.run();
  const EpisodeSummary s = e.summary();
  ASSERT_TRUE(s.success);
  ASSERT_GE(s.pickup_step, 0);
  EXPECT_LT(s.pickup_step, s.home_step);
  EXPECT_TRUE(e.has_object());
  EXPECT_TRUE(e.world().object_held());
  EXPECT_LT(distance({e.plant_state().x, e.plant_state().y}, s.home), cfg.task.goal_radius);
}

// Distance from p to the obstacle's footprint (0 inside).
double distance_to_box(const Obstacle& o, Vec2 p) {
  const double yaw = deg_to_rad(o.yaw_deg), c = std::cos(yaw), s = std::sin(yaw);
  const double dx = p.x - o.center[0], dy = p.y - o.center[1];
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double ex = std::max(0.0, std::abs(lx) - 0.5 * o.size[0]);
  const double ey = std::max(0.0, std::abs(ly) - 0.5 * o.size[1]);
  return std::hypot(ex, ey);
}

TEST(Episode, NoStepEndsInsideAnObstacle) {
  const Config cfg;
  const Scene scene = default_scene();
  for (uint64_t seed = 0; seed < 5; ++seed) {
    Episode e(cfg, scene, seed);
    e.calibrate();
    while (!e.done()) {
      e.step();
      // The footprint sweep keeps the whole disc outside every box, at every step.
      const PlanarState p = e.plant_state();
      for (const Obstacle& o : scene.obstacles)
        ASSERT_GT(distance_to_box(o, {p.x, p.y}), cfg.robot.radius - 1e-3)
            << "seed " << seed << " step " << e.steps_taken();
      ASSERT_GT(p.x, cfg.robot.radius - 1e-3);
      ASSERT_LT(p.x, scene.width - cfg.robot.radius + 1e-3);
      ASSERT_GT(p.y, cfg.robot.radius - 1e-3);
      ASSERT_LT(p.y, scene.height - cfg.robot.radius + 1e-3);
    }
  }
}

// Home just outside a cage of four thin walls round the object, within grasp range of it: the
// gripper must not pick the object up through the wall (scene validation refuses such a room;
// the episode must be safe without it).
TEST(Episode, NoGraspThroughAWall) {
  Config cfg;
  cfg.task.jitter = 0.0;
  cfg.task.max_steps = 400;
  Scene scene;
  scene.home = {3.0, 2.59};  // 0.41 m from the object, the bottom wall between
  scene.object = {3.0, 3.0};
  scene.obstacles = {{{3.0, 3.175}, {0.4, 0.05}, 0.5, 0.0},
                     {{3.0, 2.825}, {0.4, 0.05}, 0.5, 0.0},
                     {{3.175, 3.0}, {0.05, 0.4}, 0.5, 0.0},
                     {{2.825, 3.0}, {0.05, 0.4}, 0.5, 0.0}};
  for (uint64_t seed : {1u, 2u, 3u}) {
    Episode e(cfg, scene, seed);
    e.run();
    EXPECT_EQ(e.summary().pickup_step, -1) << "seed " << seed;
    EXPECT_FALSE(e.summary().success) << "seed " << seed;
  }
}

TEST(Episode, PlaceAtHomeDropsTheObject) {
  Config cfg;
  cfg.task.place_at_home = true;
  Episode e(cfg, default_scene(), 1);
  e.run();
  const EpisodeSummary s = e.summary();
  ASSERT_TRUE(s.success);
  ASSERT_TRUE(s.placed_object.has_value());
  EXPECT_FALSE(e.world().object_held());
  EXPECT_NEAR(s.placed_object->z, 0.5 * cfg.object.size, 0.01);  // resting on the floor
  EXPECT_LT(distance({s.placed_object->x, s.placed_object->y}, s.home), 1.0);
}

TEST(Episode, SameSeedSameTrajectoryDifferentSeedDifferent) {
  const Config cfg;
  auto trace = [&](uint64_t seed) {
    Episode e(cfg, default_scene(), seed);
    e.calibrate();
    std::string out;
    while (!e.done()) append_steps_csv_row(out, e.step(), e.planner());
    return out;
  };
  EXPECT_EQ(trace(11), trace(11));
  EXPECT_NE(trace(11), trace(12));
}

using aif::testing::slurp;

TEST(CliDeterminism, TwoRunsWithOneSeedWriteIdenticalFiles) {
  namespace fs = std::filesystem;
  const fs::path base =
      fs::temp_directory_path() / ("aif_cli_determinism." + std::to_string(::getpid()));
  fs::remove_all(base);
  for (const char* d : {"a", "b"}) {
    const std::string cmd = std::string(AIF_CLI_PATH) + " run --seed 5 --quiet --log-candidates --out " +
                            (base / d).string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  for (const char* f : {"steps.csv", "candidates.csv", "map.pgm", "uncertainty.pgm", "visits.pgm"}) {
    const std::string a = slurp((base / "a" / f).string()), b = slurp((base / "b" / f).string());
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
  // summary.json too, but for its two wall-clock fields.
  auto summary = [&](const char* d) {
    auto j = nlohmann::ordered_json::parse(slurp((base / d / "summary.json").string()));
    j.erase("wall_time_s");
    j.erase("steps_per_second");
    return j.dump();
  };
  EXPECT_EQ(summary("a"), summary("b"));
  const std::string header = slurp((base / "a" / "steps.csv").string()).substr(0, 300);
  EXPECT_EQ(header.rfind(
                "step,t,phase,x,y,theta,v,omega,v_cmd,omega_cmd,blocked,policy,has_object,goal_x,"
                "goal_y,goal_dist,goal_bearing,min_ray,touch,J_goal,J_safety,J_epistemic,"
                "J_efficiency,J_memory,J_total,a_v,b_v,a_w,b_w,d_turn",
                0),
            0u);
  fs::remove_all(base);
}

}  // namespace
}  // namespace aif
