// Safety voice, sec 9.2: J = (1/H) sum_h (quadratic P_h^2 + linear P_h), P_h the mean occupancy
// probability over the local window around predicted cell h; plus direct collision penalties
// when the candidate drives forward while touching, or while the nearest ray is very short;
// and (ours) when it drives the same way as a step the plant just blocked.
#pragma once

#include "aif/config.hpp"
#include "aif/voice.hpp"
#include "aif/cell_memo.hpp"

namespace aif {

class SafetyVoice final : public ParamVoice<SafetyVoiceConfig> {
 public:
  explicit SafetyVoice(const SafetyVoiceConfig& params) : ParamVoice("safety", params) {}
  void prepare(const PlanningContext& context) override;
  double score(const Rollout& rollout, const PlanningContext& context) const override;

 private:
  mutable CellMemo window_means_;  // this step's window means, by cell
};

}  // namespace aif
