// Policy commitment, sec 10: a chosen primitive is kept for `steps` steps unless a new best is
// better than it by more than `margin`, or it has become unsafe.
#pragma once

#include "aif/commitment_reason.hpp"
#include "aif/config.hpp"
#include "aif/planner.hpp"

namespace aif {

struct CommitmentState {
  int current = -1;    // committed primitive, -1 before the first choice
  int remaining = 0;   // steps left in the commitment after this one
};


struct CommitmentDecision {
  int primitive = 0;
  CommitmentReason reason = CommitmentReason::kNew;
};

// `safety_index` is the position of the safety voice in the evaluation (-1 if absent); the
// current primitive is unsafe when its raw safety exceeds cfg.unsafe_safety.
CommitmentDecision commit(CommitmentState& state, const Evaluation& evaluation,
                          const CommitmentConfig& cfg, int safety_index);

}  // namespace aif
