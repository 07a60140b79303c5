// A parameter-recovery study: can `aif fit` be trusted for this agent? Synthetic agents with
// known weights and precision (softmax selection) run episodes; each sample of episodes is
// fitted as `aif fit` fits a folder, and the estimates are compared with the truth: bias, RMSE,
// how often an estimate falls within 10% of the truth, and how often the 95% intervals (profile
// and Wald) cover it, per parameter and sample size.
//
// Every sample is drawn afresh: sample r of size N runs episodes seeded from
// derive_seed(seed, i, kRecoveryStream), i its place in the study, so the study is the same bits
// whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/fit/voice_fit.hpp"
#include "aif/scene.hpp"

namespace aif::fit {

inline constexpr uint64_t kRecoveryStream = 0x7265636f76657279ULL;  // "recovery"

struct RecoveryOptions {
  std::vector<int> sizes = {10, 30, 100, 300};  // episodes per sample
  int repeats = 20;                             // samples per size
  uint64_t seed = 0;
  int jobs = 1;         // threads
  bool profiles = true;  // profile-likelihood intervals (Wald's alone without)
};

// One sample's fit, as the study keeps it.
struct RecoverySample {
  int size = 0, repeat = 0;
  uint64_t seed = 0;           // the sample's run seed
  VoiceFit::Outcome outcome = VoiceFit::Outcome::kEstimated;
  // A finite maximum with every parameter (no voice left out as not identifiable): the samples
  // the cells are made of.
  bool estimated = false;
  size_t decisions = 0;
  double mean_entropy = 0.0;   // of the policy posterior over the fresh decisions (nats)
  std::vector<double> estimate, se, lower, upper, wald_lower, wald_upper;  // per parameter
  std::vector<bool> lower_bounded, upper_bounded;                      // the profile's ends
};

// One parameter at one sample size, over the estimated samples.
struct RecoveryCell {
  std::string parameter;
  int size = 0;
  double truth = 0.0;
  int fits = 0;                  // samples with an estimate
  double bias = 0.0, rmse = 0.0;  // of the estimate, in the parameter's units
  double mean_se = 0.0;          // the mean of the reported Wald standard errors
  int within_10_percent = 0;     // |estimate / truth - 1| <= 0.1
  int profile_covers = 0, wald_covers = 0;
};

struct Recovery {
  std::vector<std::string> parameters;  // the free weights, then "precision"
  std::vector<double> truth;            // their configured values
  std::string reference;                // the voice whose weight is fixed
  double reference_weight = 0.0;
  std::vector<RecoverySample> samples;  // by size, then repeat
  std::vector<RecoveryCell> cells;      // by size, then parameter
};

// Runs the study for an agent whose config selects by softmax with a precision (InputError
// otherwise), in `scene`. `progress(done, total)` is called after each sample (from any thread,
// one call at a time) when given.
Recovery run_recovery(const Config& config, const Scene& scene, const RecoveryOptions& options,
                      const std::function<void(int, int)>& progress = {});

}  // namespace aif::fit
