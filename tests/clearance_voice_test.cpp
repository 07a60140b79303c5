// The example voice of docs/voices.md: clearance, by hand on a 10 x 10 map of 1 m cells; and an
// episode with it listed in planner.voices (it is off by default).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "aif/episode.hpp"
#include "aif/voice_registry.hpp"
#include "cli_fixture.hpp"
#include "voices/clearance.hpp"

namespace aif {
namespace {

const GridGeometry kClearanceGrid{10, 10, 10.0, 10.0};

Rollout through(std::vector<PlanarState> states) {
  Rollout r;
  r.command = {1.0, 0.0};
  r.states = std::move(states);
  return r;
}

TEST(ClearanceVoice, PenalisesPositionsNearBelievedObstacles) {
  Belief belief = make_belief(kClearanceGrid);  // every cell at the prior P = 0.5: no obstacle
  Observation obs;
  const PlanningContext ctx{belief, obs, {9.0, 9.0}};
  ClearanceVoiceConfig cfg;
  cfg.radius = 1.5;
  cfg.occupied = 0.65;
  const ClearanceVoice v(cfg);
  const Rollout r = through({{1.5, 1.5, 0, 0, 0}, {2.5, 1.5, 0, 0, 0}, {3.0, 2.0, 0, 0, 0}});
  EXPECT_EQ(v.score(r, ctx), 0.0);

  // One obstacle, cell (3, 1) with centre (3.5, 1.5). Distances 2 (beyond the radius: 0),
  // 1 (1 - 1/1.5 = 1/3) and sqrt(0.5) (1 - 0.7071/1.5).
  belief.occupancy[static_cast<size_t>(kClearanceGrid.index(3, 1))] = 0.9;
  const double expected = (0.0 + (1.0 - 1.0 / 1.5) + (1.0 - std::sqrt(0.5) / 1.5)) / 3.0;
  EXPECT_NEAR(v.score(r, ctx), expected, 1e-12);

  // The nearest obstacle counts: a second one at cell (1, 2), centre (1.5, 2.5), is 1 m from
  // the first state (1/3) and farther than the first obstacle from the other two.
  belief.occupancy[static_cast<size_t>(kClearanceGrid.index(1, 2))] = 0.7;
  const double nearer =
      ((1.0 - 1.0 / 1.5) + (1.0 - 1.0 / 1.5) + (1.0 - std::sqrt(0.5) / 1.5)) / 3.0;
  EXPECT_NEAR(v.score(r, ctx), nearer, 1e-12);

  // Below the `occupied` threshold a cell is no obstacle.
  belief.occupancy[static_cast<size_t>(kClearanceGrid.index(1, 2))] = 0.6;
  EXPECT_NEAR(v.score(r, ctx), expected, 1e-12);
}

TEST(ClearanceVoice, IsRegisteredButNotInTheDefaultList) {
  EXPECT_TRUE(builtin_voices().contains("clearance"));
  const auto& d = Config{}.planner.voices;
  EXPECT_EQ(std::find(d.begin(), d.end(), "clearance"), d.end());
  const Config cfg;
  const auto v = builtin_voices().make("clearance", cfg);
  EXPECT_EQ(v->weight(), cfg.voices.clearance.weight);
}

TEST(ClearanceVoice, RunsAnEpisodeWhenListed) {
  Config cfg;
  cfg.planner.voices = {"goal", "safety", "epistemic", "efficiency", "memory", "clearance"};
  cfg.task.max_steps = 400;
  Episode e(cfg, default_scene(), 2);
  e.calibrate();
  int planned = 0;
  while (!e.done()) {
    const StepRecord& r = e.step();
    if (!r.planned) continue;
    ++planned;
    ASSERT_EQ(r.voice_terms.size(), 6u);
    const Evaluation& ev = e.planner().last_evaluation();
    for (size_t k = 0; k < ev.candidates; ++k) {
      EXPECT_GE(ev.raw(k, 5), 0.0);
      EXPECT_LE(ev.raw(k, 5), 1.0);
    }
  }
  EXPECT_GT(planned, 0);
}

class ClearanceCli : public testing::CliFixture {
 protected:
  ClearanceCli() : CliFixture("aif_clearance_") {}
};

TEST_F(ClearanceCli, RunWritesItsColumnAfterCommitment) {
  const testing::CliResult r =
      run("run --quiet --seed 1 --max-steps 150 --set "
          "planner.voices=[goal,safety,epistemic,efficiency,memory,clearance] --out " +
          (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string steps = testing::slurp(dir_ / "out" / "steps.csv");
  const std::string header = steps.substr(0, steps.find('\n'));
  EXPECT_NE(header.find(",J_memory,J_total,"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - std::string(",commitment,object_entropy,J_clearance").size()),
            ",commitment,object_entropy,J_clearance");
}

}  // namespace
}  // namespace aif
