// Rollouts of sec 8: the planner's, which share the turn of commands with one turn rate
// (rollout.hpp), equal the one-by-one rollouts of eqs (13)-(17) to the last bit, and carry
// their states' cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "aif/plant.hpp"
#include "aif/rollout.hpp"
#include "planner_fixture.hpp"

namespace aif {
namespace {

// Bitwise equality of two states (== would equate -0 and +0).
void expect_same_bits(const PlanarState& a, const PlanarState& b, const char* where, int h) {
  const double av[5] = {a.x, a.y, a.theta, a.v, a.omega}, bv[5] = {b.x, b.y, b.theta, b.v, b.omega};
  for (int c = 0; c < 5; ++c)
    EXPECT_EQ(std::bit_cast<uint64_t>(av[c]), std::bit_cast<uint64_t>(bv[c]))
        << where << ", state " << h << ", component " << c << ": " << av[c] << " vs " << bv[c];
}

TEST(Rollout, TheTurnAndTheDriveMakeTheMotionStep) {
  const MotionParams p{0.8, 0.35, 0.7, 0.45, 0.3};
  const PlanarState s{1.0, 2.0, 3.1, 0.4, 0.9};  // near +pi: the heading wraps
  const Command u{0.9, 0.75};
  const PlanarState whole = motion_step(p, s, u, 0.1, 0.3);
  const Turn t = turn_step(p, s.omega, s.theta, u.omega, 0.1);
  // By hand: omega' = 0.7 * 0.9 + 0.45 * 0.75 = 0.9675; theta' = 3.1 + 0.09675 - 2 pi.
  EXPECT_NEAR(t.omega, 0.9675, 1e-15);
  EXPECT_NEAR(t.theta, 3.19675 - 2.0 * kPi, 1e-12);
  expect_same_bits(whole, drive_step(p, s, u, 0.1, 0.3, std::cos(s.theta), std::sin(s.theta), t),
                   "drive_step", 0);
}

// Eqs (1)-(6) as the paper writes them, in one expression each (the form motion_step had
// before it was split into its turn and its drive).
PlanarState paper_step(const MotionParams& p, const PlanarState& s, Command u, double dt,
                       double drag_floor) {
  PlanarState n;
  n.v = p.a_v * s.v + p.b_v * u.v * std::max(drag_floor, 1.0 - p.d_turn * std::abs(u.omega));
  n.omega = p.a_w * s.omega + p.b_w * u.omega;
  n.x = s.x + n.v * std::cos(s.theta) * dt;
  n.y = s.y + n.v * std::sin(s.theta) * dt;
  n.theta = wrap_angle(s.theta + n.omega * dt);
  return n;
}

TEST(Rollout, AlongSharedHeadingsEqualsOneByOne) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const MotionParams m{0.8 + 0.15 * unit(rng), 0.4 + 0.3 * unit(rng), 0.7 + 0.2 * unit(rng),
                         0.5 + 0.3 * unit(rng), 0.3 + 0.2 * unit(rng)};
    const PlanarState start{3.0 + 2.0 * unit(rng), 3.0 + 2.0 * unit(rng), kPi * unit(rng),
                            unit(rng), 1.5 * unit(rng)};
    const int horizon = 1 + n % 9;
    // One turn rate, two speeds: the second rollout reuses the first's path.
    const double omega = n % 5 == 0 ? 0.0 : 1.2 * unit(rng);
    HeadingPath path;
    trace_headings(path, m, start, omega, horizon, 0.1, std::cos(start.theta),
                   std::sin(start.theta));
    for (const double v : {1.0 * unit(rng), 0.0}) {
      Rollout one_by_one, along;
      roll_out(one_by_one, m, start, {v, omega}, horizon, 0.1, 0.3);
      roll_out_along(along, path, m, start, {v, omega}, 0.1, 0.3);
      ASSERT_EQ(along.states.size(), static_cast<size_t>(horizon));
      PlanarState paper = start;
      for (int h = 0; h < horizon; ++h) {
        paper = paper_step(m, paper, {v, omega}, 0.1, 0.3);
        expect_same_bits(paper, one_by_one.states[static_cast<size_t>(h)], "roll_out", h);
        expect_same_bits(paper, along.states[static_cast<size_t>(h)], "roll_out_along", h);
      }
    }
  }
}

TEST(Rollout, ThePlannersRolloutsAreEachPrimitivesOwn) {
  testing_fixtures::PlannerFixture f;
  // Two more primitives whose turn rates differ only in the sign of zero: from a start with
  // heading and turn rate -0, the one's headings stay -0 and the other's become +0, so sharing
  // a path between them would show in the last bit.
  Config cfg = f.cfg;
  std::vector<Primitive> prims = make_primitives(cfg.primitives);
  prims.push_back({"minus_zero_turn", {0.5, -0.0}});
  prims.push_back({"plus_zero_turn", {0.5, 0.0}});
  Planner planner(cfg, prims);
  for (const PlanarState start : {PlanarState{2.0, 3.0, -3.05, 0.6, -0.8},  // wraps past -pi
                                  PlanarState{2.0, 3.0, -0.0, 0.6, -0.0}}) {
    f.belief.mu = start;
    planner.evaluate(PlanningContext{f.belief, f.obs, {5.0, 1.0}}, cfg.model.initial);
    ASSERT_EQ(planner.rollouts().size(), prims.size());
    for (size_t k = 0; k < prims.size(); ++k) {
      Rollout expected;
      const Command u = clip_command(prims[k].command, cfg.plant.v_cmd_max, cfg.plant.omega_cmd_max);
      roll_out(expected, cfg.model.initial, start, u, cfg.planner.horizon, cfg.world.dt,
               cfg.plant.drag_floor);
      const Rollout& r = planner.rollouts()[k];
      ASSERT_EQ(r.cells.size(), expected.states.size());
      for (size_t h = 0; h < expected.states.size(); ++h) {
        expect_same_bits(expected.states[h], r.states[h], prims[k].name.c_str(),
                         static_cast<int>(h));
        // The cells the voices read are the states' own.
        const GridGeometry& g = f.belief.grid;
        const int i = g.col(r.states[h].x), j = g.row(r.states[h].y);
        EXPECT_EQ(r.cells[h].i, i);
        EXPECT_EQ(r.cells[h].j, j);
        EXPECT_EQ(r.cells[h].k, g.index(i, j));
      }
    }
  }
}

TEST(Rollout, CellsAreOnlyTrustedForTheirGrid) {
  Rollout r;
  r.states = {{1.05, 2.05, 0.0, 0.0, 0.0}, {1.15, 2.05, 0.0, 0.0, 0.0}};
  const GridGeometry room{72, 72, 6.0, 6.0}, other{10, 10, 10.0, 10.0};
  locate_cells(r, room);
  EXPECT_EQ(CellsOn(r, room)[1].k, room.index(room.col(1.15), room.row(2.05)));
  EXPECT_EQ(CellsOn(r, other)[1].k, other.index(1, 2));  // not the room's cell
  roll_out(r, MotionParams{}, r.states[0], {1.0, 0.0}, 2, 0.1, 0.3);
  EXPECT_TRUE(r.cells.empty());  // new states: the old cells are gone
}

}  // namespace
}  // namespace aif
