// One behaviour fit: which weights and precision explain a set of decisions, how sure we are,
// and how well the fitted model predicts held-out episodes. Voices that never vary across the
// candidates of any decision are left out as not identifiable; data that separate perfectly get
// no estimate of the precision but the region of weight ratios consistent with every choice.
#pragma once

#include <string>
#include <vector>

#include "aif/fit/cross_validation.hpp"
#include "aif/fit/decisions.hpp"
#include "aif/fit/separation.hpp"

namespace aif::fit {

// The 95% points: Wald's interval is the estimate +- kZ95 se; the profile interval holds the
// values whose deviance is at most kChiSquare95 (chi-square, 1 degree of freedom).
inline constexpr double kZ95 = 1.959963984540054;
inline constexpr double kChiSquare95 = 3.841458820694124;

struct ProfilePoint {
  double value = 0.0;
  double deviance = 0.0;  // 2 (l_max - profile l)
};

struct ProfileInterval {
  double lower = 0.0, upper = 0.0;
  bool lower_bounded = true, upper_bounded = true;  // false: the deviance never reaches 3.84
  // Every point evaluated (the search's, and 1 and 3 se each side of the estimate), by value.
  std::vector<ProfilePoint> curve;
};


struct FitOptions {
  std::string reference = "goal";      // the voice whose weight is fixed (the first voice if absent)
  std::vector<double> configured;      // each voice's configured weight, in the decisions' order
  int folds = 5;
  bool profiles = true;                // profile-likelihood intervals (the costly part)
};

struct ParameterEstimate {
  std::string name;  // the voice's, or "precision"
  bool fixed = false;  // the reference weight
  double estimate = 0.0, se = 0.0;
  double wald_lower = 0.0, wald_upper = 0.0;
  ProfileInterval profile;
  bool has_profile = false;
  // Separated data: the weight's range over the consistent region (no estimate, no se).
  RatioRange region;
};

struct VoiceFit {
  enum class Outcome {
    kEstimated,  // a finite maximum: estimates, standard errors, intervals
    kSeparated,  // some weights make every choice the strict minimum: beta unbounded
    kUnbounded,  // no finite maximum though not every choice is strict (quasi-separation)
    kSingular,   // the fitted voices are collinear: no unique estimate
  };
  Outcome outcome = Outcome::kEstimated;
  std::vector<std::string> voices;            // fitted
  std::vector<std::string> not_identifiable;  // never vary across the candidates of a decision
  std::string reference;
  double reference_weight = 1.0;
  std::vector<ParameterEstimate> parameters;  // the fitted voices' weights, then the precision
  std::vector<double> coefficients;           // b (kEstimated), or the separating direction
  // kEstimated: the standard error of each b_k = beta w_k from the observed information. The
  // coefficients stay defined where the precision is near zero or negative (a controller that
  // ignores or opposes the voices), where the weights, ratios to beta, do not.
  std::vector<double> coefficient_se;
  size_t decisions = 0, episodes = 0;
  double log_likelihood = 0.0, null_log_likelihood = 0.0, mcfadden_r2 = 0.0;
  int parameter_count = 0;  // free coefficients: the fitted voices
  double aic = 0.0, bic = 0.0;
  HeldOut held_out;
  Separation separation;  // checked only when Newton finds no finite maximum
  int iterations = 0;
};

const char* to_string(VoiceFit::Outcome o);

// Throws std::invalid_argument when there are no decisions, when the reference is not among the
// voices or never varies, or its configured weight is not > 0.
VoiceFit fit_voices(const Decisions& d, const FitOptions& options);

}  // namespace aif::fit
