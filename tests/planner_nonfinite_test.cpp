// A voice that returns NaN or inf must not decide the choice: argmin with `<` would let a NaN
// at candidate 0 win (every comparison with NaN is false), and commitment would keep it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "planner/commitment.hpp"
#include "aif/planner.hpp"
#include "planner_fixture.hpp"
#include "infinity.hpp"

namespace aif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using aif::testing::kInf;

// Scores each candidate with the value the test set for its primitive index. A `vetoing` one
// also vetoes a score that is not below 10 (a NaN too), as the safety voice does above its
// threshold.
class FixedVoice final : public ParamVoice<VoiceParams> {
 public:
  FixedVoice(const std::vector<double>* scores, bool vetoing)
      : ParamVoice("fixed", VoiceParams{}), scores_(scores), vetoing_(vetoing) {}
  double score(const Rollout& r, const PlanningContext&) const override {
    return (*scores_)[static_cast<size_t>(r.primitive)];
  }
  bool vetoes(double raw) const override { return vetoing_ && !(raw < 10.0); }

 private:
  const std::vector<double>* scores_;
  bool vetoing_;
};

struct ScoredPlanner : testing_fixtures::PlannerFixture {
  std::vector<double> scores;
  explicit ScoredPlanner(bool vetoing = false) {
    // Only the fixed voice counts, so its scores alone decide.
    for (const auto& v : planner.voices()) v->set_enabled(false);
    planner.add_voice(std::make_unique<FixedVoice>(&scores, vetoing));
  }
  const Evaluation& evaluate(std::vector<double> s) {
    scores = std::move(s);
    return PlannerFixture::evaluate();
  }
};

TEST(PlannerNonFinite, NaNAtCandidateZeroDoesNotWin) {
  ScoredPlanner s;
  const Evaluation& e = s.evaluate({kNaN, 3, 2, 1, 4, 5, 6, 7, 8});
  EXPECT_EQ(e.best, 3);
  EXPECT_EQ(e.total[0], kInf);  // not NaN: every later comparison behaves
  EXPECT_TRUE(std::isnan(e.raw(0, e.voices - 1)));  // the raw score is logged as it came
}

TEST(PlannerNonFinite, MinusInfinityDoesNotWin) {
  ScoredPlanner s;
  const Evaluation& e = s.evaluate({5, 3, -kInf, 1, 4, 5, 6, 7, 8});
  EXPECT_EQ(e.best, 3);
  EXPECT_EQ(e.total[2], kInf);
}

TEST(PlannerNonFinite, CommitmentLeavesANonFiniteCandidate) {
  ScoredPlanner s;
  CommitmentConfig cfg;
  CommitmentState st;
  commit(st, s.evaluate({0, 1, 2, 3, 4, 5, 6, 7, 8}), cfg);
  ASSERT_EQ(st.current, 0);
  // The committed candidate turns NaN: a finite one is better than +inf by any margin.
  const CommitmentDecision d = commit(st, s.evaluate({kNaN, 1, 2, 3, 4, 5, 6, 7, 8}), cfg);
  EXPECT_EQ(d.primitive, 1);
  EXPECT_EQ(d.reason, CommitmentReason::kBetter);
}

TEST(PlannerNonFinite, NaNFromAVetoingVoiceCountsAsUnsafe) {
  ScoredPlanner s(/*vetoing=*/true);
  CommitmentConfig cfg;
  cfg.margin = 1e9;  // only a veto may switch
  CommitmentState st;
  commit(st, s.evaluate({0, 1, 2, 3, 4, 5, 6, 7, 8}), cfg);
  ASSERT_EQ(st.current, 0);
  // NaN at the committed candidate is not safe.
  const Evaluation& e = s.evaluate({kNaN, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(e.vetoed[0], 1);
  const CommitmentDecision d = commit(st, e, cfg);
  EXPECT_EQ(d.reason, CommitmentReason::kUnsafe);
  EXPECT_EQ(d.primitive, 1);
}

// A finite score too large for the sum (1e308 times a weight of 2) would turn every total inf
// and leave the choice to chance: an error naming the voice and the primitive instead.
TEST(PlannerNonFinite, AScoreThatOverflowsTheTotalIsAnError) {
  ScoredPlanner s;
  s.planner.find_voice("fixed")->set_weight(2.0);
  try {
    s.evaluate({1, 1e308, 2, 3, 4, 5, 6, 7, 8});
    ADD_FAILURE() << "no error";
  } catch (const std::overflow_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("voice \"fixed\": score 1e+308 for primitive \"" +
                                              s.planner.primitives()[1].name + "\", times its weight 2, "
                                              "overflows the total J to inf",
                                          0),
              0u)
        << e.what();
  }
  // Large but summable scores are fine, and so is an inf (handled as above).
  EXPECT_NO_THROW(s.evaluate({1, 1e300, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(s.evaluate({1, kInf, 2, 3, 4, 5, 6, 7, 8}).best, 0);
}

// The planner asks its voices in turn, each about every candidate: of two voices that overflow
// the total, the first listed raises, even where the second fails at an earlier candidate.
TEST(PlannerNonFinite, TheFirstVoiceToOverflowRaisesWhateverTheCandidate) {
  ScoredPlanner s;
  std::vector<double> second(9, 1.0);
  second[2] = 1e308;
  s.planner.add_voice(std::make_unique<FixedVoice>(&second, false));
  // Both are named "fixed": tell them apart by weight (2 and 3).
  s.planner.voices()[s.planner.voices().size() - 2]->set_weight(2.0);
  s.planner.voices().back()->set_weight(3.0);
  try {
    s.evaluate({1, 1, 1, 1, 1, 1e308, 1, 1, 1});
    ADD_FAILURE() << "no error";
  } catch (const std::overflow_error& e) {
    EXPECT_NE(std::string(e.what()).find("for primitive \"" + s.planner.primitives()[5].name +
                                         "\", times its weight 2,"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aif
