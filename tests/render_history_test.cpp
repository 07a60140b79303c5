// What the front ends remember of an episode: the true plant per step (it moves with
// faults.plant_change, and the panel plots the model against it), and a History that does not
// allocate task.max_steps entries up front.
#include <gtest/gtest.h>


#include "aif/phase.hpp"
#include "aif/render/history.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"

namespace {

using namespace aif;
using namespace aif::render;

TEST(RenderHistory, RecordsThePlantOfEachStepAcrossAPlantChange) {
  Config config;
  config.calibration.enabled = false;
  config.faults.plant_change_step = 5;
  config.faults.plant_change_a_v = 0.5;
  const Scene scene = default_scene();
  Playback play(config, scene, 2);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(play.step());
  const History& h = play.history();
  const double a_v = config.plant.params.a_v;
  EXPECT_DOUBLE_EQ(h.initial_plant().a_v, a_v);
  ASSERT_EQ(h.steps().size(), 10u);
  EXPECT_DOUBLE_EQ(h.steps().front().plant.a_v, a_v);
  EXPECT_DOUBLE_EQ(h.steps().back().plant.a_v, 0.5 * a_v);
  EXPECT_DOUBLE_EQ(h.steps().back().plant.a_v, play.episode().plant_params().a_v);
  EXPECT_DOUBLE_EQ(h.steps().back().plant.b_v, config.plant.params.b_v);  // only a_v scaled
}

TEST(RenderHistory, HugeStepCapDoesNotReserveItAll) {
  Config config;
  config.calibration.enabled = false;
  config.task.max_steps = 10'000'000;  // the largest cap the config's checks accept
  Playback play(config, default_scene(), 1);  // a History reserving every step would take gigabytes
  EXPECT_LE(play.history().steps().capacity(), 1u << 16);
  EXPECT_TRUE(play.step());
  EXPECT_EQ(play.history().steps().size(), 1u);
}

TEST(RenderHistory, PhaseNamesRoundTrip) {
  for (size_t k = 0; k < kPhaseCount; ++k) {
    const auto p = static_cast<Phase>(k);
    EXPECT_EQ(parse_phase(to_string(p)), p) << to_string(p);
  }
  EXPECT_EQ(parse_phase(nullptr), Phase::kSeek);
  EXPECT_EQ(parse_phase("no such phase"), Phase::kSeek);
  EXPECT_EQ(parse_phase("post_pickup"), Phase::kPostPickup);
}

TEST(RenderPanel, SpeedKeysStepOneEntryAtATime) {
  const int max = kSpeedCount - 1;  // "as fast as possible"
  EXPECT_EQ(speed_label(max), "max");
  EXPECT_EQ(speed_label(slower_speed(max)), "8x");  // was 4x: '-' skipped 8x
  EXPECT_EQ(slower_speed(0), 0);
  EXPECT_EQ(faster_speed(max), max);
  for (int i = 1; i < kSpeedCount; ++i) {
    EXPECT_EQ(slower_speed(i), i - 1);
    EXPECT_EQ(faster_speed(i - 1), i);
  }
}

}  // namespace
