// One episode as the front ends play it: the Episode (calibrated like `aif run`), its History,
// and the moving bodies before and after the last step, so a frame can be drawn at any
// fraction of the way between two control steps.
#pragma once

#include <cstdint>
#include <memory>

#include "aif/render/history.hpp"
#include "aif/render/renderer.hpp"

namespace aif::render {

class Playback {
 public:
  Playback(const Config& config, const Scene& scene, uint64_t seed);

  // A new episode of the same config and scene.
  void restart(uint64_t seed);
  // One control step (nothing once the episode is done); returns false when done.
  bool step();

  const Episode& episode() const { return *episode_; }
  const History& history() const { return history_; }
  uint64_t seed() const { return seed_; }
  // Bodies `f` of the way (0..1) from before the last step to after it.
  BodyState bodies(double f = 1.0) const;
  FrameInput frame(double f = 1.0) const { return FrameInput{*episode_, history_, bodies(f)}; }

 private:
  Config config_;
  Scene scene_;
  uint64_t seed_ = 0;
  std::unique_ptr<Episode> episode_;
  History history_;
  BodyState before_, after_;
};

}  // namespace aif::render
