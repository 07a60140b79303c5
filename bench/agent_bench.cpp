// The agent's per-step costs beside the rays: the map update (sec 6.2-6.4) and the planner
// (sec 8-9), on beliefs recorded from a real episode of the default room; and the navigator's
// questions to its distance field, on a belief recorded from a navigator episode.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "aif/belief.hpp"
#include "agent/distance_field.hpp"
#include "aif/episode.hpp"
#include "aif/planner.hpp"
#include "aif/presets.hpp"
#include "planner/policy_posterior.hpp"

namespace aif {
namespace {

// Poses and scans of one default episode, and the belief halfway through it.
struct Recording {
  Config config;
  int midway_step = 150;
  bool reached = false;  // the episode lasted to midway_step
  std::vector<Pose2> poses;
  std::vector<std::vector<double>> scans;
  Belief midway = make_belief(GridGeometry{});
  Observation observation;
  Vec2 goal;

  Recording() : Recording(Config{}, 150) {}
  Recording(const Config& c, int at) : config(c), midway_step(at) {
    Episode e(config, default_scene(), 3);
    e.calibrate();
    while (!e.done()) {
      poses.push_back(e.plant_state().pose());
      e.step();
      scans.push_back(e.observation().ranges);
      if (e.steps_taken() == midway_step) {
        reached = true;
        midway = e.belief();
        observation = e.observation();
        goal = e.goal();
      }
    }
  }
};

const Recording& recording() {
  static const Recording r;
  return r;
}

// A navigator episode (its episodes are shorter: 120 steps or so to the object).
const Recording& navigator_recording() {
  static const Recording r = [] {
    Config c;
    apply_preset("navigator", c);
    return Recording(c, 60);
  }();
  return r;
}

// The navigator's field over the recorded belief, toward the recorded goal, aimed at the
// robot as the planner aims it and finished (every value final): what the questions cost
// when no search is left to do.
DistanceField settled_field(const Recording& r) {
  const NavigationConfig& nav = r.config.navigation;
  DistanceField f(r.midway.grid, DistanceFieldParams{nav.lethal, nav.inflation,
                                                     nav.inflation_cost, nav.unknown_cost,
                                                     nav.goal_reach});
  f.reset(r.midway, r.goal);
  f.aim({r.midway.mu.x, r.midway.mu.y}, 0.3);
  benchmark::DoNotOptimize(f.values());
  return f;
}

void BM_MapUpdate(benchmark::State& state) {
  const Recording& r = recording();
  const RayFan fan = make_ray_fan(r.config.sensing);
  Belief b = make_belief(r.midway.grid);
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % r.poses.size();
    integrate_scan(b, r.config.map, r.poses[i], fan, r.scans[i], r.config.sensing.range);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MapUpdate);

// The same scans with the change journal on, as the navigator's distance field keeps it (and
// empties it each step).
void BM_MapUpdateJournaled(benchmark::State& state) {
  const Recording& r = recording();
  const RayFan fan = make_ray_fan(r.config.sensing);
  Belief b = make_belief(r.midway.grid);
  b.journal_enabled = true;
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % r.poses.size();
    if (i == 0) b = make_belief(r.midway.grid), b.journal_enabled = true;  // the map fills again
    integrate_scan(b, r.config.map, r.poses[i], fan, r.scans[i], r.config.sensing.range);
    b.class_changes.clear();
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MapUpdateJournaled);

void BM_VisitUpdate(benchmark::State& state) {
  const Recording& r = recording();
  Belief b = r.midway;
  size_t k = 0;
  for (auto _ : state) {
    const Pose2& p = r.poses[k++ % r.poses.size()];
    update_visits(b, r.config.map, {p.x, p.y});
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_VisitUpdate);

// Evaluates the nine candidates over and over (BM_Planner, BM_NavigatorPlanner).
void evaluate_repeatedly(benchmark::State& state, const Recording& r, const PlanningContext& ctx) {
  Planner planner(r.config, make_primitives(r.config.primitives));
  for (auto _ : state) {
    const Evaluation& e = planner.evaluate(ctx, r.config.model.initial);
    benchmark::DoNotOptimize(e.best);
  }
}

void BM_Planner(benchmark::State& state) {
  const Recording& r = recording();
  evaluate_repeatedly(state, r, PlanningContext{r.midway, r.observation, r.goal});
}
BENCHMARK(BM_Planner);

// What softmax selection adds to a planned step: the posterior q over the nine candidates (with
// planner.precision set the planner forms it in evaluate) and the draw from it, against the same
// evaluation by argmin (Arg 0). Compare the difference with BM_EpisodeStep's time per step.
void BM_PlannerSelection(benchmark::State& state) {
  const Recording& r = recording();
  Config config = r.config;
  const bool softmax = state.range(0) == 1;
  if (softmax) {
    config.planner.selection = Selection::kSoftmax;
    config.planner.precision = 3.0;
  }
  Planner planner(config, make_primitives(config.primitives));
  const PlanningContext ctx{r.midway, r.observation, r.goal};
  double u = 0.0;
  for (auto _ : state) {
    const Evaluation& e = planner.evaluate(ctx, config.model.initial);
    int chosen = e.best;
    if (softmax) {
      u = u + 0.6180339887498949 < 1.0 ? u + 0.6180339887498949 : u - 0.3819660112501051;
      chosen = sample_policy(e.q, u);
    }
    benchmark::DoNotOptimize(chosen);
  }
  state.SetLabel(softmax ? "softmax" : "argmin");
}
BENCHMARK(BM_PlannerSelection)->Arg(0)->Arg(1);

// The posterior and the draw alone, on the nine totals of a real planning step: all that
// softmax selection adds to a step (BM_PlannerSelection's difference, without its noise).
void BM_PolicyPosterior(benchmark::State& state) {
  const Recording& r = recording();
  Planner planner(r.config, make_primitives(r.config.primitives));
  const std::vector<double> total = planner.evaluate(PlanningContext{r.midway, r.observation, r.goal},
                                                     r.config.model.initial).total;
  std::vector<double> log_q, q;
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(policy_posterior(total, 3.0, log_q, q));
    u = u + 0.6180339887498949 < 1.0 ? u + 0.6180339887498949 : u - 0.3819660112501051;
    benchmark::DoNotOptimize(sample_policy(q, u));
  }
}
BENCHMARK(BM_PolicyPosterior);

// The navigator's planner (the goal voice asks the field about every rollout) over a settled
// field: the questions and the voices, no search.
void BM_NavigatorPlanner(benchmark::State& state) {
  const Recording& r = navigator_recording();
  if (!r.reached) return state.SkipWithError("the navigator episode ended before its midway step");
  const DistanceField field = settled_field(r);
  evaluate_repeatedly(state, r, PlanningContext{r.midway, r.observation, r.goal, 0, &field});
}
BENCHMARK(BM_NavigatorPlanner);

// One question of the goal voice, distance and direction at once, at points around the robot.
void BM_FieldQuery(benchmark::State& state) {
  const Recording& r = navigator_recording();
  if (!r.reached) return state.SkipWithError("the navigator episode ended before its midway step");
  const DistanceField field = settled_field(r);
  const int lookahead = r.config.navigation.lookahead;
  Vec2 points[9];  // nine points 0.1 m from the robot, formed outside the timed loop
  for (int k = 0; k < 9; ++k)
    points[k] = {r.midway.mu.x + 0.1 * std::cos(0.7 * k), r.midway.mu.y + 0.1 * std::sin(0.7 * k)};
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.query(points[k++ % 9], lookahead));
  }
}
BENCHMARK(BM_FieldQuery);

// The navigator's field made afresh over the recorded belief (its costs from the map, the
// sources at the goal), with (range(0) = 1) or without (0) the search a question about the
// robot then runs: the two differ by the search, the work of a new goal. Reports the cells
// the search expands, so that time over expansions is the cost of one.
void BM_FieldSearch(benchmark::State& state) {
  const Recording& r = navigator_recording();
  if (!r.reached) return state.SkipWithError("the navigator episode ended before its midway step");
  const NavigationConfig& nav = r.config.navigation;
  DistanceField f(r.midway.grid, DistanceFieldParams{nav.lethal, nav.inflation,
                                                     nav.inflation_cost, nav.unknown_cost,
                                                     nav.goal_reach});
  const Vec2 robot{r.midway.mu.x, r.midway.mu.y};
  f.aim(robot, 0.3);
  const bool ask = state.range(0) != 0;
  long long expanded = 0;
  for (auto _ : state) {
    const long long before = f.expanded_cells();
    f.reset(r.midway, r.goal);
    if (ask) benchmark::DoNotOptimize(f.distance(robot));
    expanded += f.expanded_cells() - before;
  }
  state.counters["expanded"] =
      benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FieldSearch)->Arg(0)->Arg(1);

void BM_EpisodeStep(benchmark::State& state) {
  const Config config;
  const Scene scene = default_scene();
  uint64_t seed = 0;
  auto episode = std::make_unique<Episode>(config, scene, seed);
  for (auto _ : state) {
    if (episode->done()) {
      state.PauseTiming();
      episode = std::make_unique<Episode>(config, scene, ++seed);
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(episode->step().total);
  }
}
BENCHMARK(BM_EpisodeStep);

}  // namespace
}  // namespace aif
