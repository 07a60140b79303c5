// The agent's per-step costs beside the rays: the map update (sec 6.2-6.4) and the planner
// (sec 8-9), on beliefs recorded from a real episode of the default room.
#include <benchmark/benchmark.h>

#include <vector>

#include "aif/belief.hpp"
#include "aif/episode.hpp"
#include "aif/planner.hpp"

namespace aif {
namespace {

// Poses and scans of one default episode, and the belief halfway through it.
struct Recording {
  Config config;
  std::vector<Pose2> poses;
  std::vector<std::vector<double>> scans;
  Belief midway = make_belief(GridGeometry{});
  Observation observation;
  Vec2 goal;

  Recording() {
    Episode e(config, default_scene(), 3);
    e.calibrate();
    while (!e.done()) {
      poses.push_back(e.plant_state().pose());
      e.step();
      scans.push_back(e.observation().ranges);
      if (e.steps_taken() == 150) {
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

void BM_Planner(benchmark::State& state) {
  const Recording& r = recording();
  Planner planner(r.config, make_primitives(r.config.primitives));
  const PlanningContext ctx{r.midway, r.observation, r.goal};
  for (auto _ : state) {
    const Evaluation& e = planner.evaluate(ctx, r.config.model.initial);
    benchmark::DoNotOptimize(e.best);
  }
}
BENCHMARK(BM_Planner);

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
