// Safety voice, sec 9.2: J = (1/H) sum_h (quadratic P_h^2 + linear P_h), P_h the mean occupancy
// probability over the local window around predicted cell h; plus direct collision penalties
// when the candidate drives forward while touching, or while the nearest ray is very short;
// and (ours) when it drives the same way as a step the plant just blocked, and (ours,
// voices.safety.unseen_penalty) for the share of never-observed cells around its states: the
// rays look forward only, so reversing into the unseen is blind. It vetoes a
// candidate whose J exceeds commitment.unsafe_safety ("clearly unsafe", sec 10).
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"
#include "cell_memo.hpp"

namespace aif {

class SafetyVoice final : public ParamVoice<SafetyVoiceConfig> {
 public:
  // `unsafe_above`: commitment.unsafe_safety, the largest raw score that is still safe.
  SafetyVoice(const SafetyVoiceConfig& params, double unsafe_above)
      : ParamVoice(voice_names::safety, params), unsafe_above_(unsafe_above) {}
  void prepare(const PlanningContext& context) override;
  double score(const Rollout& rollout, const PlanningContext& context) const override;
  // Written as "not safe" so that a NaN score counts as unsafe too.
  bool vetoes(double raw_score) const override { return !(raw_score <= unsafe_above_); }

 private:
  double unsafe_above_;
  mutable CellMemo window_means_;   // this step's window means, by cell
  mutable CellMemo unseen_shares_;  // this step's never-observed shares, by cell
};

}  // namespace aif
