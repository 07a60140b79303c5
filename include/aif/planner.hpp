// Policy selection, sec 9: every primitive is rolled forward H steps under the learned model
// from the belief mean, every voice scores every rollout, and J = sum_m w_m J_m. The planner
// knows nothing about any particular voice: it makes the ones config.planner.voices names
// through a VoiceRegistry. All per-candidate, per-voice scores are kept.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/primitives.hpp"
#include "aif/rollout.hpp"
#include "aif/step_profile.hpp"
#include "aif/voice.hpp"
#include "aif/voice_registry.hpp"

namespace aif {

// Scores of one planning step, candidates x voices, row-major (one contiguous block each, so
// the viewer and the Python bindings can show them without copying).
// raw(k, m) = J_m(pi_k); weighted(k, m) = w_m J_m(pi_k) (0 for a disabled voice);
// total[k] = sum_m weighted(k, m), or +inf when that sum is not finite (a NaN or inf from a
// voice must never win the argmin nor be kept by commitment); vetoed[k] = 1 when an enabled
// voice vetoes candidate k (Voice::vetoes of its raw score), which commitment then drops.
struct Evaluation {
  size_t candidates = 0;
  size_t voices = 0;
  std::vector<double> raw_scores;       // candidates * voices
  std::vector<double> weighted_scores;  // candidates * voices
  std::vector<double> total;            // candidates
  std::vector<uint8_t> vetoed;          // candidates: 1 = some enabled voice vetoes it
  int best = 0;  // argmin total (first on ties: the library order decides)
  // The policy posterior q = softmax(-beta * total) at the precision beta = planner.precision
  // (src/planner/policy_posterior.hpp); empty, and the entropy NaN, when no precision is set.
  std::vector<double> q;                // candidates
  std::vector<double> log_q;            // candidates: ln q, exact where q underflows to 0
  double entropy = std::numeric_limits<double>::quiet_NaN();  // -sum q ln q (nats)
  bool has_posterior() const { return !q.empty(); }

  double raw(size_t k, size_t m) const { return raw_scores[k * voices + m]; }
  double weighted(size_t k, size_t m) const { return weighted_scores[k * voices + m]; }
  // One candidate's row.
  const double* raw_row(size_t k) const { return raw_scores.data() + k * voices; }
  const double* weighted_row(size_t k) const { return weighted_scores.data() + k * voices; }
  void resize(size_t k, size_t m) {
    candidates = k;
    voices = m;
    raw_scores.assign(k * m, 0.0);
    weighted_scores.assign(k * m, 0.0);
    total.assign(k, 0.0);
    vetoed.assign(k, 0);
    q.clear();
    log_q.clear();
    entropy = std::numeric_limits<double>::quiet_NaN();
  }
};

class Planner {
 public:
  // The voices are those config.planner.voices lists, in that order (the order of the sum),
  // each made by `registry` from `config`. An unknown or repeated name throws InputError
  // "config: planner.voices: ...".
  Planner(const Config& config, std::vector<Primitive> primitives,
          const VoiceRegistry& registry = builtin_voices());

  // Adding a voice changes the evaluation's shape. The last evaluation's buffers are kept
  // (frozen) for the planner's lifetime rather than reallocated, so views of them handed out
  // earlier (NumPy, the viewer) never point at freed memory; last_evaluation() is empty
  // (0 candidates) until the next evaluate().
  void add_voice(std::unique_ptr<Voice> voice);
  Voice* find_voice(const std::string& name);
  const std::vector<std::unique_ptr<Voice>>& voices() const { return voices_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }

  // Rolls out and scores every primitive. The rollouts and the evaluation stay readable until
  // the next call.
  const Evaluation& evaluate(const PlanningContext& context, const MotionParams& model);
  const Evaluation& last_evaluation() const { return evaluation_; }
  // Times the rollouts and each voice of every later evaluate() into `profile` (nullptr: stop).
  // Timing never changes what the planner does.
  void set_profile(StepProfile* profile) { profile_ = profile; }
  const std::vector<Rollout>& rollouts() const { return rollouts_; }
  // The policy precision beta of the posterior each evaluate() adds (planner.precision), or
  // none: then no posterior.
  std::optional<double> precision() const { return precision_; }

 private:
  std::vector<Primitive> primitives_;
  std::vector<std::unique_ptr<Voice>> voices_;
  std::vector<Rollout> rollouts_;
  Evaluation evaluation_;
  std::vector<Evaluation> retired_;  // evaluations from before an add_voice, see there
  // evaluate()'s scratch: the enabled voices' indices and weights, asked once a step rather
  // than once a candidate (both are virtual calls).
  struct ActiveVoice {
    size_t index;
    double weight;
  };
  std::vector<ActiveVoice> active_;
  // The primitives' distinct turn rates, each one's heading path (traced afresh every step),
  // and each primitive's path.
  std::vector<double> turn_rates_;
  std::vector<HeadingPath> heading_paths_;
  std::vector<size_t> path_of_;
  std::optional<double> precision_;
  int horizon_;
  double dt_;
  double drag_floor_;
  StepProfile* profile_ = nullptr;
};

}  // namespace aif
