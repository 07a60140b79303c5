// The task of include/aif/batch/collect_return.hpp: the reward's terms by hand, the routine
// flag from the phase, the observation of an episode, and the batch's memory check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "batch/batch_memory.hpp"
#include "aif/batch/collect_return.hpp"
#include "aif/error.hpp"
#include "aif/math.hpp"

namespace aif {
namespace {

TEST(CollectReturnTask, RewardTermsByHand) {
  const RewardWeights w{2.0, 5.0, 10.0, 0.25};
  // 2 * (3.0 - 2.5) = 1.0
  EXPECT_DOUBLE_EQ(task_reward(w, 3.0, 2.5, false, false, false), 1.0);
  // Moving away: 2 * (1.0 - 1.5) = -1.0, and blocked: -1.25
  EXPECT_DOUBLE_EQ(task_reward(w, 1.0, 1.5, false, false, true), -1.25);
  // The pickup step: 2 * 0.25 + 5 = 5.5
  EXPECT_DOUBLE_EQ(task_reward(w, 0.5, 0.25, true, false, false), 5.5);
  // The success step, blocked too: 2 * 0 + 10 - 0.25 = 9.75
  EXPECT_DOUBLE_EQ(task_reward(w, 0.2, 0.2, false, true, true), 9.75);
  // The defaults: progress 1, pickup 5, home 10, blocked 0.1.
  EXPECT_DOUBLE_EQ(task_reward(RewardWeights{}, 4.0, 3.0, true, true, true), 1.0 + 5.0 + 10.0 - 0.1);
}

TEST(CollectReturnTask, RoutineIsTheRoutinesPhases) {
  // Over whole episodes the record's flag is set exactly on the steps of the routines' phases.
  int routine_steps = 0;
  for (uint64_t seed : {0, 3}) {
    Episode e(Config{}, default_scene(), seed);
    e.calibrate();
    while (!e.done()) {
      const StepRecord& r = e.step();
      const bool routine_phase =
          r.phase == Phase::kGrasp || r.phase == Phase::kPostPickup || r.phase == Phase::kEscape;
      EXPECT_EQ(r.routine, routine_phase) << "seed " << seed << " step " << r.step << " " << to_string(r.phase);
      routine_steps += r.routine;
    }
  }
  EXPECT_GT(routine_steps, 20);
}

TEST(CollectReturnTask, ObservationOfAnEpisode) {
  const Config config;
  const Episode e(config, default_scene(), 3);
  const TaskObservation o = observe_task(e);
  const PlanarState& s = e.plant_state();
  const Vec2 goal = e.goal();
  EXPECT_DOUBLE_EQ(o.goal_distance, std::hypot(goal.x - s.x, goal.y - s.y));
  EXPECT_DOUBLE_EQ(o.goal_bearing, wrap_angle(std::atan2(goal.y - s.y, goal.x - s.x) - s.theta));
  EXPECT_GE(o.goal_bearing, -kPi);
  EXPECT_LT(o.goal_bearing, kPi);
  EXPECT_EQ(o.has_object, 0);
  EXPECT_EQ(o.v, s.v);
  EXPECT_EQ(o.omega, s.omega);
}

TEST(CollectReturnTask, StepResultFollowsTheEpisode) {
  Config config;
  config.task.max_steps = 2;
  Episode e(config, default_scene(), 3);
  const RewardWeights w{2.0, 5.0, 10.0, 0.25};
  const TaskStepStart start = task_step_start(e);
  const StepRecord& r = e.step_with(Command{0.3, 0.0}, false);
  const TaskStepResult t = task_step_result(w, start, e, r);
  const double after = std::hypot(start.goal.x - e.plant_state().x, start.goal.y - e.plant_state().y);
  EXPECT_DOUBLE_EQ(t.reward, 2.0 * (start.distance - after) - (r.blocked ? 0.25 : 0.0));
  EXPECT_FALSE(t.terminated);
  EXPECT_FALSE(t.truncated);
  EXPECT_FALSE(t.routine);
  const TaskStepResult last = task_step_result(w, task_step_start(e), e, e.step_with(Command{0.3, 0.0}, false));
  EXPECT_TRUE(last.truncated);  // the step cap
}

TEST(BatchMemory, RefusesWhatTheMachineCannotHold) {
  const Config config;
  const size_t each = episode_heap_bytes(config, default_scene());
  if (each == 0 || physical_memory_bytes() == 0) GTEST_SKIP() << "no heap or memory figure here";
  EXPECT_GT(each, 100u * 1024);  // the belief's grids alone are 162 KiB
  EXPECT_NO_THROW(check_batch_memory(4, config, default_scene()));
  // Twice what would fit: the first probe of a process also counts one-time statics, so a
  // later one measures a little less.
  const size_t too_many = 2 * (physical_memory_bytes() / each) + 1000;
  try {
    check_batch_memory(too_many, config, default_scene());
    FAIL() << "accepted " << too_many << " episodes";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("EpisodeBatch: " + std::to_string(too_many) + " episodes need about ", 0), 0u) << m;
    EXPECT_NE(m.find("KiB each), more than this machine's "), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace aif
