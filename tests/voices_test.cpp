// Each voice of sec 9 on a crafted 10 x 10 map of 1 m cells, values by hand.
#include <gtest/gtest.h>

#include <limits>

#include "aif/belief.hpp"
#include "aif/planner.hpp"
#include "voices/efficiency.hpp"
#include "voices/epistemic.hpp"
#include "voices/goal.hpp"
#include "voices/memory.hpp"
#include "voices/safety.hpp"

namespace aif {
namespace {

const GridGeometry kGrid{10, 10, 10.0, 10.0};

Rollout rollout_through(std::vector<PlanarState> states, Command u = {1.0, 0.0}) {
  Rollout r;
  r.command = u;
  r.states = std::move(states);
  return r;
}

struct Fixture {
  Belief belief = make_belief(kGrid);
  Observation obs;
  Fixture() {
    obs.min_range = 4.0;
    obs.touch = false;
  }
  PlanningContext ctx(Vec2 goal = {4.0, 0.0}) { return {belief, obs, goal}; }
  // Voices are prepared once per planning step, after the belief changed.
  double score(Voice& v, const Rollout& r, const PlanningContext& c) {
    v.prepare(c);
    return v.score(r, c);
  }
};

TEST(GoalVoice, DistanceProgressHeading) {
  Fixture f;
  GoalVoice v(GoalVoiceConfig{});
  // start 3 m, end 2 m from (4,0): J = 2 - 2.8 * 1 + 0.18 * 0
  const Rollout r = rollout_through({{1, 0, 0, 0, 0}, {2, 0, 0, 0, 0}});
  EXPECT_NEAR(f.score(v, r, f.ctx()), -0.8, 1e-12);
  // Same path, ending facing +y: heading error pi/2 adds 0.18 * pi/2.
  const Rollout q = rollout_through({{1, 0, 0, 0, 0}, {2, 0, kPi / 2, 0, 0}});
  EXPECT_NEAR(f.score(v, q, f.ctx()), -0.8 + 0.18 * kPi / 2, 1e-12);
}

TEST(SafetyVoice, OccupancyWindowAndDirectPenalties) {
  Fixture f;
  SafetyVoiceConfig cfg;
  cfg.window = 0;  // single cell, for hand values
  SafetyVoice v(cfg, CommitmentConfig{}.unsafe_safety);
  f.belief.occupancy[kGrid.index(2, 3)] = 0.2;  // the other cell keeps the prior 0.5
  const Rollout r = rollout_through({{1.5, 1.5, 0, 0, 0}, {2.5, 3.5, 0, 0, 0}});
  // (5*0.25 + 1.5*0.5 + 5*0.04 + 1.5*0.2) / 2 = (2.0 + 0.5) / 2
  EXPECT_NEAR(f.score(v, r, f.ctx()), 1.25, 1e-12);
  f.obs.touch = true;
  EXPECT_NEAR(f.score(v, r, f.ctx()), 1.25 + 2.0, 1e-12);
  f.obs.min_range = 0.2;
  EXPECT_NEAR(f.score(v, r, f.ctx()), 1.25 + 2.0 + 1.0, 1e-12);
  // Reversing away earns no direct penalty.
  const Rollout back = rollout_through(r.states, {-0.6, 0.0});
  EXPECT_NEAR(f.score(v, back, f.ctx()), 1.25, 1e-12);
  // ... unless the last reverse step was blocked (blocked_penalty 3); forward is then free of it.
  PlanningContext bumped = f.ctx();
  bumped.blocked_direction = -1;
  EXPECT_NEAR(f.score(v, back, bumped), 1.25 + 3.0, 1e-12);
  EXPECT_NEAR(f.score(v, r, bumped), 1.25 + 2.0 + 1.0, 1e-12);
}

// Sec 10's "clearly unsafe": above commitment.unsafe_safety, and a NaN (not "safe" either).
TEST(SafetyVoice, VetoesAboveTheUnsafeThresholdAndNaN) {
  const SafetyVoice v(SafetyVoiceConfig{}, 2.5);
  EXPECT_FALSE(v.vetoes(0.0));
  EXPECT_FALSE(v.vetoes(2.5));
  EXPECT_TRUE(v.vetoes(2.5000001));
  EXPECT_TRUE(v.vetoes(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(v.vetoes(std::numeric_limits<double>::infinity()));
}

TEST(SafetyVoice, WindowAveragesNeighbours) {
  Fixture f;
  SafetyVoice v(SafetyVoiceConfig{}, CommitmentConfig{}.unsafe_safety);  // window 2: 5 x 5 cells
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) f.belief.occupancy[kGrid.index(i, j)] = 0.0;
  f.belief.occupancy[kGrid.index(5, 5)] = 1.0;
  const Rollout r = rollout_through({{4.5, 4.5, 0, 0, 0}});  // cell (4,4): window holds (5,5)
  const double p = 1.0 / 25.0;
  EXPECT_NEAR(f.score(v, r, f.ctx()), 5 * p * p + 1.5 * p, 1e-12);
}

TEST(EpistemicVoice, NoveltyFactorForNewCells) {
  Fixture f;
  EpistemicVoiceConfig cfg;
  cfg.window = 0;
  EpistemicVoice v(cfg);
  f.belief.uncertainty[kGrid.index(2, 1)] = 0.5;
  // Cells A=(1,1) (U=1), A again, B=(2,1) (U=0.5): EV = (1*1 + 0.3*1 + 1*0.5) / 3 = 0.6
  const Rollout r = rollout_through({{1.2, 1.5, 0, 0, 0}, {1.8, 1.5, 0, 0, 0}, {2.5, 1.5, 0, 0, 0}});
  EXPECT_NEAR(f.score(v, r, f.ctx()), -0.25 * 0.6, 1e-12);
}

TEST(EfficiencyVoice, MagnitudesReversePivot) {
  Fixture f;
  EfficiencyVoice v(EfficiencyVoiceConfig{});
  const auto j = [&](Command u) { return f.score(v, rollout_through({{}}, u), f.ctx()); };
  EXPECT_NEAR(j({1.0, 0.0}), 0.12, 1e-12);
  EXPECT_NEAR(j({0.55, 0.75}), 0.12 * 0.55 + 0.10 * 0.75, 1e-12);        // 0.141
  EXPECT_NEAR(j({-0.6, 0.0}), 0.12 * 0.6 + 0.25, 1e-12);                 // reverse: 0.322
  EXPECT_NEAR(j({0.0, 0.95}), 0.10 * 0.95 + 0.15, 1e-12);                // hard pivot: 0.245
}

TEST(MemoryVoice, VisitsWithReducedRepeats) {
  Fixture f;
  MemoryVoice v(MemoryVoiceConfig{});
  f.belief.visits[kGrid.index(1, 1)] = 2.0;
  f.belief.visits[kGrid.index(2, 1)] = 1.0;
  // A, A, B: 0.45 * (2 + 0.3*2 + 1) / 3 = 0.45 * 1.2
  const Rollout r = rollout_through({{1.2, 1.5, 0, 0, 0}, {1.8, 1.5, 0, 0, 0}, {2.5, 1.5, 0, 0, 0}});
  EXPECT_NEAR(f.score(v, r, f.ctx()), 0.54, 1e-12);
}

TEST(Planner, SumsWeightedVoicesAndPicksLowest) {
  Config cfg;
  Planner planner(cfg, make_primitives(cfg.primitives));
  Fixture f;
  f.belief.grid = GridGeometry{72, 72, 6.0, 6.0};
  f.belief = make_belief(f.belief.grid);
  f.belief.mu = {1.0, 1.0, 0.0, 0.0, 0.0};
  const Evaluation& e = planner.evaluate(f.ctx({5.0, 1.0}), cfg.model.initial);
  ASSERT_EQ(e.total.size(), 9u);
  for (size_t k = 0; k < 9; ++k) {
    double sum = 0.0;
    for (size_t m = 0; m < 5; ++m) {
      EXPECT_DOUBLE_EQ(e.weighted(k, m), planner.voices()[m]->weight() * e.raw(k, m));
      sum += e.weighted(k, m);
    }
    EXPECT_DOUBLE_EQ(e.total[k], sum);
    EXPECT_LE(e.total[static_cast<size_t>(e.best)], e.total[k]);
  }
  // Goal straight ahead on an unknown map: driving forward wins.
  EXPECT_EQ(planner.primitives()[static_cast<size_t>(e.best)].name, "forward");
  // Switch the goal voice off: its terms vanish from every total.
  planner.find_voice("goal")->set_enabled(false);
  const Evaluation& off = planner.evaluate(f.ctx({5.0, 1.0}), cfg.model.initial);
  for (size_t k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(off.weighted(k, 0), 0.0);
}

// The weight has one home (the voice's config block): setting it once is what the next
// evaluation multiplies by, with nothing else to keep in step.
TEST(Planner, SetWeightTakesEffectOnTheNextEvaluation) {
  Config cfg;
  Planner planner(cfg, make_primitives(cfg.primitives));
  Fixture f;
  f.belief = make_belief(GridGeometry{72, 72, 6.0, 6.0});
  f.belief.mu = {1.0, 1.0, 0.0, 0.0, 0.0};
  Voice& goal = *planner.find_voice("goal");
  EXPECT_EQ(goal.weight(), cfg.voices.goal.weight);
  goal.set_weight(0.5);
  EXPECT_EQ(goal.weight(), 0.5);
  const Evaluation& e = planner.evaluate(f.ctx({5.0, 1.0}), cfg.model.initial);
  for (size_t k = 0; k < 9; ++k) EXPECT_EQ(e.weighted(k, 0), 0.5 * e.raw(k, 0));
}

}  // namespace
}  // namespace aif
