// The stages of the step (src/episode/stages.hpp) one at a time, on a copy of a fresh
// episode's setup and state: what each changes, with values worked out by hand.
#include <gtest/gtest.h>

#include "aif/episode.hpp"
#include "aif/primitives.hpp"
#include "episode/stages.hpp"

namespace aif {
namespace {

struct Fixture {
  Config config;
  Episode episode{config, default_scene(), 1};
  EpisodeSetup setup = episode.setup();
  EpisodeState state = episode.state();
  World world{setup.scene, setup.config, setup.start.object};
};

TEST(EpisodeStages, CaptureSwitchesTheGoalToHome) {
  Fixture f;
  f.state.commitment = CommitmentState{3, 2};
  update_progress(f.state.progress, f.setup.config.escape, 2.0, false);
  ASSERT_TRUE(f.state.progress.has_last);
  stages::switch_goal(f.state, GraspEvent::kCaptured, 7);
  EXPECT_TRUE(f.state.task.has_object);
  EXPECT_EQ(f.state.summary.pickup_step, 7);
  EXPECT_EQ(f.state.commitment.current, -1);
  EXPECT_FALSE(f.state.progress.has_last);
  EXPECT_FALSE(f.state.post_pickup.active());
  // The task wrapper's goal is home now (sec 13).
  const Vec2 g = stages::current_goal(f.setup, f.state, f.world);
  EXPECT_EQ(g.x, f.setup.start.home.x);
  EXPECT_EQ(g.y, f.setup.start.home.y);
}

TEST(EpisodeStages, FinishedGraspStartsPostPickupOnlyWithTheObject) {
  Fixture f;
  stages::switch_goal(f.state, GraspEvent::kFinished, 3);
  EXPECT_FALSE(f.state.post_pickup.active());  // a miss: back to seeking
  f.state.task.has_object = true;
  stages::switch_goal(f.state, GraspEvent::kFinished, 4);
  EXPECT_TRUE(f.state.post_pickup.active());
  EXPECT_EQ(f.state.summary.pickup_step, -1);  // set by the capture only
}

TEST(EpisodeStages, DoneAtHomeWithTheObjectOrAtTheStepCap) {
  Fixture f;
  // At home (the start position) without the object: not done.
  stages::check_done(f.setup, f.state, 9);
  EXPECT_FALSE(f.state.task.done);
  // With it, 0.39 m from home (radius 0.40): success, this step's row is home_step.
  f.state.task.has_object = true;
  f.state.plant.x = f.setup.start.home.x + 0.39;
  f.state.plant.y = f.setup.start.home.y;
  stages::check_done(f.setup, f.state, 9);
  EXPECT_TRUE(f.state.task.done);
  EXPECT_TRUE(f.state.summary.success);
  EXPECT_EQ(f.state.summary.end, EndReason::kSuccess);
  EXPECT_EQ(f.state.summary.reason(), "success");
  EXPECT_EQ(f.state.summary.home_step, 9);
  EXPECT_EQ(f.state.task.step, 0);  // counting the step is account's

  // Rows 0 .. max_steps - 1: row max_steps - 2 is not the last, row max_steps - 1 is.
  Fixture g;
  const int cap = g.setup.config.task.max_steps;
  stages::check_done(g.setup, g.state, cap - 2);
  EXPECT_FALSE(g.state.task.done);
  stages::check_done(g.setup, g.state, cap - 1);
  EXPECT_TRUE(g.state.task.done);
  EXPECT_FALSE(g.state.summary.success);
  EXPECT_EQ(g.state.summary.end, EndReason::kStepCap);
  EXPECT_EQ(g.state.summary.reason(), "step_cap");
}

TEST(EpisodeStages, AccountCountsTheStepAndMarksItsStart) {
  Fixture f;
  stages::Transition t;
  t.before = PlanarState{1.0, 1.0, 0.0, 0.0, 0.0};
  t.after = PlanarState{1.3, 1.4, 0.0, 0.0, 0.0};  // 0.5 m
  t.blocked = false;
  f.state.summary.path_length_m = 2.0;
  stages::account(f.state, 50, stages::RoutineStarts{false, true}, t);
  EXPECT_EQ(f.state.task.step, 51);
  EXPECT_EQ(f.state.summary.escapes, 1);
  EXPECT_EQ(f.state.summary.grasp_attempts, 0);
  EXPECT_DOUBLE_EQ(f.state.summary.path_length_m, 2.5);
  // Step 50 is on the trace's stride: its mark holds the start, the path before the step and
  // the escape it started.
  ASSERT_EQ(f.state.trace.marks.size(), 1u);
  const MotionTrace::Mark& m = f.state.trace.marks[0];
  EXPECT_EQ(m.step, 50);
  EXPECT_EQ(m.position.x, 1.0);
  EXPECT_EQ(m.path_m, 2.0);
  EXPECT_EQ(m.escapes, 1);
  // A blocked step off the stride: counted, no mark.
  t.after = t.before;
  t.blocked = true;
  stages::account(f.state, 51, stages::RoutineStarts{true, false}, t);
  EXPECT_EQ(f.state.task.step, 52);
  EXPECT_EQ(f.state.summary.blocked_steps, 1);
  EXPECT_EQ(f.state.summary.grasp_attempts, 1);
  EXPECT_EQ(f.state.trace.marks.size(), 1u);
}

TEST(EpisodeStages, RoutinesStartOnlyWhenAllowedAndNotWhileAnotherHolds) {
  Fixture f;
  // Trapped: no progress for longer than the trigger count, an obstacle near.
  f.state.progress.no_progress = f.setup.config.escape.trigger_count + 1;
  f.state.observation.min_range = 0.1;
  EXPECT_FALSE(stages::trigger_routines(f.setup, f.state, f.world, false).escape);
  EXPECT_FALSE(f.state.escape.active());
  f.state.post_pickup.stage = PostPickupStage::kReverse;  // disengaging holds the robot
  EXPECT_FALSE(stages::trigger_routines(f.setup, f.state, f.world, true).escape);
  f.state.post_pickup = PostPickupRoutine{};
  const stages::RoutineStarts started = stages::trigger_routines(f.setup, f.state, f.world, true);
  EXPECT_TRUE(started.escape);
  EXPECT_FALSE(started.grasp);
  EXPECT_TRUE(f.state.escape.active());
  // Counting the start is account's, not the trigger's.
  EXPECT_EQ(f.state.summary.escapes, 0);
  // The running escape acts, flagged as a routine.
  Planner planner(f.setup.config, make_primitives(f.setup.config.primitives));
  const stages::Decision d = stages::decide(f.setup, f.state, f.world, planner, nullptr, true, true);
  EXPECT_TRUE(d.routine);
  EXPECT_FALSE(d.planned);
  // The observer scores no routine's step: a routine's steps are never decisions.
  EXPECT_FALSE(d.observed);
  EXPECT_EQ(d.phase, Phase::kEscape);
}

TEST(EpisodeStages, TheGoalIsTheCueUnlessTheBeliefGivesIt) {
  Fixture f;
  f.state.observation.goal_distance = 4.0;
  const Vec2 g = stages::choose_goal(f.setup, f.state, Vec2{4.5, 4.5});
  EXPECT_EQ(g.x, 4.5);
  EXPECT_EQ(g.y, 4.5);
  EXPECT_EQ(f.state.observation.goal_distance, 4.0);  // the cue stands

  // The object search, seeking, the object seen: the goal is the belief's estimate, and the
  // goal cue is completed from it.
  Config cfg;
  cfg.task.object_known = false;
  Episode e(cfg, default_scene(), 1);
  EpisodeSetup setup = e.setup();
  EpisodeState state = e.state();
  state.search->belief.tracking = true;
  state.search->belief.estimate = Vec2{state.plant.x + 3.0, state.plant.y + 4.0};
  const Vec2 s = stages::choose_goal(setup, state, Vec2{0.0, 0.0});
  EXPECT_EQ(s.x, state.plant.x + 3.0);
  EXPECT_DOUBLE_EQ(state.observation.goal_distance, 5.0);
  EXPECT_EQ(state.search->goal.y, state.plant.y + 4.0);
}

TEST(EpisodeStages, PlantChangeFaultScalesThePlantAtItsStep) {
  Fixture f;
  f.setup.config.faults.plant_change_step = 5;
  f.setup.config.faults.plant_change_a_v = 0.5;
  f.setup.config.faults.plant_change_b_v = 0.25;
  f.state.task.step = 4;
  stages::inject_faults(f.setup, f.state, f.world);
  EXPECT_TRUE(f.state.summary.faults.empty());
  f.state.task.step = 5;
  stages::inject_faults(f.setup, f.state, f.world);
  ASSERT_EQ(f.state.summary.faults.size(), 1u);
  EXPECT_EQ(f.state.summary.faults[0].kind, FaultKind::kPlantChange);
  EXPECT_STREQ(to_string(f.state.summary.faults[0].kind), "plant_change");
  EXPECT_DOUBLE_EQ(f.state.plant_params.a_v, 0.86 * 0.5);
  EXPECT_DOUBLE_EQ(f.state.plant_params.b_v, 1.10 * 0.25);
  EXPECT_DOUBLE_EQ(f.state.summary.plant_final.a_v, 0.43);
}

TEST(EpisodeStages, BlockedStepStaysPutAndDampsTheVelocities) {
  Fixture f;
  // Face a wall 0.05 m away: drive into it.
  f.state.plant = PlanarState{0.26, 3.0, kPi, 1.0, 0.4};
  f.world.set_robot(f.state.plant.pose(), 0.0, f.state.grasp.finger_gap);
  const stages::Transition t = stages::act(f.setup, f.state, f.world, Command{1.0, 0.0},
                                           GraspEvent::kNone);
  EXPECT_TRUE(t.blocked);
  EXPECT_EQ(f.state.plant.x, 0.26);  // eqs (7)-(8)
  // eq (2): v = 0.86 * 1.0 + 1.10 * 1.0 * drag(0) = 1.96; eq (9): -0.25 * 1.96.
  EXPECT_DOUBLE_EQ(f.state.plant.v, -0.25 * 1.96);
  // eq (3): omega = 0.82 * 0.4 = 0.328; eq (10): 0.75 * 0.328.
  EXPECT_DOUBLE_EQ(f.state.plant.omega, 0.75 * 0.328);
  EXPECT_EQ(f.state.task.blocked_direction, 1);
  // Counting is account's: act only moves (or not).
  EXPECT_EQ(f.state.summary.blocked_steps, 0);
  EXPECT_EQ(f.state.task.step, 0);
}

TEST(EpisodeStages, RecordShowsPhaseAndCommitmentAsEnums) {
  Config config;
  Episode e(config, default_scene(), 2);
  const StepRecord& r = e.step();
  EXPECT_EQ(r.phase, Phase::kSeek);
  EXPECT_TRUE(r.planned);
  EXPECT_EQ(r.commitment, CommitmentReason::kNew);
  EXPECT_STREQ(to_string(r.commitment), "new");
  EXPECT_EQ(r.voice_terms.size(), e.planner().voices().size());
  EXPECT_FALSE(r.routine);
  const StepRecord& r2 = e.step_with(Command{0.1, 0.0});
  EXPECT_FALSE(r2.routine);
  EXPECT_FALSE(r2.planned);
  EXPECT_EQ(r2.commitment, CommitmentReason::kNone);
  EXPECT_STREQ(to_string(r2.commitment), "");
  EXPECT_EQ(r2.policy, "external");
  EXPECT_TRUE(r2.voice_terms.empty());
}

}  // namespace
}  // namespace aif

namespace aif {
namespace {

EpisodeSummary failed(int steps, double displacement, double path, int blocked, int escapes) {
  EpisodeSummary s;
  s.end = EndReason::kStepCap;
  s.closest_to_object_m = 2.0;
  s.recent = RecentMotion{steps, displacement, path, blocked, escapes};
  return s;
}

TEST(FailureClasses, EachIsToldApartInOrder) {
  const Config cfg;
  EpisodeSummary ok;
  ok.success = true;
  EXPECT_EQ(stages::classify_failure(ok, cfg), FailureClass::kNone);
  EpisodeSummary error = failed(300, 0.0, 0.0, 0, 0);
  error.end = EndReason::kError;
  error.error = "ValueError";
  EXPECT_EQ(error.reason(), "error: ValueError");
  EXPECT_EQ(stages::classify_failure(error, cfg), FailureClass::kError);
  EpisodeSummary grasp = failed(300, 0.0, 0.0, 200, 5);
  grasp.grasp_attempts = 3;
  grasp.closest_to_object_m = 0.5;  // within 0.42 + 0.1
  EXPECT_EQ(stages::classify_failure(grasp, cfg), FailureClass::kGraspFailed);
  grasp.closest_to_object_m = 0.53;
  EXPECT_NE(stages::classify_failure(grasp, cfg), FailureClass::kGraspFailed);
  EXPECT_EQ(stages::classify_failure(failed(300, 0.1, 1.0, 75, 0), cfg), FailureClass::kStuckBlocked);
  EXPECT_EQ(stages::classify_failure(failed(300, 0.1, 1.0, 74, 2), cfg), FailureClass::kTrapped);
  EXPECT_EQ(stages::classify_failure(failed(300, 1.0, 1.0, 0, 2), cfg), FailureClass::kTimeout);
  EXPECT_EQ(stages::classify_failure(failed(300, 0.4, 2.0, 0, 1), cfg), FailureClass::kOscillating);
  EXPECT_EQ(stages::classify_failure(failed(300, 0.5, 2.0, 0, 1), cfg), FailureClass::kTimeout);
  EXPECT_STREQ(to_string(FailureClass::kStuckBlocked), "stuck_blocked");
  EXPECT_STREQ(to_string(FailureClass::kNone), "");
}

TEST(FailureClasses, AnEpisodeThatRunsOutOfStepsIsClassified) {
  Config cfg;
  cfg.task.max_steps = 420;
  cfg.grasp.range = 0.01;  // the grasp never triggers: the episode cannot succeed
  Episode e(cfg, default_scene(), 3);
  e.run();
  const EpisodeSummary s = e.summary();
  ASSERT_FALSE(s.success);
  EXPECT_NE(s.failure, FailureClass::kNone);
  EXPECT_EQ(s.recent.steps, 320);  // from the mark at step 100, the newest 300 or more back
  EXPECT_GE(s.recent.path_m, s.recent.displacement_m);
}

}  // namespace
}  // namespace aif
