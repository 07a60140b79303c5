// The evaluation's own costs beside the episodes: drawing a procedural room (with its oracle
// reachability check), the oracle's round trip on it, and one whole eval episode.
#include <benchmark/benchmark.h>

#include "aif/eval/runner.hpp"
#include "aif/oracle.hpp"
#include "aif/random_scene.hpp"

namespace {

void BM_RandomScene(benchmark::State& state) {
  aif::Config config;
  config.random_scene.clutter = static_cast<double>(state.range(0)) / 100.0;
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(aif::random_scene(config, seed++));
}
BENCHMARK(BM_RandomScene)->Arg(12)->Arg(25)->Unit(benchmark::kMicrosecond);

void BM_OracleRoundTrip(benchmark::State& state) {
  const aif::Config config;
  const aif::Scene scene = aif::random_scene(config, 1).scene;
  for (auto _ : state) {
    const aif::Oracle oracle(scene, config.robot.radius);
    benchmark::DoNotOptimize(oracle.round_trip({scene.home[0], scene.home[1]}, {scene.object[0], scene.object[1]}));
  }
}
BENCHMARK(BM_OracleRoundTrip)->Unit(benchmark::kMicrosecond);

void BM_FloorCoverage(benchmark::State& state) {
  const aif::Scene scene = aif::random_scene(aif::Config{}, 1).scene;
  for (auto _ : state) benchmark::DoNotOptimize(aif::floor_coverage(scene));
}
BENCHMARK(BM_FloorCoverage)->Unit(benchmark::kMicrosecond);

void BM_EvalEpisodeRandomRoom(benchmark::State& state) {
  aif::eval::EvalSpec spec;
  spec.scenes = aif::eval::load_scene_set("random", spec.config);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(aif::eval::run_episode(spec, i++));
}
BENCHMARK(BM_EvalEpisodeRandomRoom)->Unit(benchmark::kMillisecond);

}  // namespace
