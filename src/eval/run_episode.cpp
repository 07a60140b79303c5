// One episode of `aif eval`: its scene and seed, the run, and its metrics against the oracle.
#include "aif/eval/runner.hpp"

#include <chrono>

#include "aif/episode.hpp"
#include "aif/oracle.hpp"

namespace aif::eval {

namespace {

// The oracle's length of what the episode left undone (soft-SPL): from where it ended home, with
// the object; else to where the object started and from there home. -1 if no path.
double remaining_task(const Oracle& oracle, const EpisodeSummary& s, const OraclePath& round_trip) {
  if (s.success) return 0.0;
  if (!round_trip.reachable) return -1.0;
  if (s.ended_with_object) {
    const OraclePath home = oracle.shortest_path(s.final_position, s.home);
    return home.reachable ? home.length : -1.0;
  }
  const OraclePath to_object = oracle.shortest_path(s.final_position, s.object_start);
  return to_object.reachable ? to_object.length + 0.5 * round_trip.length : -1.0;
}

// Episode `index`'s seed: the suite's own, else derived from the run seed.
uint64_t seed_of(const EvalSpec& spec, int index) {
  if (spec.scenes.kind == SceneSet::Kind::kSuite)
    return spec.scenes.suite.episodes.at(static_cast<size_t>(index)).seed;
  return episode_seed(spec.seed, index);
}

}  // namespace

EpisodeMetrics run_episode(const EvalSpec& spec, int index) {
  const auto t0 = std::chrono::steady_clock::now();
  double coverage = 0.0;
  const Scene scene = episode_scene(spec, index, &coverage);
  Episode episode(spec.config, scene, seed_of(spec, index));
  episode.run();
  const EpisodeSummary s = episode.summary();
  const Oracle oracle(scene, spec.config.robot.radius);
  const OraclePath best = oracle.round_trip(s.home, s.object_start);
  EpisodeMetrics m = episode_metrics(s, best.reachable ? best.length : -1.0,
                                     remaining_task(oracle, s, best));
  m.index = index;
  const SceneSet& set = spec.scenes;
  m.family = episode_family(set, spec.config, index);
  switch (set.kind) {
    case SceneSet::Kind::kDefault: m.scene = "default"; break;
    case SceneSet::Kind::kRandom:
      m.scene = "random";
      m.scene_seed = scene_seed(spec.seed, index);
      break;
    case SceneSet::Kind::kFiles: m.scene = set.names[static_cast<size_t>(index) % set.names.size()]; break;
    case SceneSet::Kind::kSuite: {
      // Its file in the suite and the room seed it was made from, for replaying it by hand.
      const SuiteEpisode& e = set.suite.episodes[static_cast<size_t>(index)];
      const SuiteScene& file = set.suite.scenes[static_cast<size_t>(e.scene)];
      m.scene = file.file;
      m.scene_seed = file.seed;
      break;
    }
  }
  m.clutter = coverage;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace aif::eval
