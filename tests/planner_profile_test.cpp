// Planner::set_profile: the planner times its rollouts and each voice (prepare() and its scores
// of every candidate) into a StepProfile, for `aif bench`'s shares, without changing a score.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "aif/planner.hpp"
#include "aif/step_profile.hpp"
#include "planner_fixture.hpp"

namespace aif {
namespace {

// Scores 0 after holding the clock for `hold` in score() (and in prepare(), when asked): time
// only this voice spends.
class HoldingVoice final : public ParamVoice<VoiceParams> {
 public:
  HoldingVoice(std::chrono::microseconds hold, bool in_prepare)
      : ParamVoice("holding", VoiceParams{}), hold_(hold), in_prepare_(in_prepare) {}
  void prepare(const PlanningContext&) override {
    if (in_prepare_) wait();
  }
  double score(const Rollout&, const PlanningContext&) const override {
    wait();
    return 0.0;
  }

 private:
  void wait() const {
    const auto until = StepProfile::Clock::now() + hold_;
    while (StepProfile::Clock::now() < until) {
    }
  }
  std::chrono::microseconds hold_;
  bool in_prepare_;
};

std::vector<std::string> names(const StepProfile& p) {
  std::vector<std::string> n;
  for (const auto& v : p.voice_seconds) n.push_back(v.name);
  return n;
}

TEST(PlannerProfile, TimingChangesNoScore) {
  testing_fixtures::PlannerFixture f;
  const Evaluation plain = f.evaluate();  // a copy
  StepProfile profile;
  f.planner.set_profile(&profile);
  const Evaluation& timed = f.evaluate();
  EXPECT_EQ(timed.raw_scores, plain.raw_scores);
  EXPECT_EQ(timed.weighted_scores, plain.weighted_scores);
  EXPECT_EQ(timed.total, plain.total);
  EXPECT_EQ(timed.vetoed, plain.vetoed);
  EXPECT_EQ(timed.best, plain.best);
  // Voice by voice, each total is still its voices' weighted scores summed left to right.
  for (size_t k = 0; k < timed.candidates; ++k) {
    double t = 0.0;
    for (size_t m = 0; m < timed.voices; ++m) t += timed.weighted(k, m);
    EXPECT_EQ(timed.total[k], t) << k;
  }
  // Every enabled voice, in the planner's order; a disabled one gets no entry.
  std::vector<std::string> enabled;
  for (const auto& v : f.planner.voices())
    if (v->enabled()) enabled.push_back(v->name());
  EXPECT_EQ(names(profile), enabled);
  ASSERT_GE(enabled.size(), 2u);
  f.planner.find_voice(enabled[0])->set_enabled(false);
  StepProfile second;
  f.planner.set_profile(&second);
  f.evaluate();
  EXPECT_EQ(names(second), std::vector<std::string>(enabled.begin() + 1, enabled.end()));
  // Stopped, it adds nothing: neither to the times nor a new entry (with the first voice back).
  const StepProfile kept = second;
  f.planner.set_profile(nullptr);
  f.planner.find_voice(enabled[0])->set_enabled(true);
  f.evaluate();
  EXPECT_EQ(second.rollout_seconds, kept.rollout_seconds);
  ASSERT_EQ(names(second), names(kept));
  for (size_t m = 0; m < kept.voice_seconds.size(); ++m)
    EXPECT_EQ(second.voice_seconds[m].seconds, kept.voice_seconds[m].seconds) << m;
}

// The time goes to the voice that spends it: a voice holding the clock 1 ms a candidate (and
// 1 ms in prepare) gets at least 10 ms a step, and the rollouts and the other voices, whose
// work takes microseconds, none of it: in the quickest of five steps they take under 1 ms (a
// lower bound on what the voice itself waited, and a minimum over steps, so that a machine
// pausing the test now and then does not fail it).
TEST(PlannerProfile, EachVoiceGetsTheTimeItSpends) {
  testing_fixtures::PlannerFixture f;
  f.planner.add_voice(std::make_unique<HoldingVoice>(std::chrono::microseconds(1000), true));
  StepProfile profile;
  f.planner.set_profile(&profile);
  const auto others = [&] {
    double t = profile.rollout_seconds;
    for (size_t m = 0; m + 1 < profile.voice_seconds.size(); ++m) t += profile.voice_seconds[m].seconds;
    return t;
  };
  ASSERT_EQ(f.evaluate().candidates, 9u);
  const std::vector<std::string> first_names = names(profile);
  ASSERT_EQ(first_names.back(), "holding");
  double holding = profile.voice_seconds.back().seconds, other = others();
  EXPECT_GE(holding, 10e-3);  // 9 scores and one prepare
  double quickest_others = other;
  for (int step = 0; step < 4; ++step) {
    f.evaluate();
    EXPECT_EQ(names(profile), first_names);  // the same entries, added to
    EXPECT_GE(profile.voice_seconds.back().seconds - holding, 10e-3);
    quickest_others = std::min(quickest_others, others() - other);
    holding = profile.voice_seconds.back().seconds;
    other = others();
  }
  EXPECT_LT(quickest_others, 1e-3);
}

}  // namespace
}  // namespace aif
