#include "aif/fit/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/eval/runner.hpp"
#include "aif/fit/decision_sources.hpp"
#include "batch/worker_pool.hpp"

namespace aif::fit {

namespace {

// The fresh decisions of `episodes` episodes of the agent, seeded from the sample's run seed as
// aif eval seeds its episodes, and the mean entropy of the posterior over them.
Decisions sample_decisions(const Config& config, const Scene& scene, const std::vector<std::string>& voices,
                           uint64_t run_seed, int episodes, double* mean_entropy) {
  Decisions out(voices);
  double entropy = 0.0;
  for (int i = 0; i < episodes; ++i) {
    Episode episode(config, scene, eval::episode_seed(run_seed, i));
    if (config.calibration.enabled) episode.calibrate();
    const std::string where = "recovery: seed " + std::to_string(run_seed) + ": episode " + std::to_string(i);
    while (!episode.done()) {
      const StepRecord& r = episode.step();
      const size_t before = out.size();
      add_fresh_decision(episode, r, voices, i, where, out);
      if (out.size() > before) entropy += episode.planner().last_evaluation().entropy;
    }
  }
  *mean_entropy = out.empty() ? 0.0 : entropy / static_cast<double>(out.size());
  return out;
}

RecoverySample fit_sample(const Decisions& d, const FitOptions& o, size_t parameters, int size, int repeat,
                          uint64_t seed, double mean_entropy) {
  RecoverySample s;
  s.size = size;
  s.repeat = repeat;
  s.seed = seed;
  s.decisions = d.size();
  s.mean_entropy = mean_entropy;
  const VoiceFit f = fit_voices(d, o);
  s.outcome = f.outcome;
  for (const ParameterEstimate& e : f.parameters) {
    if (e.fixed) continue;
    s.estimate.push_back(e.estimate);
    s.se.push_back(e.se);
    s.wald_lower.push_back(e.wald_lower);
    s.wald_upper.push_back(e.wald_upper);
    s.lower.push_back(e.profile.lower);
    s.upper.push_back(e.profile.upper);
    s.lower_bounded.push_back(e.profile.lower_bounded);
    s.upper_bounded.push_back(e.profile.upper_bounded);
  }
  s.estimated = f.outcome == VoiceFit::Outcome::kEstimated && s.estimate.size() == parameters;
  return s;
}

RecoveryCell summarise(const Recovery& r, size_t p, int size, bool profiles) {
  RecoveryCell c;
  c.parameter = r.parameters[p];
  c.size = size;
  c.truth = r.truth[p];
  double sum = 0.0, squares = 0.0, se_sum = 0.0;
  for (const RecoverySample& s : r.samples) {
    if (s.size != size || !s.estimated) continue;
    const double x = s.estimate[p], error = x - c.truth;
    ++c.fits;
    sum += error;
    squares += error * error;
    se_sum += s.se[p];
    if (std::fabs(x / c.truth - 1.0) <= 0.1) ++c.within_10_percent;
    // An unbounded end (the deviance never reaches 3.84 that side) covers everything that side.
    const bool above_lower = !s.lower_bounded[p] || s.lower[p] <= c.truth;
    const bool below_upper = !s.upper_bounded[p] || c.truth <= s.upper[p];
    if (profiles && above_lower && below_upper) ++c.profile_covers;
    if (s.wald_lower[p] <= c.truth && c.truth <= s.wald_upper[p]) ++c.wald_covers;
  }
  if (c.fits > 0) {
    c.bias = sum / c.fits;
    c.rmse = std::sqrt(squares / c.fits);
    c.mean_se = se_sum / c.fits;
  }
  return c;
}

}  // namespace

Recovery run_recovery(const Config& config, const Scene& scene, const RecoveryOptions& o,
                      const std::function<void(int, int)>& progress) {
  if (config.controller.kind != ControllerKind::kActiveInference)
    throw InputError(std::string("recovery: controller ") + to_string(config.controller.kind) + ": the planner makes no decisions");
  if (config.planner.selection != Selection::kSoftmax || !config.planner.precision)
    throw InputError("recovery: the agent needs planner.selection=softmax and a planner.precision (the truth to recover)");
  if (o.sizes.empty() || o.repeats < 1) throw InputError("recovery: no samples to fit");

  Recovery r;
  const std::vector<std::string> voices = enabled_voices(config);
  FitOptions fit_options;
  fit_options.folds = 0;  // no held-out check: the truth is known
  fit_options.profiles = o.profiles;
  for (const std::string& v : voices) fit_options.configured.push_back(configured_weight(config, v));
  // The reference as aif fit's default: the goal voice's weight, else the first voice's.
  fit_options.reference = std::find(voices.begin(), voices.end(), "goal") != voices.end() ? "goal" : voices.front();
  // The parameters as the fits name them: every voice but the reference, then the precision.
  for (size_t k = 0; k < voices.size(); ++k) {
    if (voices[k] == fit_options.reference) continue;
    r.parameters.push_back(voices[k]);
    r.truth.push_back(fit_options.configured[k]);
  }
  r.parameters.push_back("precision");
  r.truth.push_back(*config.planner.precision);
  r.reference = fit_options.reference;
  r.reference_weight = configured_weight(config, r.reference);

  // The samples, largest first so that no thread is left with a 300-episode sample at the end;
  // each sample's seed follows from its place (size, repeat), not from the order it runs in.
  std::vector<size_t> order(o.sizes.size() * static_cast<size_t>(o.repeats));
  std::iota(order.begin(), order.end(), size_t{0});
  const auto size_of = [&](size_t place) { return o.sizes[place / static_cast<size_t>(o.repeats)]; };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return size_of(a) > size_of(b); });
  r.samples.resize(order.size());
  std::mutex mutex;
  int done = 0;
  batch::WorkerPool pool(std::max(1, o.jobs));
  pool.run(order.size(), [&](size_t t) {
    const size_t place = order[t];
    const uint64_t seed = eval::derive_seed(o.seed, place, kRecoveryStream);
    const int size = size_of(place);
    double entropy = 0.0;
    const Decisions d = sample_decisions(config, scene, voices, seed, size, &entropy);
    if (d.empty())
      throw InputError("recovery: seed " + std::to_string(seed) + ": no fresh decisions in " + std::to_string(size) +
                       " episodes");
    try {
      r.samples[place] = fit_sample(d, fit_options, r.parameters.size(), size,
                                    static_cast<int>(place % static_cast<size_t>(o.repeats)), seed, entropy);
    } catch (const std::invalid_argument& e) {  // e.g. the reference voice never varied
      throw InputError("recovery: seed " + std::to_string(seed) + ": " + e.what());
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(mutex);
      progress(++done, static_cast<int>(order.size()));
    }
  });
  for (const int size : o.sizes)
    for (size_t p = 0; p < r.parameters.size(); ++p) r.cells.push_back(summarise(r, p, size, o.profiles));
  return r;
}

}  // namespace aif::fit
