#include "aif/render/playback.hpp"

namespace aif::render {

Playback::Playback(const Config& config, const Scene& scene, uint64_t seed)
    : config_(config), scene_(scene) {
  restart(seed);
}

void Playback::restart(uint64_t seed) {
  seed_ = seed;
  episode_.reset();  // one Bullet world at a time
  episode_ = std::make_unique<Episode>(config_, scene_, seed);
  if (config_.calibration.enabled) episode_->calibrate();
  history_.reset(*episode_);
  before_ = after_ = capture_bodies(*episode_);
}

bool Playback::step() {
  if (episode_->done()) return false;
  before_ = after_;
  const StepRecord& r = episode_->step();
  history_.record(r, *episode_);
  after_ = capture_bodies(*episode_);
  return true;
}

BodyState Playback::bodies(double f) const {
  if (f >= 1.0) return after_;
  return interpolate(before_, after_, f < 0.0 ? 0.0 : f);
}

}  // namespace aif::render
