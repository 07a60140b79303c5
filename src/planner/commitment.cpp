#include "planner/commitment.hpp"

namespace aif {

CommitmentDecision commit(CommitmentState& st, const Evaluation& e, const CommitmentConfig& cfg) {
  return commit(st, e, cfg, e.best);
}

CommitmentDecision commit(CommitmentState& st, const Evaluation& e, const CommitmentConfig& cfg,
                          int proposal) {
  const int best = proposal;
  auto choose = [&](CommitmentReason why) {
    st.current = best;
    st.remaining = cfg.steps - 1;
    return CommitmentDecision{best, why};
  };
  if (st.current < 0 || st.remaining <= 0) return choose(CommitmentReason::kNew);
  const auto cur = static_cast<size_t>(st.current);
  const bool unsafe = e.vetoed[cur] != 0;
  if (unsafe && best != st.current) return choose(CommitmentReason::kUnsafe);
  if (e.total[static_cast<size_t>(best)] < e.total[cur] - cfg.margin)
    return choose(CommitmentReason::kBetter);
  --st.remaining;
  return {st.current, CommitmentReason::kKept};
}

const char* to_string(CommitmentReason r) {
  switch (r) {
    case CommitmentReason::kNone: return "";
    case CommitmentReason::kNew: return "new";
    case CommitmentReason::kKept: return "kept";
    case CommitmentReason::kBetter: return "better";
    case CommitmentReason::kUnsafe: return "unsafe";
  }
  return "?";
}

}  // namespace aif
