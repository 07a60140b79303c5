// Commitment (sec 10), progress monitor and escape (sec 11), grasp trigger and capture
// geometry (sec 12), post-pickup (sec 12).
#include <gtest/gtest.h>

#include "evaluation_with.hpp"

#include "planner/commitment.hpp"
#include "routines/escape.hpp"
#include "routines/grasp.hpp"
#include "routines/motion_helpers.hpp"
#include "routines/post_pickup.hpp"
#include "routines/progress_monitor.hpp"
#include "world/robot_geometry.hpp"

namespace aif {
namespace {

using testing::eval_with;

TEST(Commitment, KeepsForFourStepsWithinMargin) {
  CommitmentConfig cfg;  // 4 steps, margin 0.15
  CommitmentState st;
  EXPECT_EQ(commit(st, eval_with({1.0, 2.0}, {0, 0}), cfg).reason, CommitmentReason::kNew);
  EXPECT_EQ(st.current, 0);
  // Candidate 1 now best but only by 0.1 < margin: keep 0 for the rest of the 4 steps.
  for (int k = 0; k < 3; ++k) {
    const CommitmentDecision d = commit(st, eval_with({1.0, 0.9}, {0, 0}), cfg);
    EXPECT_EQ(d.primitive, 0);
    EXPECT_EQ(d.reason, CommitmentReason::kKept);
  }
  // Commitment over: the new best is taken.
  const CommitmentDecision d = commit(st, eval_with({1.0, 0.9}, {0, 0}), cfg);
  EXPECT_EQ(d.primitive, 1);
  EXPECT_EQ(d.reason, CommitmentReason::kNew);
}

TEST(Commitment, SwitchesWhenClearlyBetterOrUnsafe) {
  CommitmentConfig cfg;
  CommitmentState st;
  commit(st, eval_with({1.0, 2.0}, {0, 0}), cfg);
  const CommitmentDecision better = commit(st, eval_with({1.0, 0.8}, {0, 0}), cfg);
  EXPECT_EQ(better.primitive, 1);  // 0.2 > margin
  EXPECT_EQ(better.reason, CommitmentReason::kBetter);
  // Current (1) becomes unsafe (a voice vetoes it) though within margin of the best.
  const CommitmentDecision unsafe = commit(st, eval_with({0.75, 0.8}, {0, 1}), cfg);
  EXPECT_EQ(unsafe.primitive, 0);
  EXPECT_EQ(unsafe.reason, CommitmentReason::kUnsafe);
}

TEST(ProgressMonitor, CountsNoProgressAndTouch) {
  EscapeConfig cfg;
  ProgressMonitor m;
  update_progress(m, cfg, 3.0, false);  // first sample: nothing to compare
  EXPECT_EQ(m.no_progress, 0);
  update_progress(m, cfg, 2.98, false);  // dr = 0.02 < 0.03
  EXPECT_EQ(m.no_progress, 1);
  update_progress(m, cfg, 2.98, true);  // no progress + touch (2)
  EXPECT_EQ(m.no_progress, 4);
  update_progress(m, cfg, 2.90, false);  // progress 0.08: pays back 1
  EXPECT_EQ(m.no_progress, 3);
  update_progress(m, cfg, 2.80, false, true);  // progress, but blocked: -1 + 2
  EXPECT_EQ(m.no_progress, 4);
}

TEST(ProgressMonitor, EscapeTrigger) {
  EscapeConfig cfg;  // 60 and 0.5 m
  ProgressMonitor m;
  m.no_progress = 59;
  EXPECT_FALSE(escape_triggered(m, cfg, 0.3, false));
  m.no_progress = 60;
  EXPECT_TRUE(escape_triggered(m, cfg, 0.3, false));
  EXPECT_FALSE(escape_triggered(m, cfg, 0.6, false));  // stuck, but nothing near: not trapped
  EXPECT_TRUE(escape_triggered(m, cfg, 0.6, true));    // ... unless the plant blocked us
  cfg.blocked_is_contact = false;
  EXPECT_FALSE(escape_triggered(m, cfg, 0.6, true));
}

TEST(Escape, ReversePivotToOpenSideAdvance) {
  EscapeConfig cfg;
  cfg.reverse_steps = 2;
  cfg.pivot_steps = 3;
  cfg.advance_steps = 1;
  const std::vector<double> angles{-0.5, 0.0, 0.5};
  const std::vector<double> ranges{0.4, 1.0, 3.0};  // open on the left
  EscapeRoutine e;
  start_escape(e);
  std::vector<Command> cmds;
  while (e.active()) cmds.push_back(escape_step(e, cfg, angles, ranges));
  ASSERT_EQ(cmds.size(), 6u);
  EXPECT_DOUBLE_EQ(cmds[0].v, -0.6);
  EXPECT_DOUBLE_EQ(cmds[1].v, -0.6);
  for (int k = 2; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(cmds[k].v, 0.0);
    EXPECT_DOUBLE_EQ(cmds[k].omega, 0.95);  // left = positive
  }
  EXPECT_DOUBLE_EQ(cmds[5].v, 0.6);
  EXPECT_EQ(more_open_side(angles, std::vector<double>{3.0, 1.0, 0.4}), -1.0);
}

TEST(Grasp, TriggerGeometry) {
  GraspConfig cfg;  // 0.42 m, +/- 40 deg
  EXPECT_TRUE(grasp_in_reach(cfg, 0.41, deg_to_rad(39.0)));
  EXPECT_TRUE(grasp_in_reach(cfg, 0.41, deg_to_rad(-39.0)));
  EXPECT_FALSE(grasp_in_reach(cfg, 0.43, 0.0));
  EXPECT_FALSE(grasp_in_reach(cfg, 0.30, deg_to_rad(41.0)));
}

TEST(Grasp, CaptureNeedsObjectBetweenFingers) {
  GraspConfig cfg;
  RobotConfig robot;
  ArmGeometry arm;
  const Pose2 pose{1.0, 1.0, kPi / 2};  // facing +y
  const double ext = 0.05;
  const double tip = tip_forward(robot, arm, ext);  // 0.2 + 0.04 + 0.05 = 0.29
  EXPECT_NEAR(tip, 0.29, 1e-12);
  // Object exactly tip_offset ahead of the tip, centred: captured.
  EXPECT_TRUE(object_between_fingers(pose, {1.0, 1.0 + tip + 0.03}, 0.08, ext, robot, arm, cfg));
  // Off to the side by more than (0.20 - 0.08) / 2 = 0.06: missed.
  EXPECT_FALSE(object_between_fingers(pose, {1.07, 1.0 + tip + 0.03}, 0.08, ext, robot, arm, cfg));
  // Too far ahead (beyond capture depth 0.07): missed.
  EXPECT_FALSE(object_between_fingers(pose, {1.0, 1.0 + tip + 0.03 + 0.08}, 0.08, ext, robot, arm, cfg));
}

// A whole grasp of an object straight ahead at 0.36 m from a robot at rest: the event of the
// close stage; `extension_after_reach` gets the arm's extension when the reach stage ends.
GraspEvent whole_grasp(const Config& cfg, GraspRoutine& g, bool in_sight, int& steps,
                       double& extension_after_reach) {
  ArmGeometry arm;
  start_grasp(g);
  const PlanarState s{1.0, 1.0, 0.0, 0.0, 0.0};
  GraspEvent closing = GraspEvent::kNone;
  steps = 0;
  while (g.active()) {
    const GraspStepResult r = grasp_step(g, cfg, arm, s, cfg.model.initial, {1.36, 1.0}, in_sight);
    if (r.event == GraspEvent::kCaptured || r.event == GraspEvent::kMissed) closing = r.event;
    if (++steps == cfg.grasp.reach_steps) extension_after_reach = g.arm_extension;
  }
  return closing;
}

TEST(Grasp, PhasesRunReachCloseRetract) {
  Config cfg;
  GraspRoutine g = make_grasp_routine(cfg.grasp), blocked = g;
  int steps = 0;
  double reached = 0.0;
  EXPECT_EQ(whole_grasp(cfg, g, true, steps, reached), GraspEvent::kCaptured);
  // Extended so that the object sits tip_offset ahead of the tip: 0.36 - 0.24 - 0.03.
  EXPECT_NEAR(reached, 0.09, 1e-12);
  EXPECT_EQ(steps, cfg.grasp.reach_steps + cfg.grasp.close_steps + cfg.grasp.retract_steps);
  EXPECT_NEAR(g.arm_extension, 0.0, 1e-12);
  EXPECT_NEAR(g.finger_gap, cfg.object.size, 1e-12);
  // The same object with a wall between: nothing is captured through it.
  EXPECT_EQ(whole_grasp(cfg, blocked, false, steps, reached), GraspEvent::kMissed);
  EXPECT_EQ(blocked.cooldown, cfg.grasp.retry_cooldown);
}

TEST(Grasp, ReachHoldsTheArmBackUntilTheObjectIsCentred) {
  Config cfg;
  ArmGeometry arm;
  GraspRoutine g = make_grasp_routine(cfg.grasp);
  start_grasp(g);
  // 0.05 m to the left of the axis (tolerance 0.03): turn toward it (omega_cmd > 0), arm stays in.
  const PlanarState s{1.0, 1.0, 0.0, 0.0, 0.0};
  const GraspStepResult r = grasp_step(g, cfg, arm, s, cfg.model.initial, {1.36, 1.05});
  EXPECT_GT(r.command.omega, 0.0);
  EXPECT_EQ(g.arm_extension, 0.0);
  // Never centred (the state is frozen here): the phase gives up after reach_max_steps.
  int steps = 1;
  while (g.stage == GraspStage::kReach) {
    grasp_step(g, cfg, arm, s, cfg.model.initial, {1.36, 1.05});
    ++steps;
  }
  EXPECT_EQ(steps, cfg.grasp.reach_max_steps);
}

TEST(Grasp, ReachExtendsAtMostTheArmRatePerStep) {
  Config cfg;
  ArmGeometry arm;
  GraspRoutine g = make_grasp_routine(cfg.grasp);
  start_grasp(g);
  const PlanarState s{1.0, 1.0, 0.0, 0.0, 0.0};
  // Needs 0.20 m of arm (0.47 - 0.24 - 0.03); the rate is 0.30 / 6 = 0.05 m per step.
  grasp_step(g, cfg, arm, s, cfg.model.initial, {1.47, 1.0});
  EXPECT_NEAR(g.arm_extension, 0.05, 1e-12);
  grasp_step(g, cfg, arm, s, cfg.model.initial, {1.47, 1.0});
  EXPECT_NEAR(g.arm_extension, 0.10, 1e-12);
}

TEST(Grasp, ReachDrivesTheBaseWhereTheArmCannotReach) {
  Config cfg;
  ArmGeometry arm;
  const MotionParams m = cfg.model.initial;
  const PlanarState s{1.0, 1.0, 0.0, 0.0, 0.0};
  {
    // 0.74 ahead: 0.74 - 0.24 - 0.03 = 0.47 of arm wanted, 0.30 available; the base is to close
    // 0.17 m over reach_steps (6 x 1/30 s): v_target = 0.85 m/s, v_cmd = 0.85 / b_v (no turn).
    GraspRoutine g = make_grasp_routine(cfg.grasp);
    start_grasp(g);
    const GraspStepResult r = grasp_step(g, cfg, arm, s, m, {1.74, 1.0});
    EXPECT_NEAR(r.command.v, 0.85 / m.b_v, 1e-9);
  }
  {
    // Pressed against the body, 0.22 ahead: 0.05 m too close even with the arm in; back off.
    GraspRoutine g = make_grasp_routine(cfg.grasp);
    start_grasp(g);
    const GraspStepResult r = grasp_step(g, cfg, arm, s, m, {1.22, 1.0});
    EXPECT_NEAR(r.command.v, -0.25 / m.b_v, 1e-9);
  }
}

TEST(MotionHelpers, BrakeAndTurnInvertTheModel) {
  const MotionParams m{0.82, 1.05, 0.76, 1.35, 0.18};
  // v_cmd = -0.82 * 0.5 / 1.05 makes v_hat = 0.
  EXPECT_NEAR(brake_v_command(m, 0.5, 0.0, 0.2, 1.0), -0.82 * 0.5 / 1.05, 1e-12);
  EXPECT_DOUBLE_EQ(brake_v_command(m, 5.0, 0.0, 0.2, 1.0), -1.0);  // clipped
  // Turn 0.1 rad in 2 steps of 0.1 s: omega_hat = 0.5 -> (0.5 - 0.76*0.2) / 1.35.
  EXPECT_NEAR(turn_omega_command(m, 0.2, 0.1, 2, 0.1, 1.2), (0.5 - 0.152) / 1.35, 1e-12);
}

TEST(PostPickup, ReversePivotUntilFacingHomeSettle) {
  Config cfg;
  cfg.post_pickup.reverse_steps = 2;
  cfg.post_pickup.settle_steps = 2;
  const MotionParams m = cfg.model.initial;  // (0.82, 1.05, 0.76, 1.35, 0.18)
  const PlanarState rest{1.0, 1.0, 0.0, 0.0, 0.0};
  PostPickupRoutine r;
  start_post_pickup(r);
  EXPECT_DOUBLE_EQ(post_pickup_step(r, cfg, rest, m, 2.0).v, -0.6);
  EXPECT_DOUBLE_EQ(post_pickup_step(r, cfg, rest, m, 2.0).v, -0.6);
  // Home on the right, far: the model's inverse asks for -2 / (3 / 30) = -20 rad/s, clipped to
  // the pivot's -0.95.
  EXPECT_DOUBLE_EQ(post_pickup_step(r, cfg, rest, m, -2.0).omega, -0.95);
  // Home 0.1 rad to the left but still turning at 4 rad/s: the coast, 4 / 30 * 0.76 / 0.24 =
  // 0.42 rad, is over the 20 deg (0.349 rad) tolerance, so keep pivoting: omega_cmd =
  // (0.1 / 0.1 - 0.76 * 4) / 1.35 = -1.51, clipped to -0.95; v_cmd brakes the reverse motion.
  const PlanarState turning{1.0, 1.0, 0.0, -1.0, 4.0};
  const Command u = post_pickup_step(r, cfg, turning, m, 0.1);
  EXPECT_EQ(r.stage, PostPickupStage::kPivot);
  EXPECT_DOUBLE_EQ(u.omega, -0.95);
  EXPECT_NEAR(u.v, 0.82 * 1.0 / (1.05 * (1.0 - 0.18 * 0.95)), 1e-12);
  // At 3 rad/s the coast is 0.317 rad: facing home, settle forward.
  const PlanarState slower{1.0, 1.0, 0.0, 0.0, 3.0};
  EXPECT_DOUBLE_EQ(post_pickup_step(r, cfg, slower, m, 0.1).v, 0.5);
  EXPECT_TRUE(r.active());
  EXPECT_DOUBLE_EQ(post_pickup_step(r, cfg, slower, m, 0.1).v, 0.5);
  EXPECT_FALSE(r.active());
}

}  // namespace
}  // namespace aif
