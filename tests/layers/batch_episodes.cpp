// Links against aif_batch alone (tests/CMakeLists.txt): the batch of episodes needs the core
// and threads, none of the io, eval or render layers. Steps four default episodes on two
// threads until each has ended once.
#include <cstdio>
#include <vector>

#include "aif/batch/episode_batch.hpp"

int main() {
  aif::Config config;
  config.task.max_steps = 200;
  aif::BatchOptions options;
  options.threads = 2;
  const std::vector<uint64_t> seeds{0, 1, 2, 3};
  aif::EpisodeBatch batch(config, {aif::default_scene()}, seeds, options);
  std::vector<bool> ended(seeds.size(), false);
  for (int k = 0; k < 200; ++k) {
    batch.step();
    for (size_t i = 0; i < seeds.size(); ++i) ended[i] = ended[i] || batch.ended().ended[i];
  }
  int count = 0;
  for (bool e : ended) count += e ? 1 : 0;
  std::printf("batch alone: %d of %zu slots ended on %d threads\n", count, seeds.size(), batch.threads());
  return count == static_cast<int>(seeds.size()) ? 0 : 1;
}
