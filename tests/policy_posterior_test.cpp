// The policy posterior q = softmax(-beta * J) (src/planner/policy_posterior.hpp), the draw from
// it, and how selection composes with commitment (sec 10). Values by hand.
#include <gtest/gtest.h>

#include "evaluation_with.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "planner/commitment.hpp"
#include "aif/rng.hpp"
#include "planner/policy_posterior.hpp"
#include "infinity.hpp"

namespace aif {
namespace {

using aif::testing::kInf;

TEST(PolicyPosterior, TwoCandidatesOneJouleApart) {
  // J = (1, 2), beta = 1: S = 1 + e^-1 = 1.3678794411714423; q = (1/S, e^-1/S);
  // ln q = (-ln S, -1 - ln S); H = -(q0 ln q0 + q1 ln q1).
  std::vector<double> log_q, q;
  const double h = policy_posterior({1.0, 2.0}, 1.0, log_q, q);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_NEAR(q[0], 0.7310585786300049, 1e-15);
  EXPECT_NEAR(q[1], 0.2689414213699951, 1e-15);
  EXPECT_NEAR(log_q[0], -0.31326168751822286, 1e-15);
  EXPECT_NEAR(log_q[1], -1.3132616875182228, 1e-15);
  EXPECT_NEAR(h, 0.5822031088882179, 1e-15);
}

TEST(PolicyPosterior, PrecisionScalesTheGap) {
  // J = (5, 5 + ln 3 / 2), beta = 2: the odds are e^(2 * ln 3 / 2) = 3, q = (3/4, 1/4), whatever
  // the common offset 5.
  std::vector<double> log_q, q;
  const double h = policy_posterior({5.0, 5.0 + std::log(3.0) / 2.0}, 2.0, log_q, q);
  EXPECT_NEAR(q[0], 0.75, 1e-15);
  EXPECT_NEAR(q[1], 0.25, 1e-15);
  // H = -(3/4 ln 3/4 + 1/4 ln 1/4) = ln 4 - (3/4) ln 3
  EXPECT_NEAR(h, std::log(4.0) - 0.75 * std::log(3.0), 1e-15);
}

TEST(PolicyPosterior, EqualScoresAreUniform) {
  std::vector<double> log_q, q;
  const double h = policy_posterior({0.3, 0.3, 0.3}, 7.0, log_q, q);
  for (double x : q) EXPECT_DOUBLE_EQ(x, 1.0 / 3.0);
  for (double x : log_q) EXPECT_NEAR(x, -std::log(3.0), 1e-15);
  EXPECT_NEAR(h, std::log(3.0), 1e-15);
}

TEST(PolicyPosterior, InfiniteTotalsGetNothingAndNoneFiniteIsUniform) {
  std::vector<double> log_q, q;
  // The planner's +inf (a NaN or overflowing score) is never drawn: the rest is (1, 2) above.
  const double h = policy_posterior({kInf, 1.0, 2.0}, 1.0, log_q, q);
  EXPECT_EQ(q[0], 0.0);
  EXPECT_EQ(log_q[0], -kInf);
  EXPECT_NEAR(q[1], 0.7310585786300049, 1e-15);
  EXPECT_NEAR(h, 0.5822031088882179, 1e-15);
  const double h_all = policy_posterior({kInf, kInf}, 1.0, log_q, q);
  EXPECT_EQ(q[0], 0.5);
  EXPECT_EQ(q[1], 0.5);
  EXPECT_NEAR(h_all, std::log(2.0), 1e-15);
}

TEST(PolicyPosterior, LogQStaysExactWhereQUnderflows) {
  // beta * gap = 1000: e^-1000 underflows to 0, but ln q1 = -1000 - ln(1 + e^-1000) = -1000.
  std::vector<double> log_q, q;
  const double h = policy_posterior({0.0, 1.0}, 1000.0, log_q, q);
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(log_q[0], 0.0);
  EXPECT_EQ(log_q[1], -1000.0);
  EXPECT_EQ(h, 0.0);
}

TEST(PolicyPosterior, SampleInvertsTheCumulativeSumInCandidateOrder) {
  const std::vector<double> q{0.25, 0.5, 0.25};
  EXPECT_EQ(sample_policy(q, 0.0), 0);
  EXPECT_EQ(sample_policy(q, 0.2499), 0);
  EXPECT_EQ(sample_policy(q, 0.25), 1);  // the first k with q_0 + ... + q_k > u
  EXPECT_EQ(sample_policy(q, 0.7499), 1);
  EXPECT_EQ(sample_policy(q, 0.75), 2);
  EXPECT_EQ(sample_policy(q, 0.9999999999999999), 2);
  // Candidates with q = 0 are never drawn, also where rounding leaves the sum below u.
  EXPECT_EQ(sample_policy({0.0, 1.0, 0.0}, 0.0), 1);
  EXPECT_EQ(sample_policy({0.0, 1.0, 0.0}, 0.9999999999999999), 1);
  EXPECT_EQ(sample_policy({0.3, 0.3, 0.3, 0.0}, 0.95), 2);  // sum 0.9 <= u: the last possible
}

TEST(PolicyPosterior, DrawsFollowQ) {
  // 200,000 draws on a fixed stream: each frequency within 5 standard errors of q.
  std::vector<double> log_q, q;
  policy_posterior({0.0, 0.5, 1.0, 3.0}, 1.5, log_q, q);
  std::vector<int> counts(q.size(), 0);
  Rng rng(12345);
  const int n = 200000;
  for (int i = 0; i < n; ++i) ++counts[static_cast<size_t>(sample_policy(q, rng.uniform01()))];
  for (size_t k = 0; k < q.size(); ++k) {
    const double se = std::sqrt(q[k] * (1.0 - q[k]) / n);
    EXPECT_NEAR(static_cast<double>(counts[k]) / n, q[k], 5.0 * se) << "candidate " << k;
  }
}

using testing::eval_with;

TEST(SelectionWithCommitment, TheProposalIsWeighedAgainstTheCurrentPrimitive) {
  CommitmentConfig cfg;  // 4 steps, margin 0.15
  CommitmentState st;
  const Evaluation e = eval_with({1.0, 2.0, 1.9, 0.5}, {0, 0, 0, 0});
  // No commitment yet: the proposal is taken, even when it is not the argmin (3).
  CommitmentDecision d = commit(st, e, cfg, 1);
  EXPECT_EQ(d.primitive, 1);
  EXPECT_EQ(d.reason, CommitmentReason::kNew);
  // A proposal only 0.1 better than the current (2.0): kept.
  d = commit(st, e, cfg, 2);
  EXPECT_EQ(d.primitive, 1);
  EXPECT_EQ(d.reason, CommitmentReason::kKept);
  // A proposal 1.0 better: taken.
  d = commit(st, e, cfg, 0);
  EXPECT_EQ(d.primitive, 0);
  EXPECT_EQ(d.reason, CommitmentReason::kBetter);
  // The current one vetoed: a different proposal is taken though its total is higher.
  d = commit(st, eval_with({1.0, 2.0, 1.9, 0.5}, {1, 0, 0, 0}), cfg, 2);
  EXPECT_EQ(d.primitive, 2);
  EXPECT_EQ(d.reason, CommitmentReason::kUnsafe);
  // The argmin form is the proposal e.best.
  CommitmentState a, b;
  EXPECT_EQ(commit(a, e, cfg).primitive, commit(b, e, cfg, e.best).primitive);
  EXPECT_EQ(commit(a, e, cfg).primitive, 3);
}

}  // namespace
}  // namespace aif
