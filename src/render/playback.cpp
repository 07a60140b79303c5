#include "aif/render/playback.hpp"

namespace aif::render {

Playback::Playback(const Config& config, const Scene& scene, uint64_t seed, PlaybackOptions options)
    : config_(config), scene_(scene), options_(options) {
  restart(seed);
}

void Playback::restart(uint64_t seed) {
  seed_ = seed;
  episode_.reset();  // one Bullet world at a time
  episode_ = std::make_unique<RecordedEpisode>(config_, "the config", scene_, "the scene", seed,
                                               RecordedEpisode::Options{options_.log, false});
  Episode& e = episode_->episode();
  e.set_observer(options_.observer);
  if (config_.calibration.enabled) e.calibrate();
  history_.reset(e);
  before_ = after_ = capture_bodies(e);
}

template <class StepFn>
bool Playback::advance(StepFn&& step_fn) {
  if (episode().done()) return false;
  before_ = after_;
  const StepRecord& r = step_fn();
  history_.record(r, episode());
  after_ = capture_bodies(episode());
  return true;
}

bool Playback::step() {
  return advance([&]() -> const StepRecord& { return episode_->step(); });
}

bool Playback::step_primitive(const std::string& name) {
  return advance([&]() -> const StepRecord& { return episode_->step_primitive(name); });
}

BodyState Playback::bodies(double f) const {
  if (f >= 1.0) return after_;
  return interpolate(before_, after_, f < 0.0 ? 0.0 : f);
}

}  // namespace aif::render
