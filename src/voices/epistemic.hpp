// Epistemic voice, sec 9.3: EV = (1/H) sum_h nu_h U_h with U_h the mean uncertainty around
// predicted cell h and nu_h = novelty_new for a cell new to this rollout, novelty_repeat
// otherwise; J = -gain * EV (uncertain, informative futures are preferred).
// In the object search, while the object is sought (PlanningContext::object_belief), J also
// loses object_gain_weight times the expected information gain (bits) about the object's place
// of one look at everything the rollout would see (object_sight.hpp, object_belief.hpp's
// expected_information_gain; docs/object-search.md). Not computed in the paper's task.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "voices/voice_names.hpp"
#include "cell_memo.hpp"
#include "object_sight.hpp"

namespace aif {

class EpistemicVoice final : public ParamVoice<EpistemicVoiceConfig> {
 public:
  explicit EpistemicVoice(const EpistemicVoiceConfig& params) : ParamVoice(voice_names::epistemic, params) {}
  void prepare(const PlanningContext& context) override;
  double score(const Rollout& rollout, const PlanningContext& context) const override;

 private:
  mutable CellMemo window_means_;  // this step's window means, by cell
  mutable ObjectSight sight_;       // the visible region of the rollout being scored
};

}  // namespace aif
