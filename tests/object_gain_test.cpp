// The object search's information-gain term of the epistemic voice (docs/object-search.md):
// the closed form against a brute-force expectation over the outcomes on a tiny grid and a case
// by hand, the visible region per the belief map, and the voice's use of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "aif/belief.hpp"
#include "aif/object_belief.hpp"
#include "aif/rng.hpp"
#include "voices/epistemic.hpp"
#include "voices/object_sight.hpp"

namespace aif {
namespace {

// H(b) - E_report[H(b | report)] by enumeration of the two outcomes of one look at `in_view`
// (report / no report), each posterior by Bayes' rule cell by cell, with P(report | k in V) =
// (1 - miss) + miss alpha and P(report | k not in V) = alpha.
double gain_by_enumeration(const std::vector<double>& prior, const std::vector<bool>& in_view,
                           double miss, double alpha) {
  double expected_h = 0.0;
  for (bool report : {true, false}) {
    std::vector<double> post(prior.size());
    double outcome = 0.0;  // P(this outcome)
    for (size_t k = 0; k < prior.size(); ++k) {
      const double p_report = in_view[k] ? (1.0 - miss) + miss * alpha : alpha;
      post[k] = prior[k] * (report ? p_report : 1.0 - p_report);
      outcome += post[k];
    }
    if (outcome <= 0.0) continue;
    for (double& p : post) p /= outcome;
    expected_h += outcome * entropy_bits(post);
  }
  return entropy_bits(prior) - expected_h;
}

TEST(ObjectGain, MatchesTheBruteForceExpectationOnATinyGrid) {
  // A 3 x 3 belief, not uniform, and a visible region of four cells.
  const std::vector<double> prior = {0.02, 0.08, 0.10, 0.05, 0.25, 0.15, 0.05, 0.20, 0.10};
  const std::vector<bool> in_view = {false, true, true, false, true, false, false, true, false};
  double p_v = 0.0;
  for (size_t k = 0; k < prior.size(); ++k)
    if (in_view[k]) p_v += prior[k];
  ASSERT_NEAR(p_v, 0.63, 1e-12);
  for (double miss : {0.0, 0.1, 0.5, 0.9})
    for (double alpha : {0.0, 0.05, 0.3})
      EXPECT_NEAR(expected_information_gain(p_v, miss, alpha),
                  gain_by_enumeration(prior, in_view, miss, alpha), 1e-12)
          << "miss " << miss << " alpha " << alpha;
}

TEST(ObjectGain, TheNoDetectionPosteriorIsTheBeliefUpdate) {
  // The no-report outcome of the enumeration above is update_without_detection's posterior, and
  // the report outcome (alpha = 0) is the belief restricted to V: one look, both outcomes.
  ObjectBelief b = make_object_belief(GridGeometry{2, 2, 2.0, 2.0});
  const std::vector<int> visible = {0, 1};
  const double miss = 0.5;
  const double h0 = b.entropy_bits;  // 2 bits
  ObjectBelief none = b;
  update_without_detection(none, visible, miss);
  // [1/8, 1/8, 1/4, 1/4] / 0.75 = [1/6, 1/6, 1/3, 1/3]: H = 1/3 log2 6 + 2/3 log2 3.
  EXPECT_NEAR(none.entropy_bits, std::log2(6.0) / 3.0 + 2.0 * std::log2(3.0) / 3.0, 1e-12);
  // After a report: [1/2, 1/2, 0, 0], H = 1 bit. P(no report) = 1 - (1 - m) p_V = 0.75.
  const double expected = 0.75 * none.entropy_bits + 0.25 * 1.0;
  EXPECT_NEAR(expected_information_gain(0.5, miss, 0.0), h0 - expected, 1e-12);
}

TEST(ObjectGain, HandComputedCases) {
  // Four equal cells, one in view, a perfect detector: IG = h(1/4) = 0.811278 bits (the
  // report's entropy: the look settles whether the object is there).
  EXPECT_NEAR(expected_information_gain(0.25, 0.0, 0.0), 0.8112781244591328, 1e-12);
  // Two of four in view, miss 0.5: P(report) = 1/4, IG = h(1/4) - 1/2 h(1/2) = 0.311278.
  EXPECT_NEAR(expected_information_gain(0.5, 0.5, 0.0), 0.3112781244591328, 1e-12);
  // Nothing to learn: no mass in view, or all of it (a sure report but for the miss, which is
  // the same wherever in V the object is), or a detector that always misses.
  EXPECT_DOUBLE_EQ(expected_information_gain(0.0, 0.1, 0.0), 0.0);
  EXPECT_NEAR(expected_information_gain(1.0, 0.1, 0.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(expected_information_gain(0.5, 1.0, 0.0), 0.0);
  // More mass in view, more to learn, up to p_V (1 - m) = 1/2.
  EXPECT_LT(expected_information_gain(0.1, 0.1, 0.0), expected_information_gain(0.4, 0.1, 0.0));
}

// A 10 x 10 map of 1 m cells with a believed-occupied wall at column 3, rows 4 to 6.
Belief map_with_short_wall() {
  Belief m = make_belief(GridGeometry{10, 10, 10.0, 10.0});
  for (int j = 4; j <= 6; ++j) {
    const auto k = static_cast<size_t>(m.grid.index(3, j));
    m.logodds_steps[k] = 10;
    m.uncertainty[k] = 0.0;
  }
  return m;
}

TEST(ObjectSight, RangeFieldOfViewAndTheMapsObstacles) {
  const Belief m = map_with_short_wall();
  DetectionConfig det;
  det.range = 5.0;
  det.fov_deg = 60.0;
  const std::vector<double> uniform(100, 0.01);
  ObjectSight sight;
  sight.begin(100);
  // From (0.5, 5.5) facing +x.
  const double mass = sight.look(m, det, {0.5, 5.5, 0.0}, uniform);
  auto seen = [&](int i, int j) { return sight.marked(m.grid.index(i, j)); };
  EXPECT_TRUE(seen(1, 5));
  EXPECT_TRUE(seen(2, 5));
  EXPECT_TRUE(seen(3, 5));   // the obstacle's own cell: an object against it is visible
  EXPECT_FALSE(seen(4, 5));  // behind it
  EXPECT_TRUE(seen(4, 8));   // past the wall's end, within 30 degrees of the heading
  EXPECT_FALSE(seen(7, 8));  // beyond range (6.9 m)
  EXPECT_FALSE(seen(1, 9));  // outside the field of view (76 degrees off the heading)
  int count = 0;
  for (int k = 0; k < 100; ++k) count += sight.marked(k) ? 1 : 0;
  EXPECT_NEAR(mass, 0.01 * count, 1e-12);
  // A second look over the same cells adds nothing; a new region starts empty.
  EXPECT_DOUBLE_EQ(sight.look(m, det, {0.5, 5.5, 0.0}, uniform), 0.0);
  sight.begin(100);
  EXPECT_FALSE(sight.marked(m.grid.index(1, 5)));
}

// look() by its definition: each sample's cell as floor(x / cell width), floor(y / cell height)
// (floor_to_int: a NaN lies outside),
// the march stopped by the first cell outside the grid or believed occupied. Returns the cells
// marked, in order, and the mass they hold.
std::pair<std::vector<int>, double> look_by_division(const Belief& map, const DetectionConfig& cfg,
                                                     const Pose2& pose,
                                                     const std::vector<double>& probability) {
  const GridGeometry& g = map.grid;
  const double cell = std::min(g.cell_w(), g.cell_h());
  const double fov = deg_to_rad(cfg.fov_deg);
  const double step = 0.5 * cell;
  const int rays = std::max(2, static_cast<int>(std::ceil(fov * cfg.range / cell)) + 1);
  const int samples = static_cast<int>(std::floor(cfg.range / step));
  std::vector<char> marked(probability.size(), 0);
  std::vector<int> order;
  double mass = 0.0;
  for (int r = 0; r < rays; ++r) {
    const double a = pose.theta - 0.5 * fov + fov * r / static_cast<double>(rays - 1);
    const double c = std::cos(a), s = std::sin(a);
    for (int k = 1; k <= samples; ++k) {
      const double x = pose.x + k * step * c, y = pose.y + k * step * s;
      const int i = GridGeometry::floor_to_int(x / g.cell_w());
      const int j = GridGeometry::floor_to_int(y / g.cell_h());
      if (!g.inside(i, j)) break;
      const auto u = static_cast<size_t>(g.index(i, j));
      if (!marked[u]) {
        marked[u] = 1;
        order.push_back(static_cast<int>(u));
        mass += probability[u];
      }
      if (cell_class(map, u) == CellClass::kOccupied) break;
    }
  }
  return {order, mass};
}

// The march finds its cells by walking the grid's cell edges rather than dividing: the same
// cells, and the same mass to the bit, on grids whose cells are not binary fractions (one
// ObjectSight over all of them, in turns, so its edges and the ray fans it keeps per heading
// must follow the grid and the detector), from poses anywhere (on cell edges, outside the
// grid), headings along the axes and headings looked along before.
TEST(ObjectSight, LookMarksTheCellsOfADivisionPerSample) {
  Rng rng(41);
  const GridGeometry grids[] = {{72, 72, 6.0, 6.0}, {37, 23, 5.3, 3.1}, {10, 10, 10.0, 10.0}};
  int cells = 0;
  ObjectSight sight;
  for (int trial = 0; trial < 120; ++trial) {
    const GridGeometry& g = grids[trial % 3];
    {
      Belief m = make_belief(g);
      for (size_t k = 0; k < m.logodds_steps.size(); ++k)
        if (rng.uniform01() < 0.03) {
          m.logodds_steps[k] = 10;
          m.uncertainty[k] = 0.0;
        }
      std::vector<double> probability(static_cast<size_t>(g.size()));
      for (double& p : probability) p = rng.uniform01();
      DetectionConfig det;
      det.range = rng.uniform(0.5, 4.0);
      det.fov_deg = rng.uniform(10.0, 180.0);
      Pose2 before{0.0, 0.0, 0.0};
      for (int look = 0; look < 10; ++look) {
        Pose2 pose{rng.uniform(-0.2, g.width + 0.2), rng.uniform(-0.2, g.height + 0.2),
                   rng.uniform(-kPi, kPi)};
        if (look == 8) pose.theta = before.theta;  // a heading looked along before (kept fans)
        before = pose;
        if (look % 3 == 0) pose.x = g.cell_w() * static_cast<int>(rng.uniform(0.0, g.nx));
        if (look % 4 == 0) pose.y = g.cell_h() * static_cast<int>(rng.uniform(0.0, g.ny));
        if (look % 5 == 0) pose.theta = kPi / 2 * static_cast<int>(rng.uniform(-2.0, 2.0));
        sight.begin(probability.size());
        if (look == 9) pose.theta = std::numeric_limits<double>::quiet_NaN();  // sees nothing
        const double mass = sight.look(m, det, pose, probability);
        const auto [want, want_mass] = look_by_division(m, det, pose, probability);
        int marked = 0;
        for (int k = 0; k < g.size(); ++k) marked += sight.marked(k);
        EXPECT_EQ(marked, static_cast<int>(want.size()));
        for (int k : want) EXPECT_TRUE(sight.marked(k)) << "cell " << k;
        EXPECT_EQ(mass, want_mass);  // the same cells, summed in the same order
        cells += marked;
        if (::testing::Test::HasFailure()) return;
      }
    }
  }
  EXPECT_GT(cells, 50000);
}

TEST(ObjectSight, TheEpistemicVoicePrefersTheRolloutThatLooksWhereTheMassIs) {
  Belief m = make_belief(GridGeometry{10, 10, 10.0, 10.0});
  Observation obs;
  ObjectBelief b = make_object_belief(m.grid);
  // All the mass in the right half (x > 5).
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) b.probability[static_cast<size_t>(m.grid.index(i, j))] = i >= 5 ? 0.02 : 0.0;
  DetectionConfig det;
  det.range = 3.0;
  EpistemicVoiceConfig cfg;
  cfg.object_gain_weight = 2.0;
  cfg.object_gain_room_area = 100.0;  // the map's own area: a scale of exactly 1
  EpistemicVoice v(cfg);
  Rollout east, west;
  east.states = {{5.0, 5.0, 0.0}};
  west.states = {{5.0, 5.0, kPi}};
  // Without the object belief (the paper's task) the term is absent: the two score alike.
  PlanningContext paper{m, obs, {9.0, 5.0}};
  v.prepare(paper);
  const double plain = v.score(east, paper);
  EXPECT_DOUBLE_EQ(v.score(west, paper), plain);
  PlanningContext search{m, obs, {9.0, 5.0}};
  search.object_belief = &b;
  search.detection = &det;
  v.prepare(search);
  ObjectSight sight;
  sight.begin(100);
  const double mass = sight.look(m, det, {5.0, 5.0, 0.0}, b.probability);
  EXPECT_GT(mass, 0.0);
  EXPECT_NEAR(v.score(east, search),
              plain - 2.0 * expected_information_gain(mass, det.miss_probability, 0.0), 1e-12);
  EXPECT_DOUBLE_EQ(v.score(west, search), plain);  // it sees none of the mass
}

TEST(ObjectSight, TheTermsWeightGrowsWithTheMapsArea) {
  // A 10 x 10 m map: with the reference area 25 m^2 the weight counts 4 times, with 0 once.
  Belief m = make_belief(GridGeometry{10, 10, 10.0, 10.0});
  Observation obs;
  ObjectBelief b = make_object_belief(m.grid);
  DetectionConfig det;
  det.range = 3.0;
  PlanningContext search{m, obs, {9.0, 5.0}};
  search.object_belief = &b;
  search.detection = &det;
  Rollout east;
  east.states = {{5.0, 5.0, 0.0}};
  ObjectSight sight;
  sight.begin(100);
  const double gain = expected_information_gain(sight.look(m, det, {5.0, 5.0, 0.0}, b.probability),
                                                det.miss_probability, 0.0);
  ASSERT_GT(gain, 0.0);
  auto term = [&](double reference_area) {
    EpistemicVoiceConfig with, without;
    with.object_gain_weight = 2.0;
    with.object_gain_room_area = reference_area;
    without.object_gain_weight = 0.0;
    EpistemicVoice v(with), plain(without);
    v.prepare(search);
    plain.prepare(search);
    return plain.score(east, search) - v.score(east, search);
  };
  EXPECT_NEAR(term(25.0), 4.0 * 2.0 * gain, 1e-12);
  EXPECT_NEAR(term(0.0), 2.0 * gain, 1e-12);
  EXPECT_NEAR(term(100.0), 2.0 * gain, 1e-12);
}

}  // namespace
}  // namespace aif
