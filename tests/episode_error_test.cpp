// A step that throws part-way ends the episode with reason "error: ...": it has already
// integrated the scan and decayed the visits without counting itself, so stepping on would
// apply them twice.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "aif/episode.hpp"

namespace aif {
namespace {

// Throws while armed, like a Python voice that raises (or returns None).
class ThrowingVoice final : public ParamVoice<VoiceParams> {
 public:
  explicit ThrowingVoice(const bool* armed) : ParamVoice("throwing", VoiceParams{}), armed_(armed) {}
  double score(const Rollout&, const PlanningContext&) const override {
    if (*armed_) throw std::runtime_error("boom\nsecond line");
    return 0.0;
  }

 private:
  const bool* armed_;
};

TEST(EpisodeError, ThrowingStepEndsTheEpisodeAndIsNotAppliedTwice) {
  const Config cfg;
  Episode e(cfg, default_scene(), 3);
  e.calibrate();
  bool armed = false;
  e.planner().add_voice(std::make_unique<ThrowingVoice>(&armed));
  for (int k = 0; k < 5; ++k) e.step();
  ASSERT_FALSE(e.done());

  armed = true;
  int steps = e.steps_taken();
  std::vector<double> visits = e.belief().visits;
  while (true) {  // routine steps do not plan; the first planned step throws
    steps = e.steps_taken();
    visits = e.belief().visits;
    try {
      e.step();
    } catch (const std::runtime_error& err) {
      EXPECT_STREQ(err.what(), "boom\nsecond line");  // the caller gets it unchanged
      break;
    }
    ASSERT_FALSE(e.done()) << "no planned step";
  }
  EXPECT_TRUE(e.done());
  EXPECT_FALSE(e.success());
  EXPECT_EQ(e.reason(), "error: boom");
  EXPECT_EQ(e.summary().reason(), "error: boom");
  EXPECT_EQ(e.steps_taken(), steps);  // the failed step is not counted
  EXPECT_NE(e.belief().visits, visits);  // ... though it had already fed the belief

  // Once failed, stepping does nothing, even if the voice would now succeed.
  armed = false;
  const std::vector<double> after = e.belief().visits;
  const std::vector<double> uncertainty = e.belief().uncertainty;
  EXPECT_NO_THROW(e.step());
  EXPECT_NO_THROW(e.step_with(Command{1.0, 0.0}));
  EXPECT_NO_THROW(e.step_primitive("forward"));
  EXPECT_EQ(e.steps_taken(), steps);
  EXPECT_EQ(e.belief().visits, after);
  EXPECT_EQ(e.belief().uncertainty, uncertainty);
  EXPECT_EQ(e.reason(), "error: boom");
}

}  // namespace
}  // namespace aif
