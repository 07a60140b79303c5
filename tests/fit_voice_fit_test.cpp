// A whole behaviour fit: a known-coefficient synthetic sample recovered within its intervals;
// argmin choices detected as separated, with the region of ratios consistent with them; a
// voice that never varies flagged; held-out agreement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "aif/fit/voice_fit.hpp"

namespace aif::fit {
namespace {

// The fit of the small hand-made samples: their configured weights, no held-out folds.
VoiceFit fit_without_folds(const Decisions& d, std::vector<double> configured) {
  FitOptions o;
  o.configured = std::move(configured);
  o.folds = 0;
  return fit_voices(d, o);
}

// A portable uniform in [0, 1) (splitmix64), so the sample is the same on every library.
struct Uniform {
  uint64_t s;
  double operator()() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

// `n` decisions of 9 candidates over 3 voices (scores uniform in [0, 1)), each choice drawn from
// the logit with coefficients b, or its argmin.
Decisions synthetic(const std::vector<double>& b, size_t n, bool argmin, uint64_t seed = 7) {
  Uniform u{seed};
  Decisions d({"goal", "safety", "memory"});
  std::vector<double> rows(9 * 3), p(9);
  for (size_t i = 0; i < n; ++i) {
    double total = 0.0, best = 1e300;
    size_t best_c = 0;
    for (size_t c = 0; c < 9; ++c) {
      double s = 0.0;
      for (size_t k = 0; k < 3; ++k) s += b[k] * (rows[c * 3 + k] = u());
      total += (p[c] = std::exp(-s));
      if (s < best) best = s, best_c = c;
    }
    size_t chosen = best_c;
    if (!argmin) {
      double r = u() * total;
      for (chosen = 0; chosen + 1 < 9 && (r -= p[chosen]) > 0.0; ++chosen) {}
    }
    d.add(rows.data(), 9, chosen, static_cast<int>(i / 20));  // 20 decisions an episode
  }
  return d;
}

TEST(VoiceFit, RecoversKnownCoefficientsWithinTheirIntervals) {
  // b = beta w with beta = 2 and w = (1, 3, 0.5) (the goal's weight 1 the reference).
  const Decisions d = synthetic({2.0, 6.0, 1.0}, 3000, false);
  FitOptions o;
  o.configured = {1.0, 9.0, 9.0};  // only the reference's configured weight matters
  const VoiceFit f = fit_voices(d, o);
  ASSERT_EQ(f.outcome, VoiceFit::Outcome::kEstimated);
  ASSERT_EQ(f.parameters.size(), 4u);
  EXPECT_TRUE(f.parameters[0].fixed);
  const double truth[] = {1.0, 3.0, 0.5, 2.0};
  for (size_t p = 1; p < 4; ++p) {
    const ParameterEstimate& e = f.parameters[p];
    SCOPED_TRACE(e.name);
    EXPECT_LT(std::fabs(e.estimate - truth[p]), 2.0 * e.se);
    EXPECT_LT(e.wald_lower, truth[p]);
    EXPECT_GT(e.wald_upper, truth[p]);
    ASSERT_TRUE(e.has_profile && e.profile.lower_bounded && e.profile.upper_bounded);
    EXPECT_LT(e.profile.lower, e.estimate);
    EXPECT_GT(e.profile.upper, e.estimate);
    // In a sample this size the profile and Wald intervals nearly agree.
    EXPECT_NEAR(e.profile.upper - e.profile.lower, e.wald_upper - e.wald_lower, 0.2 * (e.wald_upper - e.wald_lower));
  }
  EXPECT_EQ(f.parameters[3].name, "precision");
  EXPECT_GT(f.mcfadden_r2, 0.0);
  EXPECT_LT(f.log_likelihood, 0.0);
  EXPECT_NEAR(f.null_log_likelihood, -3000 * std::log(9.0), 1e-9);
  EXPECT_NEAR(f.aic, 2 * 3 - 2 * f.log_likelihood, 1e-9);
  EXPECT_NEAR(f.bic, 3 * std::log(3000.0) - 2 * f.log_likelihood, 1e-9);
  EXPECT_EQ(f.held_out.folds, 5);
  EXPECT_EQ(f.held_out.decisions, 3000u);
  EXPECT_TRUE(f.held_out.log_likelihood_defined);
  EXPECT_GT(f.held_out.mean_log_likelihood, -std::log(9.0));  // better than chance
  // The coefficients b_k themselves: near the truth within their standard errors; and since
  // beta = b_goal / w_goal with w_goal fixed at 1, the precision's delta-method standard error
  // is b_goal's own.
  ASSERT_EQ(f.coefficients.size(), 3u);
  ASSERT_EQ(f.coefficient_se.size(), 3u);
  const double b[] = {2.0, 6.0, 1.0};
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_GT(f.coefficient_se[k], 0.0) << k;
    EXPECT_LT(std::fabs(f.coefficients[k] - b[k]), 3.0 * f.coefficient_se[k]) << k;
  }
  EXPECT_NEAR(f.coefficient_se[0], f.parameters[3].se, 1e-9 * f.parameters[3].se);
}

TEST(VoiceFit, ArgminChoicesAreSeparatedAndTheirRatioRegionHoldsTheTruth) {
  const Decisions d = synthetic({1.0, 3.0, 0.5}, 400, true);
  FitOptions o;
  o.configured = {1.0, 1.0, 1.0};
  const VoiceFit f = fit_voices(d, o);
  ASSERT_EQ(f.outcome, VoiceFit::Outcome::kSeparated);
  EXPECT_GT(f.separation.margin, 0.0);
  const ParameterEstimate& safety = f.parameters[1];
  ASSERT_TRUE(safety.region.lower_bounded && safety.region.upper_bounded);
  EXPECT_LT(safety.region.lower, 3.0);
  EXPECT_GT(safety.region.upper, 3.0);
  EXPECT_LT(f.parameters[2].region.lower, 0.5);
  EXPECT_GT(f.parameters[2].region.upper, 0.5);
  EXPECT_FALSE(f.parameters[3].region.upper_bounded);  // the precision: no finite estimate
  EXPECT_DOUBLE_EQ(f.log_likelihood, 0.0);             // the supremum: every choice certain
  EXPECT_DOUBLE_EQ(f.held_out.agreement, 1.0);
  EXPECT_FALSE(f.held_out.log_likelihood_defined);
}

TEST(VoiceFit, RatioRegionByHand) {
  // Chosen (0, 1) over (1, 0): b_0 - b_1 >= 0, so b_1 / b_0 <= 1; chosen (0, 0) over (-1, 4):
  // -b_0 + 4 b_1 >= 0, so b_1 / b_0 >= 1/4. Reference weight 2:
  // the other weight lies in [0.5, 2].
  Decisions d({"goal", "safety"});
  const double first[] = {0.0, 1.0, 1.0, 0.0};
  const double second[] = {0.0, 0.0, -1.0, 4.0};
  d.add(first, 2, 0, 0);
  d.add(second, 2, 0, 1);
  const VoiceFit f = fit_without_folds(d, {2.0, 1.0});
  ASSERT_EQ(f.outcome, VoiceFit::Outcome::kSeparated);
  EXPECT_NEAR(f.parameters[1].region.lower, 0.5, 1e-9);
  EXPECT_NEAR(f.parameters[1].region.upper, 2.0, 1e-9);
}

TEST(VoiceFit, TheRatioRegionHoldsEveryComparisonNotOnlyTheFirstOnes) {
  // 200 decisions: loose bounds 0.1 <= b_1 / b_0 <= 2 everywhere, the binding ones (1/4 and 1) in
  // decisions 100 and 199 only, which the linear programs' first working set leaves out.
  Decisions d({"goal", "safety"});
  const double loose_upper[] = {0.0, 0.0, 1.0, -0.5};  // b_0 - 0.5 b_1 >= 0
  const double loose_lower[] = {0.0, 0.0, -1.0, 10.0};  // -b_0 + 10 b_1 >= 0
  const double upper[] = {0.0, 0.0, 1.0, -1.0};
  const double lower[] = {0.0, 0.0, -1.0, 4.0};
  for (int i = 0; i < 200; ++i)
    d.add(i == 199 ? upper : i == 100 ? lower : i % 2 ? loose_upper : loose_lower, 2, 0, i);
  const VoiceFit f = fit_without_folds(d, {1.0, 1.0});
  ASSERT_EQ(f.outcome, VoiceFit::Outcome::kSeparated);
  EXPECT_NEAR(f.parameters[1].region.lower, 0.25, 1e-9);
  EXPECT_NEAR(f.parameters[1].region.upper, 1.0, 1e-9);
}

TEST(VoiceFit, AnUnboundedRatioIsSaidSo) {
  // (0, 1) over (1, 0): b_1 / b_0 <= 1; (0, 0) over (1, 0): b_0 >= 0; nothing bounds it below.
  Decisions d({"goal", "safety"});
  const double first[] = {0.0, 1.0, 1.0, 0.0};
  const double second[] = {0.0, 0.0, 1.0, 0.0};
  d.add(first, 2, 0, 0);
  d.add(second, 2, 0, 1);
  const VoiceFit f = fit_without_folds(d, {1.0, 1.0});
  ASSERT_EQ(f.outcome, VoiceFit::Outcome::kSeparated);
  EXPECT_TRUE(f.parameters[1].region.upper_bounded);
  EXPECT_NEAR(f.parameters[1].region.upper, 1.0, 1e-9);
  EXPECT_FALSE(f.parameters[1].region.lower_bounded);
}

TEST(VoiceFit, QuasiSeparationHasNoFiniteEstimate) {
  // Voice a always favours the choice (x_a = 1); voice b once for, once against: no b makes every
  // choice strict, yet the likelihood rises without end as b_a grows.
  Decisions d({"a", "b"});
  const double r1[] = {0.0, 0.0, 1.0, 1.0};
  const double r2[] = {0.0, 0.0, 1.0, -1.0};
  const double r3[] = {0.0, 0.0, 0.0, 1.0};
  const double r4[] = {0.0, 0.0, 0.0, -1.0};
  d.add(r1, 2, 0, 0);
  d.add(r2, 2, 0, 1);
  d.add(r3, 2, 0, 2);
  d.add(r4, 2, 0, 3);
  FitOptions o;
  o.reference = "a";
  o.configured = {1.0, 1.0};
  o.folds = 0;
  const VoiceFit f = fit_voices(d, o);
  EXPECT_EQ(f.outcome, VoiceFit::Outcome::kUnbounded);
}

TEST(VoiceFit, AVoiceThatNeverVariesIsNotIdentifiable) {
  Decisions base = synthetic({2.0, 6.0, 1.0}, 300, false);
  Decisions d({"goal", "safety", "memory", "constant"});
  std::vector<double> rows;
  for (size_t n = 0; n < base.size(); ++n) {
    rows.clear();
    for (size_t c = 0; c < base.candidates(n); ++c) {
      rows.insert(rows.end(), base.row(n, c), base.row(n, c) + 3);
      rows.push_back(static_cast<double>(n));  // the same for every candidate of a decision
    }
    d.add(rows.data(), base.candidates(n), base.chosen(n), base.episode(n));
  }
  FitOptions o;
  o.configured = {1.0, 1.0, 1.0, 1.0};
  o.profiles = false;
  const VoiceFit f = fit_voices(d, o);
  ASSERT_EQ(f.not_identifiable.size(), 1u);
  EXPECT_EQ(f.not_identifiable[0], "constant");
  EXPECT_EQ(f.voices.size(), 3u);
  EXPECT_EQ(f.outcome, VoiceFit::Outcome::kEstimated);
}

}  // namespace
}  // namespace aif::fit
