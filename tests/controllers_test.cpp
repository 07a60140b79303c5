// The baselines' decision rules and stepping by an outside controller.
#include <gtest/gtest.h>

#include "controllers/reactive.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"

namespace aif {
namespace {

Observation clear_view(const SensingConfig& s, double bearing, double distance) {
  Observation o;
  o.ranges.assign(static_cast<size_t>(s.rays), s.range);
  o.goal_bearing = bearing;
  o.goal_distance = distance;
  return o;
}

TEST(Reactive, DrivesStraightAtAVisibleGoal) {
  const Config c;
  const RayFan fan = make_ray_fan(c.sensing);
  const Command u = reactive_command(c.controller, c.sensing, fan, clear_view(c.sensing, 0.0, 3.0));
  EXPECT_NEAR(u.omega, 0.0, 1e-12);  // the middle ray points at the goal
  EXPECT_NEAR(u.v, c.controller.reactive_max_v, 1e-12);
}

TEST(Reactive, TurnsOnTheSpotTowardAGoalBehind) {
  const Config c;
  const RayFan fan = make_ray_fan(c.sensing);
  const Command u = reactive_command(c.controller, c.sensing, fan, clear_view(c.sensing, -2.0, 3.0));
  EXPECT_DOUBLE_EQ(u.v, 0.0);
  EXPECT_LT(u.omega, 0.0);
}

TEST(Reactive, SteersAroundAnObstacleAhead) {
  const Config c;
  const RayFan fan = make_ray_fan(c.sensing);
  Observation o = clear_view(c.sensing, 0.0, 3.0);
  for (size_t i = 0; i < o.ranges.size(); ++i)
    if (fan.angles[i] <= 0.3) o.ranges[i] = 0.3;  // blocked ahead and to the right
  const Command u = reactive_command(c.controller, c.sensing, fan, o);
  EXPECT_GT(u.omega, 0.0);       // steers left
  EXPECT_DOUBLE_EQ(u.v, 0.0);    // and stops: the way straight ahead is 0.3 m
}

TEST(Episode, StepWithAppliesThePlantEquations) {
  const Config c;
  Episode e(c, default_scene(), 4);
  const PlanarState s0 = e.plant_state();
  const StepRecord& r = e.step_with({1.0, 0.5});
  ASSERT_FALSE(r.blocked);
  EXPECT_EQ(r.policy, "external");
  const PlanarState s1 = e.plant_state();
  // From rest: v = 1.10 * 1.0 * (1 - 0.16 * 0.5), omega = 1.45 * 0.5 (eqs 1-3).
  EXPECT_NEAR(s1.v, 1.10 * 0.92, 1e-12);
  EXPECT_NEAR(s1.omega, 0.725, 1e-12);
  EXPECT_NEAR(s1.x, s0.x + s1.v * std::cos(s0.theta) * c.world.dt, 1e-12);
  EXPECT_NEAR(s1.y, s0.y + s1.v * std::sin(s0.theta) * c.world.dt, 1e-12);
  // Commands are clipped like every other.
  e.step_with({5.0, -9.0});
  EXPECT_DOUBLE_EQ(e.plant_state().omega, 0.82 * 0.725 + 1.45 * -1.2);
}

TEST(Episode, StepPrimitiveByName) {
  const Config c;
  Episode e(c, default_scene(), 4);
  const StepRecord& r = e.step_primitive("pivot_left");
  EXPECT_EQ(r.policy, "pivot_left");
  EXPECT_DOUBLE_EQ(r.command.omega, 0.95);
  EXPECT_THROW(e.step_primitive("moonwalk"), InputError);
}

TEST(Episode, BaselinesRunAndAreDeterministic) {
  for (const ControllerKind kind : {ControllerKind::kReactive, ControllerKind::kRandom}) {
    Config c;
    c.controller.kind = kind;
    c.task.max_steps = 400;
    auto trace = [&] {
      Episode e(c, default_scene(), 9);
      e.run();
      return e.summary().path_length_m;
    };
    const double a = trace();
    EXPECT_GT(a, 0.0) << to_string(kind);
    EXPECT_EQ(a, trace()) << to_string(kind);
  }
}

}  // namespace
}  // namespace aif
