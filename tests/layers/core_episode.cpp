// Links against aif_core alone (tests/CMakeLists.txt): the whole agent, world and episode loop
// must build and run without the io, eval or render layers, so the core pulls in none of
// yaml-cpp, JSON, cairo, threads or file locking. Runs the default episode and checks it ends.
#include <cstdio>

#include "aif/episode.hpp"

int main() {
  const aif::Config config;
  aif::Episode episode(config, aif::default_scene(), 0);
  episode.run();
  const aif::EpisodeSummary s = episode.summary();
  std::printf("core alone: %s after %d steps\n", s.reason().c_str(), s.steps);
  return s.steps > 0 && episode.done() ? 0 : 1;
}
