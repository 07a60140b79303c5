// The commitment rule's "unsafe" test (sec 10) asks the voices, not the voice named "safety":
// any enabled voice may veto a candidate (Voice::vetoes), as a Nav2 DWB critic may reject a
// trajectory; the evaluation records it and commit() drops a vetoed committed primitive.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "aif/belief.hpp"
#include "planner/commitment.hpp"
#include "aif/planner.hpp"
#include "planner_fixture.hpp"

namespace aif {
namespace {

// Raw 1 for the candidates in `banned`, else 0, weight 100 (a banned candidate is never the
// best); vetoes a raw score of 1.
class BanVoice final : public ParamVoice<VoiceParams> {
 public:
  explicit BanVoice(const std::set<int>* banned)
      : ParamVoice("ban", VoiceParams{true, 100.0}), banned_(banned) {}
  double score(const Rollout& r, const PlanningContext&) const override {
    return banned_->count(r.primitive) ? 1.0 : 0.0;
  }
  bool vetoes(double raw) const override { return raw == 1.0; }

 private:
  const std::set<int>* banned_;
};

struct VetoFixture : testing_fixtures::PlannerFixture {
  std::set<int> banned;
  VetoFixture() {
    cfg.commitment.margin = 1e9;  // only a veto may end a commitment early
    planner.add_voice(std::make_unique<BanVoice>(&banned));
  }
};

TEST(CommitmentVeto, AVetoingVoiceEndsTheCommitment) {
  VetoFixture f;
  CommitmentState st;
  const CommitmentDecision first = commit(st, f.evaluate(), f.cfg.commitment);
  ASSERT_EQ(first.reason, CommitmentReason::kNew);
  const int chosen = first.primitive;
  // Still within its commitment, the chosen primitive is banned: it is dropped at once, though
  // the margin (1e9) would have kept it.
  f.banned = {chosen};
  const Evaluation& e = f.evaluate();
  EXPECT_EQ(e.vetoed[static_cast<size_t>(chosen)], 1);
  EXPECT_NE(e.best, chosen);
  const CommitmentDecision d = commit(st, e, f.cfg.commitment);
  EXPECT_EQ(d.reason, CommitmentReason::kUnsafe);
  EXPECT_EQ(d.primitive, e.best);
}

TEST(CommitmentVeto, NoVetoKeepsTheCommitment) {
  VetoFixture f;
  CommitmentState st;
  const int chosen = commit(st, f.evaluate(), f.cfg.commitment).primitive;
  f.banned = {chosen == 0 ? 1 : 0};  // another candidate is banned, not the committed one
  const CommitmentDecision d = commit(st, f.evaluate(), f.cfg.commitment);
  EXPECT_EQ(d.reason, CommitmentReason::kKept);
  EXPECT_EQ(d.primitive, chosen);
}

TEST(CommitmentVeto, ADisabledVoiceDoesNotVeto) {
  VetoFixture f;
  CommitmentState st;
  const int chosen = commit(st, f.evaluate(), f.cfg.commitment).primitive;
  f.banned = {chosen};
  f.planner.find_voice("ban")->set_enabled(false);
  const Evaluation& e = f.evaluate();
  EXPECT_EQ(e.vetoed[static_cast<size_t>(chosen)], 0);
  EXPECT_EQ(commit(st, e, f.cfg.commitment).reason, CommitmentReason::kKept);
}

}  // namespace
}  // namespace aif
