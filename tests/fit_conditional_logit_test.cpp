// The conditional logit's likelihood, gradient and Hessian, and Newton's maximum, against values
// worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/conditional_logit.hpp"
#include "fit/cholesky.hpp"
#include "fit/simplex.hpp"

namespace aif::fit {
namespace {

// One voice, two candidates scoring 0 and 1; `first` decisions chose the first (score 0), `second`
// the other.
Decisions two_candidates(int first, int second) {
  Decisions d({"goal"});
  const double rows[] = {0.0, 1.0};
  for (int i = 0; i < first; ++i) d.add(rows, 2, 0, i);
  for (int i = 0; i < second; ++i) d.add(rows, 2, 1, first + i);
  return d;
}

TEST(ConditionalLogit, TwoDecisionsOfTwoCandidatesByHand) {
  // l(b) = -log(1 + e^-b) - log(1 + e^b); l'(b) = (1 - e^b) / (1 + e^b); l''(b) = -2 e^b / (1 + e^b)^2.
  const Decisions d = two_candidates(1, 1);
  const LogLikelihood at0 = log_likelihood_derivatives(d, {0.0});
  EXPECT_NEAR(at0.value, -2.0 * std::log(2.0), 1e-15);
  EXPECT_NEAR(at0.gradient[0], 0.0, 1e-15);
  EXPECT_NEAR(at0.hessian[0], -0.5, 1e-15);
  const LogLikelihood at1 = log_likelihood_derivatives(d, {1.0});
  EXPECT_NEAR(at1.value, -1.6265233750364456, 1e-14);
  EXPECT_NEAR(at1.gradient[0], -0.46211715726000974, 1e-14);
  EXPECT_NEAR(at1.hessian[0], -0.39322386648296376, 1e-14);
  EXPECT_NEAR(log_likelihood(d, {1.0}), at1.value, 1e-15);
  EXPECT_NEAR(null_log_likelihood(d), -2.0 * std::log(2.0), 1e-15);
  const std::vector<double> p = choice_probabilities(d, 0, {1.0});
  EXPECT_NEAR(p[0], 1.0 / (1.0 + std::exp(-1.0)), 1e-15);
  EXPECT_NEAR(p[1], std::exp(-1.0) / (1.0 + std::exp(-1.0)), 1e-15);
}

TEST(ConditionalLogit, TwoVoicesGradientAndHessianByHand) {
  // One decision, candidates (0, 0) chosen and (1, 2): x = (1, 2), p_other = 1 / (1 + e^(b.x)).
  // At b = (0, 0): p = 1/2, gradient = p x = (0.5, 1), Hessian = -p (1 - p) x x^T.
  Decisions d({"a", "b"});
  const double rows[] = {0.0, 0.0, 1.0, 2.0};
  d.add(rows, 2, 0, 0);
  const LogLikelihood f = log_likelihood_derivatives(d, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(f.gradient[0], 0.5);
  EXPECT_DOUBLE_EQ(f.gradient[1], 1.0);
  EXPECT_DOUBLE_EQ(f.hessian[0], -0.25);
  EXPECT_DOUBLE_EQ(f.hessian[1], -0.5);
  EXPECT_DOUBLE_EQ(f.hessian[2], -0.5);
  EXPECT_DOUBLE_EQ(f.hessian[3], -1.0);
}

TEST(ConditionalLogit, NewtonFindsTheMaximumByHand) {
  // Three of four chose the better candidate: P(better) = 1 / (1 + e^-b) = 3/4 at b = ln 3, and
  // the information there is 4 p (1 - p) = 3/4.
  const Decisions d = two_candidates(3, 1);
  const Maximum m = maximize(d, Subspace::whole(1));
  ASSERT_EQ(m.status, Maximum::Status::kFinite);
  EXPECT_NEAR(m.b[0], std::log(3.0), 1e-9);
  EXPECT_NEAR(m.information[0], 0.75, 1e-9);
  EXPECT_NEAR(m.log_likelihood, -2.249340578475233, 1e-12);
}

TEST(ConditionalLogit, PredictedChoiceIsTheFirstOfEqualMinima) {
  Decisions d({"a"});
  const double rows[] = {2.0, 1.0, 1.0};
  d.add(rows, 3, 2, 0);
  EXPECT_EQ(predicted_choice(d, 0, {1.0}), 1u);
  EXPECT_EQ(predicted_choice(d, 0, {-1.0}), 0u);
}

TEST(ConditionalLogit, AVoiceThatNeverVariesIsSeen) {
  Decisions d({"a", "constant"});
  const double first[] = {0.0, 5.0, 1.0, 5.0};
  const double second[] = {1.0, 7.0, 0.0, 7.0};
  d.add(first, 2, 0, 0);
  d.add(second, 2, 1, 1);
  EXPECT_TRUE(d.varies(0));
  EXPECT_FALSE(d.varies(1));
}

TEST(Cholesky, SolvesAndInvertsByHand) {
  // [[4, 2], [2, 3]] = L L^T with L = [[2, 0], [1, sqrt 2]]; its inverse is [[3, -2], [-2, 4]] / 8.
  std::vector<double> l;
  ASSERT_TRUE(cholesky({4, 2, 2, 3}, 2, l));
  EXPECT_DOUBLE_EQ(l[0], 2.0);
  EXPECT_DOUBLE_EQ(l[2], 1.0);
  EXPECT_DOUBLE_EQ(l[3], std::sqrt(2.0));
  const std::vector<double> inv = cholesky_inverse(l, 2);
  EXPECT_NEAR(inv[0], 3.0 / 8, 1e-15);
  EXPECT_NEAR(inv[1], -2.0 / 8, 1e-15);
  EXPECT_NEAR(inv[3], 4.0 / 8, 1e-15);
  EXPECT_FALSE(cholesky({1, 1, 1, 1}, 2, l));  // singular
}

TEST(Simplex, SolvesASmallProgramByHand) {
  // max x + y s.t. x + 2y <= 4, 3x + y <= 6: the vertex (1.6, 1.2), value 2.8.
  LinearProgram lp;
  lp.variables = 2;
  lp.rows = {{1, 2}, {3, 1}};
  lp.rhs = {4, 6};
  lp.objective = {1, 1};
  const LinearProgramSolution s = solve(lp);
  ASSERT_TRUE(s.bounded);
  EXPECT_NEAR(s.x[0], 1.6, 1e-12);
  EXPECT_NEAR(s.x[1], 1.2, 1e-12);
  EXPECT_NEAR(s.value, 2.8, 1e-12);
  lp.rows = {{1, -1}};
  lp.rhs = {1};
  EXPECT_FALSE(solve(lp).bounded);
}

}  // namespace
}  // namespace aif::fit
