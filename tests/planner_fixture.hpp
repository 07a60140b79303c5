// A planner over the default primitives for tests of how the planner and the commitment rule use
// voice scores: the robot at (1, 1) facing +x, nothing near (min range 4 m), the goal at (5, 1).
// A test adds its own voice and may switch the built-in ones off.
#pragma once

#include "aif/belief.hpp"
#include "aif/config.hpp"
#include "aif/observation.hpp"
#include "aif/planner.hpp"

namespace aif::testing_fixtures {

struct PlannerFixture {
  Config cfg;
  Planner planner{cfg, make_primitives(cfg.primitives)};
  Belief belief = make_belief(GridGeometry{72, 72, 6.0, 6.0});
  Observation obs;
  PlannerFixture() {
    belief.mu = {1.0, 1.0, 0.0, 0.0, 0.0};
    obs.min_range = 4.0;  // nothing near: the safety voice vetoes nothing
  }
  const Evaluation& evaluate() {
    return planner.evaluate(PlanningContext{belief, obs, {5.0, 1.0}}, cfg.model.initial);
  }
};

}  // namespace aif::testing_fixtures
