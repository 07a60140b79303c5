// The frontier baseline of the object search (controllers/frontier.hpp): frontier cells and the
// nearest one on a tiny map, the waypoint along the path, and one episode.
#include "controllers/frontier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aif/episode.hpp"

namespace aif {
namespace {

// A 5 x 1 corridor of 1 m cells: observed free but for the last cell, never observed.
Belief frontier_corridor() {
  Belief m = make_belief(GridGeometry{5, 1, 5.0, 1.0});
  for (int i = 0; i < 4; ++i) m.uncertainty[static_cast<size_t>(i)] = 0.5;  // observed; L = 0: free
  return m;
}

TEST(Frontier, AFreeCellBesideTheUnknownIsAFrontier) {
  const Belief m = frontier_corridor();
  EXPECT_FALSE(is_frontier(m, 0));
  EXPECT_FALSE(is_frontier(m, 2));
  EXPECT_TRUE(is_frontier(m, 3));   // beside the never-observed cell 4
  EXPECT_FALSE(is_frontier(m, 4));  // unknown itself
}

TEST(Frontier, TheNearestByCostToGoWinsAndOccupiedCellsAreNone) {
  // A 5 x 5 map, all observed free but the corners (0,4) and (4,4), never observed, and
  // (0,3) occupied (not a frontier though beside (0,4)). Frontiers: (1,4), (3,4) and (4,3).
  Belief m = make_belief(GridGeometry{5, 5, 5.0, 5.0});
  for (int k = 0; k < 25; ++k) m.uncertainty[static_cast<size_t>(k)] = 0.5;
  m.uncertainty[static_cast<size_t>(m.grid.index(0, 4))] = 1.0;
  m.uncertainty[static_cast<size_t>(m.grid.index(4, 4))] = 1.0;
  m.logodds_steps[static_cast<size_t>(m.grid.index(0, 3))] = 10;
  EXPECT_FALSE(is_frontier(m, m.grid.index(0, 3)));
  EXPECT_TRUE(is_frontier(m, m.grid.index(1, 4)));
  EXPECT_TRUE(is_frontier(m, m.grid.index(3, 4)));
  EXPECT_TRUE(is_frontier(m, m.grid.index(4, 3)));
  // Cost-to-go from a robot at (4, 0) (Manhattan, for the test): (4,3) is 3 away, (3,4) 5,
  // (1,4) 7.
  std::vector<double> d(25);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) d[static_cast<size_t>(m.grid.index(i, j))] = std::abs(i - 4) + j;
  EXPECT_EQ(nearest_frontier(m, d, 0.0), m.grid.index(4, 3));
  // Passed over when nearer than min_distance; unreachable ones never count.
  EXPECT_EQ(nearest_frontier(m, d, 4.0), m.grid.index(3, 4));
  d[static_cast<size_t>(m.grid.index(3, 4))] = INFINITY;
  EXPECT_EQ(nearest_frontier(m, d, 4.0), m.grid.index(1, 4));
  EXPECT_FALSE(nearest_frontier(m, d, 8.0).has_value());
}

TEST(Frontier, TheWaypointLiesOnThePathAboutTheLookaheadAway) {
  const GridGeometry g{5, 1, 5.0, 1.0};
  const std::vector<double> d = {0.0, 1.0, 2.0, 3.0, 4.0};  // the robot in cell 0
  const Vec2 w = frontier_waypoint(g, d, 4, 1.5);
  EXPECT_DOUBLE_EQ(w.x, 1.5);  // cell 1: the first with cost <= 1.5
  const Vec2 near = frontier_waypoint(g, d, 1, 1.5);
  EXPECT_DOUBLE_EQ(near.x, 1.5);  // the target itself
}

TEST(Frontier, AnEpisodeFindsAndFetchesTheObject) {
  Config cfg;
  cfg.task.object_known = false;
  cfg.controller.kind = ControllerKind::kFrontier;
  Episode e(cfg, default_scene(), 0);
  e.calibrate();
  bool frontier_policy = false;
  while (!e.done()) frontier_policy = e.step().policy == "frontier" || frontier_policy;
  EXPECT_TRUE(frontier_policy);
  const EpisodeSummary s = e.summary();
  EXPECT_GE(s.detection_step, 0);
  EXPECT_TRUE(s.success);
}

}  // namespace
}  // namespace aif
