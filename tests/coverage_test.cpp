// The coverage baseline of the object search (controllers/coverage.hpp): the boustrophedon
// waypoints on a small extent, the sweep's advance past reached, unreachable and timed-out
// waypoints, and one episode.
#include "controllers/coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aif/episode.hpp"

namespace aif {
namespace {

TEST(Coverage, TheWaypointsRunTheLanesAlternately) {
  // A 6 x 4 m extent with 2 m spacing: lanes at y = 1, 3; columns at x = 1, 3, 5.
  const std::vector<Vec2> w = boustrophedon_waypoints(GridGeometry{6, 4, 6.0, 4.0}, 2.0);
  const std::vector<Vec2> want = {{1, 1}, {3, 1}, {5, 1}, {5, 3}, {3, 3}, {1, 3}};
  ASSERT_EQ(w.size(), want.size());
  for (size_t n = 0; n < w.size(); ++n) {
    EXPECT_DOUBLE_EQ(w[n].x, want[n].x) << n;
    EXPECT_DOUBLE_EQ(w[n].y, want[n].y) << n;
  }
  // An extent narrower than the spacing gets one lane through its middle.
  const std::vector<Vec2> narrow = boustrophedon_waypoints(GridGeometry{6, 1, 6.0, 1.0}, 2.0);
  ASSERT_EQ(narrow.size(), 3u);
  EXPECT_DOUBLE_EQ(narrow[0].y, 0.5);
}

// Cost-to-go from a robot at x = 0.5 of a 6 x 1 corridor of 1 m cells (the distance along it).
std::vector<double> corridor_cost() { return {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}; }

ControllerConfig sweep_config() {
  ControllerConfig c;
  c.coverage_reach = 0.5;
  c.coverage_patience = 3;
  return c;
}

TEST(Coverage, ReachedAndUnreachableWaypointsArePassed) {
  const GridGeometry g{6, 1, 6.0, 1.0};
  CoverageSweep s{.waypoints = {{0.5, 0.5}, {2.5, 0.5}, {4.5, 0.5}}};
  std::vector<double> d = corridor_cost();
  // The robot stands at the first: it is done, the second is the target.
  EXPECT_EQ(advance_coverage(s, g, d, {0.5, 0.5}, sweep_config()), g.index(2, 0));
  EXPECT_EQ(s.next, 1u);
  // The second becomes unreachable (mapped inside an obstacle): on to the third.
  d[2] = INFINITY;
  EXPECT_EQ(advance_coverage(s, g, d, {0.5, 0.5}, sweep_config()), g.index(4, 0));
  EXPECT_EQ(s.next, 2u);
  EXPECT_EQ(s.sweeps_done, 0);
}

TEST(Coverage, PatienceRunsOutAndTheSweepStartsAgain) {
  const GridGeometry g{6, 1, 6.0, 1.0};
  CoverageSweep s{.waypoints = {{2.5, 0.5}, {4.5, 0.5}}};
  const std::vector<double> d = corridor_cost();
  const Vec2 robot{0.5, 0.5};
  for (int n = 0; n < 3; ++n) EXPECT_EQ(advance_coverage(s, g, d, robot, sweep_config()), g.index(2, 0));
  // The fourth step on the first waypoint: given up, on to the second.
  EXPECT_EQ(advance_coverage(s, g, d, robot, sweep_config()), g.index(4, 0));
  for (int n = 0; n < 2; ++n) advance_coverage(s, g, d, robot, sweep_config());
  // The second runs out too: round again to the first, one sweep done.
  EXPECT_EQ(advance_coverage(s, g, d, robot, sweep_config()), g.index(2, 0));
  EXPECT_EQ(s.sweeps_done, 1);
}

TEST(Coverage, NoReachableWaypointGivesNone) {
  const GridGeometry g{6, 1, 6.0, 1.0};
  CoverageSweep s{.waypoints = {{2.5, 0.5}, {4.5, 0.5}}};
  std::vector<double> d(6, INFINITY);
  EXPECT_FALSE(advance_coverage(s, g, d, {0.5, 0.5}, sweep_config()).has_value());
  CoverageSweep none;
  EXPECT_FALSE(advance_coverage(none, g, d, {0.5, 0.5}, sweep_config()).has_value());
}

TEST(Coverage, IsAControllerChoice) {
  EXPECT_STREQ(to_string(ControllerKind::kCoverage), "coverage");
  EXPECT_EQ(parse_choice<ControllerKind>("coverage"), ControllerKind::kCoverage);
}

TEST(Coverage, AnEpisodeFindsAndFetchesTheObject) {
  Config cfg;
  cfg.task.object_known = false;
  cfg.controller.kind = ControllerKind::kCoverage;
  Episode e(cfg, default_scene(), 0);
  e.calibrate();
  bool coverage_policy = false;
  while (!e.done()) coverage_policy = e.step().policy == "coverage" || coverage_policy;
  EXPECT_TRUE(coverage_policy);
  const EpisodeSummary s = e.summary();
  EXPECT_GE(s.detection_step, 0);
  EXPECT_TRUE(s.success);
}

}  // namespace
}  // namespace aif
