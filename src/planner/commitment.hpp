// Policy commitment, sec 10: a chosen primitive is kept for `steps` steps unless a new best is
// better than it by more than `margin`, or it has become unsafe: some voice vetoes it (as a
// Nav2 DWB critic may reject a trajectory; the safety voice does above
// commitment.unsafe_safety).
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

// The current primitive is unsafe when evaluation.vetoed says so. The planner proposes one
// candidate each planned step (planner.selection): the argmin (evaluation.best), or a draw
// from the policy posterior. A new commitment takes the proposal; a vetoed current primitive
// gives way to a different proposal; the proposal replaces the current one when its total is
// lower by more than the margin; otherwise the current one is kept.
CommitmentDecision commit(CommitmentState& state, const Evaluation& evaluation,
                          const CommitmentConfig& cfg, int proposal);
// The paper's rule: the proposal is the argmin.
CommitmentDecision commit(CommitmentState& state, const Evaluation& evaluation,
                          const CommitmentConfig& cfg);

}  // namespace aif
