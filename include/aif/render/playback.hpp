// One episode as the front ends play it: the Episode (calibrated like `aif run`), its History,
// and the moving bodies before and after the last step, so a frame can be drawn at any
// fraction of the way between two control steps. Driven by hand (`aif view --drive`), it keeps
// the step log and writes the run as a run folder.
#pragma once

#include <cstdint>
#include <memory>

#include "aif/recorded_episode.hpp"
#include "aif/render/history.hpp"
#include "aif/render/renderer.hpp"

namespace aif::render {

struct PlaybackOptions {
  bool observer = false;  // the planner scores the candidates of choices it did not make
  bool log = false;       // keep steps.csv, for write()
};

class Playback {
 public:
  Playback(const Config& config, const Scene& scene, uint64_t seed, PlaybackOptions options = {});

  // A new episode of the same config and scene.
  void restart(uint64_t seed);
  // One control step (nothing once the episode is done); returns false when done.
  bool step();
  // One step with the named primitive as an outside choice; the routines still take over when
  // they trigger. False when done.
  bool step_primitive(const std::string& name);
  // The episode so far as `aif run --out dir` writes it (RecordedEpisode::write); needs `log`.
  void write(const std::string& dir) const { episode_->write(dir); }

  const Episode& episode() const { return episode_->episode(); }
  const History& history() const { return history_; }
  uint64_t seed() const { return seed_; }
  // Bodies `f` of the way (0..1) from before the last step to after it.
  BodyState bodies(double f = 1.0) const;
  FrameInput frame(double f = 1.0) const { return FrameInput{episode(), history_, bodies(f)}; }

 private:
  template <class StepFn>
  bool advance(StepFn&& step_fn);

  Config config_;
  Scene scene_;
  uint64_t seed_ = 0;
  PlaybackOptions options_;
  std::unique_ptr<RecordedEpisode> episode_;
  History history_;
  BodyState before_, after_;
};

}  // namespace aif::render
