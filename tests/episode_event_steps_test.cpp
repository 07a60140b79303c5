// pickup_step and home_step count the same way: each is the `step` of the steps.csv row in
// which the event happened, so a reader can index the log with either.
#include <gtest/gtest.h>

#include <vector>

#include "aif/episode.hpp"

namespace aif {
namespace {

TEST(EpisodeEventSteps, PickupAndHomeAreRowIndices) {
  const Config cfg;
  Episode e(cfg, default_scene(), 3);
  e.calibrate();
  std::vector<StepRecord> rows;
  while (!e.done()) rows.push_back(e.step());
  const EpisodeSummary s = e.summary();
  ASSERT_TRUE(s.success);
  ASSERT_EQ(static_cast<int>(rows.size()), s.steps);
  for (size_t k = 0; k < rows.size(); ++k) ASSERT_EQ(rows[k].step, static_cast<int>(k));

  // Capture happens during row pickup_step: it starts without the object, the next with it.
  ASSERT_GE(s.pickup_step, 0);
  ASSERT_LT(s.pickup_step + 1, s.steps);
  EXPECT_FALSE(rows[static_cast<size_t>(s.pickup_step)].has_object);
  EXPECT_TRUE(rows[static_cast<size_t>(s.pickup_step) + 1].has_object);

  // Home is reached by the last row's step: a row that exists, not one past the end.
  EXPECT_EQ(s.home_step, s.steps - 1);
  EXPECT_EQ(s.home_step, rows.back().step);
}

}  // namespace
}  // namespace aif
