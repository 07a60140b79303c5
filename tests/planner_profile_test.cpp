// Planner::set_profile: the planner times its rollouts and each voice (prepare() and its scores
// of every candidate) into a StepProfile, for `aif bench`'s shares, without changing a score.
#include <gtest/gtest.h>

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
  f.planner.set_profile(nullptr);  // stops: nothing more is added
  f.evaluate();
  EXPECT_EQ(names(second).size(), enabled.size() - 1);
}

// The time goes to the voice that spends it: a voice holding the clock 1 ms a candidate (and
// 1 ms in prepare) gets at least 10 ms of a step, and the rollouts and the other voices none
// of it. Lower bounds on what the voice itself waited, so no machine makes them fail.
TEST(PlannerProfile, EachVoiceGetsTheTimeItSpends) {
  testing_fixtures::PlannerFixture f;
  f.planner.add_voice(std::make_unique<HoldingVoice>(std::chrono::microseconds(1000), true));
  StepProfile profile;
  f.planner.set_profile(&profile);
  const Evaluation& e = f.evaluate();
  ASSERT_EQ(e.candidates, 9u);
  ASSERT_EQ(profile.voice_seconds.back().name, "holding");
  EXPECT_GE(profile.voice_seconds.back().seconds, 10e-3);  // 9 scores and one prepare
  double others = profile.rollout_seconds;
  for (size_t m = 0; m + 1 < profile.voice_seconds.size(); ++m) others += profile.voice_seconds[m].seconds;
  EXPECT_LT(others, profile.voice_seconds.back().seconds);
  // A second step adds to the same entries.
  const double first = profile.voice_seconds.back().seconds;
  f.evaluate();
  EXPECT_EQ(names(profile).size(), profile.voice_seconds.size());
  EXPECT_GE(profile.voice_seconds.back().seconds, first + 10e-3);
}

}  // namespace
}  // namespace aif
