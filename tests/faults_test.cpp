// Faults the agent must survive (faults.* in the config): at a moderate level each, at least 90
// of 100 seeds on the default room succeed, every fault actually fires, no run goes NaN, and no
// step leaves the robot's footprint in a wall or a box.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <ostream>
#include <string>

#include "aif/episode.hpp"
#include "aif/footprint_intrusion.hpp"
#include "aif/model.hpp"

namespace aif {
namespace {

struct FaultCase {
  const char* name;
  std::function<void(FaultsConfig&)> set;
  const char* event;  // the one-off event that must fire, or nullptr for continuous faults
};

// The documented moderate levels (README, "Faults").
const FaultCase kCases[] = {
    {"ray_noise", [](FaultsConfig& f) { f.ray_noise_sigma = 0.05; }, nullptr},
    {"ray_dropout", [](FaultsConfig& f) { f.ray_dropout = 0.10; }, nullptr},
    {"actuator_noise", [](FaultsConfig& f) { f.actuator_noise_v = f.actuator_noise_omega = 0.2; }, nullptr},
    {"plant_change", [](FaultsConfig& f) { f.plant_change_step = 100; f.plant_change_a_v = 0.9; f.plant_change_b_v = 0.7; }, "plant_change"},
    {"object_move", [](FaultsConfig& f) { f.object_move_step = 20; f.object_move_distance = 1.0; }, "object_move"},
    {"kidnap", [](FaultsConfig& f) { f.kidnap_step = 100; f.kidnap_distance = 1.0; }, "kidnap"},
    {"slip", [](FaultsConfig& f) { f.slip_step = 0; }, "slip"},
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }

bool finite_state(const PlanarState& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.theta) && std::isfinite(s.v) &&
         std::isfinite(s.omega);
}

class Faults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(Faults, NinetyOfHundredSeedsStillSucceed) {
  const FaultCase& fc = GetParam();
  Config cfg;
  fc.set(cfg.faults);
  int successes = 0, fired = 0;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    Episode e(cfg, default_scene(), seed);
    e.calibrate();
    while (!e.done()) {
      e.step();
      ASSERT_TRUE(finite_state(e.plant_state())) << fc.name << " seed " << seed;
      // No fault may put or push the robot into a wall or a box.
      const PlanarState& p = e.plant_state();
      ASSERT_LE(footprint_intrusion(e.scene(), {p.x, p.y}, guarded_radius(cfg)),
                kFootprintIntrusionTolerance)
          << fc.name << " seed " << seed << " at (" << p.x << ", " << p.y << ")";
    }
    const EpisodeSummary s = e.summary();
    successes += s.success ? 1 : 0;
    for (const FaultEvent& ev : s.faults) fired += fc.event && std::string(to_string(ev.kind)) == fc.event ? 1 : 0;
    if (fc.event && std::string(fc.event) == "slip") EXPECT_LE(s.faults.size(), 1u);
  }
  EXPECT_GE(successes, 90) << fc.name;
  if (fc.event) EXPECT_GE(fired, 95) << fc.name << ": the fault must actually happen";
  RecordProperty("successes", successes);
  std::printf("[ fault    ] %-15s %d/100 succeed\n", fc.name, successes);
}

INSTANTIATE_TEST_SUITE_P(Moderate, Faults, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<FaultCase>& i) { return i.param.name; });

TEST(FaultsOff, DefaultsInjectNothing) {
  const Config cfg;
  Episode e(cfg, default_scene(), 3);
  e.run();
  EXPECT_TRUE(e.summary().faults.empty());
}

TEST(FaultsKidnap, TheStepRecordShowsThePoseTheRobotSensesFrom) {
  Config cfg;
  cfg.calibration.enabled = false;
  cfg.faults.kidnap_step = 30;
  cfg.faults.kidnap_distance = 1.0;
  Episode e(cfg, default_scene(), 2);
  PlanarState before{};
  for (int k = 0; k < 30; ++k) before = e.step().state;
  const StepRecord& r = e.step();
  ASSERT_EQ(r.step, 30);
  ASSERT_EQ(e.summary().faults.size(), 1u);
  const Vec2 where = e.summary().faults.front().where;
  // Row 30 holds the displaced pose (at rest), about a metre from where row 29 was.
  EXPECT_DOUBLE_EQ(r.state.x, where.x);
  EXPECT_DOUBLE_EQ(r.state.y, where.y);
  EXPECT_EQ(r.state.v, 0.0);
  EXPECT_GT(std::hypot(r.state.x - before.x, r.state.y - before.y), 0.5);
}

TEST(FaultsModel, LearnedModelTracksAPlantChange) {
  Config cfg;
  cfg.faults.plant_change_step = 50;
  cfg.faults.plant_change_a_v = 0.9;
  cfg.faults.plant_change_b_v = 0.7;
  Episode e(cfg, default_scene(), 5);
  e.run();
  const EpisodeSummary s = e.summary();
  ASSERT_FALSE(s.faults.empty());
  // Judged against the new plant, the model ends closer than the calibrated one was.
  EXPECT_LT(params_distance(s.model_final, s.plant_final),
            params_distance(s.model_calibrated, s.plant_final));
}

}  // namespace
}  // namespace aif
