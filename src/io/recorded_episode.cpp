#include "aif/recorded_episode.hpp"

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"
#include "aif/scene_io.hpp"

namespace aif {

namespace {

// The checks run before the episode is built, so a bad config or scene builds nothing.
const Config& checked(const Config& config, const std::string& config_source, const Scene& scene,
                      const std::string& scene_source) {
  validate_config(config, config_source);
  validate_scene(scene, config, scene_source);
  return config;
}

}  // namespace

RecordedEpisode::RecordedEpisode(const Config& config, const std::string& config_source,
                                 const Scene& scene, const std::string& scene_source,
                                 uint64_t seed, Options options)
    : t0_(Clock::now()),
      episode_(checked(config, config_source, scene, scene_source), scene, seed),
      log_(RunLog::Options{options.log_steps, options.log_candidates, options.log_steps}) {}

template <class StepFn>
const StepRecord& RecordedEpisode::recorded(StepFn&& step_fn) {
  try {
    const StepRecord& r = step_fn();
    if (logging()) log_.record(r, episode_);
    note_end();
    return r;
  } catch (...) {
    note_end();  // a step that raised ended the episode (Episode::step): stop its clock
    throw;
  }
}

const StepRecord& RecordedEpisode::step() {
  return recorded([&]() -> const StepRecord& { return episode_.step(); });
}

const StepRecord& RecordedEpisode::step_with(Command u, bool routines) {
  return recorded([&]() -> const StepRecord& { return episode_.step_with(u, routines); });
}

const StepRecord& RecordedEpisode::step_primitive(const std::string& name, bool routines) {
  return recorded([&]() -> const StepRecord& { return episode_.step_primitive(name, routines); });
}

void RecordedEpisode::run(const std::function<void(const StepRecord&)>& on_step) {
  if (episode_.config().calibration.enabled) episode_.calibrate();
  while (!episode_.done()) {
    const StepRecord& r = step();
    if (on_step) on_step(r);
  }
  note_end();
}

void RecordedEpisode::note_end() {
  if (episode_.done() && !wall_)
    wall_ = std::chrono::duration<double>(Clock::now() - t0_).count();
}

double RecordedEpisode::wall_time() const {
  return wall_ ? *wall_ : std::chrono::duration<double>(Clock::now() - t0_).count();
}

namespace {
const StagedFolder::Contents kRunFolder{is_run_output, "a file aif run writes"};
}  // namespace

void RecordedEpisode::check_output_folder(const std::string& dir, const std::string& what) {
  StagedFolder::check(dir, what, kRunFolder);
}

void RecordedEpisode::write(const std::string& dir, const std::string& what) const {
  // Every file into a folder beside `dir`, which then replaces it: the outputs appear all
  // together or not at all, and never beside those of an earlier run.
  StagedFolder folder(dir, what, kRunFolder);
  try {
    log_.write(folder.path(), episode_, wall_time());
  } catch (const IoError& e) {
    throw IoError(folder.as_target(e.what()));
  } catch (const InputError& e) {
    throw InputError(folder.as_target(e.what()));
  }
  folder.commit();
}

}  // namespace aif
