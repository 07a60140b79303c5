// The constant half of an episode, after MuJoCo's mjModel / mjData split: what is fixed for the
// episode (config, scene, seed, the drawn start, the ray fan and the true occupancy the map is
// scored against). The changing half, EpisodeState, is the library's own
// (src/episode/episode_state.hpp): the front ends read it through Episode's accessors.
#pragma once

#include <cstdint>
#include <vector>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/observation.hpp"
#include "aif/scene.hpp"

namespace aif {

// Home and object positions for a seed: the scene's nominal ones jittered by +/- task.jitter,
// redrawn (deterministically) while they would not be valid; and a uniform start heading.
struct EpisodeStart {
  Vec2 home, object;
  double heading = 0.0;
};
EpisodeStart draw_episode_start(const Config& config, const Scene& scene, uint64_t seed);

struct EpisodeSetup {
  Config config;
  Scene scene;
  uint64_t seed = 0;
  EpisodeStart start;               // drawn once from the seed; the world is built around it
  RayFan ray_fan;                   // sec 5
  std::vector<uint8_t> true_map;    // true occupancy on the belief's grid (map scores)
};

}  // namespace aif
