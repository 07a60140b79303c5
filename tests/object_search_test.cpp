// The object search end to end (task.object_known: false): on the default room the agent finds
// the object by sensing, picks it up and brings it home; the belief's entropy falls from the
// uniform prior's; one seed gives one episode. With the object known (the paper) nothing of
// the search runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "aif/episode.hpp"
#include "aif/object_belief.hpp"
#include "aif/presets.hpp"
#include "episode/episode_state.hpp"

namespace aif {
namespace {

Config search_config(const std::string& preset) {
  Config cfg;
  apply_preset(preset, cfg);
  cfg.task.object_known = false;
  return cfg;
}

struct SearchRun {
  EpisodeSummary summary;
  std::vector<double> entropy;   // per step
  int grasp_before_detection = 0;
};

SearchRun run_search(const Config& cfg, uint64_t seed) {
  Episode e(cfg, default_scene(), seed);
  e.calibrate();
  SearchRun out;
  while (!e.done()) {
    const StepRecord& r = e.step();
    out.entropy.push_back(r.object_entropy);
    const int detected = e.state().summary.detection_step;
    if (r.phase == Phase::kGrasp && (detected < 0 || r.step < detected)) ++out.grasp_before_detection;
  }
  out.summary = e.summary();
  return out;
}

TEST(ObjectSearch, TheScenePriorIsTheBeliefAtTheStart) {
  Scene scene = default_scene();
  scene.object_prior = ObjectPrior{
      .background = 1.0, .regions = {{.center = {4.8, 4.8}, .size = {1.0, 1.0}, .yaw_deg = 0.0, .weight = 50.0}}};
  const Config cfg = search_config("navigator");
  const Episode e(cfg, scene, 3);
  const ObjectBelief& b = e.state().search->belief;
  EXPECT_EQ(b.probability, prior_probability(b.grid, *scene.object_prior));
  EXPECT_EQ(b.prior, b.probability);
  // Without a prior in the scene: uniform.
  const Episode plain(cfg, default_scene(), 3);
  EXPECT_TRUE(plain.state().search->belief.prior.empty());
  EXPECT_EQ(plain.state().search->belief.probability.front(), 1.0 / (72.0 * 72.0));
}

TEST(ObjectSearch, TheSearchGoalGoesWhereThePriorIs) {
  // Most of the prior's weight in a 1.5 m square at one corner or another: from the first step
  // the search goal lies in that square, wherever the object is.
  const Config cfg = search_config("navigator");
  for (const std::array<double, 2> centre : {std::array{4.8, 4.8}, std::array{4.8, 1.0}, std::array{1.0, 5.0}}) {
    Scene scene = default_scene();
    scene.object_prior = ObjectPrior{
        .background = 1.0, .regions = {{.center = centre, .size = {1.5, 1.5}, .yaw_deg = 0.0, .weight = 200.0}}};
    Episode e(cfg, scene, 0);
    e.calibrate();
    e.step();
    const Vec2 goal = e.state().search->goal;
    EXPECT_LE(std::abs(goal.x - centre[0]), 0.75) << centre[0] << ", " << centre[1];
    EXPECT_LE(std::abs(goal.y - centre[1]), 0.75) << centre[0] << ", " << centre[1];
  }
}

TEST(ObjectSearch, OnlyASearchGoalIsKeptByTheHysteresis) {
  // The goal of the last step is offered to the hysteresis only when it was a search goal: not
  // the estimate while tracking, not a frontier baseline's waypoint.
  Config cfg = search_config("navigator");
  Episode e(cfg, default_scene(), 0);
  e.calibrate();
  bool searched = false, tracked = false;
  while (!e.done() && !e.has_object()) {
    e.step();
    const ObjectSearch& s = *e.state().search;
    EXPECT_EQ(s.searching, !s.belief.tracking) << "step " << e.steps_taken();
    searched = searched || s.searching;
    tracked = tracked || s.belief.tracking;
  }
  EXPECT_TRUE(searched);
  EXPECT_TRUE(tracked);
  cfg.controller.kind = ControllerKind::kFrontier;
  Episode f(cfg, default_scene(), 0);
  f.calibrate();
  for (int k = 0; k < 20 && !f.done(); ++k) {
    f.step();
    EXPECT_FALSE(f.state().search->searching) << "step " << f.steps_taken();
  }
}

TEST(ObjectSearch, DefaultAgentFindsTheObjectAndSucceeds) {
  const Config cfg = search_config("default");
  const double prior = std::log2(static_cast<double>(cfg.map.cells * cfg.map.cells));
  for (uint64_t seed : {0u, 1u, 2u, 3u}) {
    const SearchRun r = run_search(cfg, seed);
    const EpisodeSummary& s = r.summary;
    EXPECT_TRUE(s.success) << "seed " << seed << ": " << s.reason();
    ASSERT_GE(s.detection_step, 0) << "seed " << seed;
    EXPECT_LT(s.detection_step, s.pickup_step) << "seed " << seed;
    EXPECT_EQ(r.grasp_before_detection, 0) << "seed " << seed;
    // The first look already rules out part of the room; seeing the object collapses the belief.
    ASSERT_FALSE(r.entropy.empty());
    EXPECT_LT(r.entropy.front(), prior);
    EXPECT_GT(r.entropy.front(), prior - 1.0);
    EXPECT_LT(r.entropy[static_cast<size_t>(s.detection_step)], 2.0) << "seed " << seed;
  }
}

TEST(ObjectSearch, NavigatorFindsTheObjectAndSucceeds) {
  const Config cfg = search_config("navigator");
  for (uint64_t seed : {0u, 1u}) {
    const SearchRun r = run_search(cfg, seed);
    EXPECT_TRUE(r.summary.success) << "seed " << seed << ": " << r.summary.reason();
    EXPECT_GE(r.summary.detection_step, 0) << "seed " << seed;
  }
}

TEST(ObjectSearch, ASlippedObjectIsFetchedAgain) {
  Config cfg = search_config("default");
  cfg.faults.slip_step = 0;  // as soon as it is held
  for (uint64_t seed : {0u, 1u}) {
    const SearchRun r = run_search(cfg, seed);
    ASSERT_EQ(r.summary.faults.size(), 1u) << "seed " << seed;
    EXPECT_EQ(r.summary.faults[0].kind, FaultKind::kSlip);
    EXPECT_TRUE(r.summary.success) << "seed " << seed << ": " << r.summary.reason();
    EXPECT_GE(r.summary.grasp_attempts, 2);
  }
}

TEST(ObjectSearch, OneSeedGivesOneEpisode) {
  const Config cfg = search_config("default");
  const SearchRun a = run_search(cfg, 5), b = run_search(cfg, 5);
  EXPECT_EQ(a.summary.steps, b.summary.steps);
  EXPECT_EQ(a.summary.detection_step, b.summary.detection_step);
  EXPECT_EQ(a.summary.path_length_m, b.summary.path_length_m);
  EXPECT_EQ(a.entropy, b.entropy);
}

// The summary's entropy series (what `aif eval` keeps per episode): the entropy after rows 0,
// 10, 20, ... and after the last row, each the steps.csv value of its row.
TEST(ObjectSearch, SummaryKeepsTheEntropyEveryTenStepsAndAfterTheLast) {
  Config cfg = search_config("navigator");
  for (const int max_steps : {37, 41, 1}) {
    cfg.task.max_steps = max_steps;  // 37: the last row (36) is not sampled; 41: row 40 is
    const SearchRun r = run_search(cfg, 2);
    const std::vector<double>& h = r.summary.object_entropy;
    ASSERT_EQ(static_cast<int>(r.entropy.size()), r.summary.steps);
    const int steps = r.summary.steps;
    const size_t expected = static_cast<size_t>((steps - 1 + kObjectEntropyEvery - 1) / kObjectEntropyEvery + 1);
    ASSERT_EQ(h.size(), expected) << "max_steps " << max_steps;
    for (size_t k = 0; k < h.size(); ++k) {
      const size_t row = std::min(k * kObjectEntropyEvery, static_cast<size_t>(steps - 1));
      EXPECT_EQ(h[k], r.entropy[row]) << "entry " << k << ", max_steps " << max_steps;
    }
  }
}

TEST(ObjectSearch, KnownObjectRunsNoSearch) {
  const Config cfg;  // task.object_known: true, the paper
  ASSERT_TRUE(cfg.task.object_known);
  Episode e(cfg, default_scene(), 3);
  EXPECT_FALSE(e.state().search.has_value());
  e.run();
  EXPECT_TRUE(e.summary().success);
  EXPECT_EQ(e.summary().detection_step, -1);
  EXPECT_TRUE(e.summary().object_entropy.empty());
}

TEST(ObjectSearch, NeverDetectedLeavesNoDetectionStep) {
  Config cfg = search_config("default");
  cfg.task.detection.miss_probability = 1.0;  // a blind detector
  cfg.task.max_steps = 300;
  Episode e(cfg, default_scene(), 0);
  e.run();
  const EpisodeSummary s = e.summary();
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.detection_step, -1);
  EXPECT_EQ(s.pickup_step, -1);
  EXPECT_EQ(s.grasp_attempts, 0);
}

}  // namespace
}  // namespace aif
