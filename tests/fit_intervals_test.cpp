// The reported parameters (precision and weights relative to the reference), their delta-method
// standard errors and profile-likelihood intervals, against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/intervals.hpp"

namespace aif::fit {
namespace {

TEST(FitIntervals, ParametersAndTheirGradientsByHand) {
  // b = (2, 1), reference voice 0 at weight 4: beta = 2 / 4, w_1 = 4 * 1 / 2.
  const Reference ref{0, 4.0};
  const std::vector<double> b{2.0, 1.0};
  EXPECT_DOUBLE_EQ(parameter_value(b, 2, ref), 0.5);
  EXPECT_DOUBLE_EQ(parameter_value(b, 1, ref), 2.0);
  EXPECT_DOUBLE_EQ(parameter_value(b, 0, ref), 4.0);
  const std::vector<double> g = parameter_gradient(b, 1, ref);  // (-w b_1 / b_0^2, w / b_0)
  EXPECT_DOUBLE_EQ(g[0], -1.0);
  EXPECT_DOUBLE_EQ(g[1], 2.0);
}

TEST(FitIntervals, DeltaMethodStandardErrorByHand) {
  // Information [[4, 1], [1, 2]], inverse [[2, -1], [-1, 4]] / 7; b = (2, 1), reference weight 1:
  // grad w_1 = (-1/4, 1/2), var = (2/16 + 2 * 1/8 + 4/4) / 7 = 1.375 / 7.
  const Reference ref{0, 1.0};
  EXPECT_NEAR(standard_error({2.0, 1.0}, {4, 1, 1, 2}, 1, ref), std::sqrt(1.375 / 7.0), 1e-15);
  // beta = b_0: var = (1/7) * 2.
  EXPECT_NEAR(standard_error({2.0, 1.0}, {4, 1, 1, 2}, 2, ref), std::sqrt(2.0 / 7.0), 1e-15);
}

TEST(FitIntervals, ProfileIntervalOfThePrecisionByHand) {
  // One voice of weight 2, three of four decisions chose the better of scores 0 and 1: b = ln 3,
  // beta = b / 2, se(b) = 1 / sqrt(3/4). The profile of b is l itself (no other coefficient):
  // 2 (l(ln 3) - l(b)) = 3.8415 at b = -0.95649 and 4.10462 (bisection of the formula).
  Decisions d({"goal"});
  const double rows[] = {0.0, 1.0};
  for (int i = 0; i < 3; ++i) d.add(rows, 2, 0, i);
  d.add(rows, 2, 1, 3);
  const Reference ref{0, 2.0};
  const Maximum best = maximize(d, Subspace::whole(1));
  const double se = standard_error(best.b, best.information, 1, ref);
  EXPECT_NEAR(se, 0.5 / std::sqrt(0.75), 1e-8);
  const ProfileInterval p = profile_interval(d, best, 1, ref, se);
  ASSERT_TRUE(p.lower_bounded && p.upper_bounded);
  EXPECT_NEAR(p.lower, -0.9564885638958681 / 2, 1e-4);
  EXPECT_NEAR(p.upper, 4.104623407632897 / 2, 1e-4);
  // The curve is 0 at the estimate and 3.84 at the ends.
  for (const ProfilePoint& q : p.curve)
    if (std::fabs(q.value - std::log(3.0) / 2) < 1e-12) EXPECT_NEAR(q.deviance, 0.0, 1e-12);
}

TEST(FitIntervals, FixingAWeightIsALinearConstraint) {
  // w_1 = 3 with reference weight 1: b_1 = 3 b_0, the one free direction (1, 3).
  const Subspace s = fixing(2, 1, 3.0, Reference{0, 1.0});
  ASSERT_EQ(s.dim(), 1u);
  const std::vector<double> b = s.point({2.0});
  EXPECT_DOUBLE_EQ(b[0], 2.0);
  EXPECT_DOUBLE_EQ(b[1], 6.0);
  // beta = 0.5 with reference weight 4: b_0 = 2, b_1 free.
  const Subspace t = fixing(2, 2, 0.5, Reference{0, 4.0});
  EXPECT_DOUBLE_EQ(t.point({7.0})[0], 2.0);
  EXPECT_DOUBLE_EQ(t.point({7.0})[1], 7.0);
}

}  // namespace
}  // namespace aif::fit
