// Plant equations (1)-(10), values computed by hand (see comments).
#include <gtest/gtest.h>

#include "aif/plant.hpp"

namespace aif {
namespace {

const MotionParams kPlant{0.86, 1.10, 0.82, 1.45, 0.16};

TEST(Plant, TurnDragEq1) {
  EXPECT_DOUBLE_EQ(turn_drag(0.5, 0.16, 0.2), 0.92);   // 1 - 0.16 * 0.5
  EXPECT_DOUBLE_EQ(turn_drag(-0.5, 0.16, 0.2), 0.92);  // |omega_cmd|
  EXPECT_DOUBLE_EQ(turn_drag(6.0, 0.16, 0.2), 0.2);    // 1 - 0.96 = 0.04 -> floor 0.2
  EXPECT_DOUBLE_EQ(turn_drag(0.0, 0.16, 0.2), 1.0);
}

TEST(Plant, ClipCommand) {
  const Command u = clip_command({1.7, -3.0}, 1.0, 1.2);
  EXPECT_DOUBLE_EQ(u.v, 1.0);
  EXPECT_DOUBLE_EQ(u.omega, -1.2);
  const Command w = clip_command({-0.3, 0.4}, 1.0, 1.2);
  EXPECT_DOUBLE_EQ(w.v, -0.3);
  EXPECT_DOUBLE_EQ(w.omega, 0.4);
}

TEST(Plant, MotionStepEqs2to6) {
  const PlanarState s{1.0, 2.0, 0.5, 0.4, -0.2};
  const PlanarState n = motion_step(kPlant, s, {0.8, 0.5}, 0.1, 0.2);
  // v' = 0.86*0.4 + 1.10*0.8*0.92 = 0.344 + 0.8096
  EXPECT_NEAR(n.v, 1.1536, 1e-12);
  // w' = 0.82*(-0.2) + 1.45*0.5 = -0.164 + 0.725
  EXPECT_NEAR(n.omega, 0.561, 1e-12);
  // x' = 1 + 1.1536 cos(0.5) 0.1; y' = 2 + 1.1536 sin(0.5) 0.1 (old heading)
  EXPECT_NEAR(n.x, 1.1012379243, 1e-9);
  EXPECT_NEAR(n.y, 2.0553065299, 1e-9);
  // theta' = 0.5 + 0.561 * 0.1
  EXPECT_NEAR(n.theta, 0.5561, 1e-12);
}

TEST(Plant, HeadingWrapsEq6) {
  const PlanarState s{0.0, 0.0, 3.1, 0.0, 0.0};
  const PlanarState n = motion_step(kPlant, s, {0.0, 1.0}, 0.1, 0.2);
  // omega' = 1.45; theta = 3.1 + 0.145 = 3.245 -> 3.245 - 2 pi
  EXPECT_NEAR(n.theta, 3.245 - 2.0 * kPi, 1e-12);
  EXPECT_GE(n.theta, -kPi);
  EXPECT_LT(n.theta, kPi);
}

TEST(Plant, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.25), 0.25);
  EXPECT_NEAR(wrap_angle(2.0 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi - 0.25), kPi - 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), -kPi, 1e-12);  // [-pi, pi)
}

TEST(Plant, BlockedStepEqs7to10) {
  const PlanarState s{1.0, 2.0, 0.5, 0.4, -0.2};
  const PlanarState p = motion_step(kPlant, s, {0.8, 0.5}, 0.1, 0.2);
  const PlanarState b = blocked_step(s, p, -0.25, 0.75);
  EXPECT_DOUBLE_EQ(b.x, 1.0);                    // (7)
  EXPECT_DOUBLE_EQ(b.y, 2.0);                    // (8)
  EXPECT_NEAR(b.v, -0.25 * 1.1536, 1e-12);       // (9) = -0.2884
  EXPECT_NEAR(b.omega, 0.75 * 0.561, 1e-12);     // (10) = 0.42075
  EXPECT_NEAR(b.theta, 0.5561, 1e-12);           // heading keeps its proposed value
}

}  // namespace
}  // namespace aif
