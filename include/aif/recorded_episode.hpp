// An episode with everything `aif run` keeps around it: the checks of the config and the scene,
// the step log (steps.csv, candidates.csv and the path of the figures), the wall time, and the
// outputs written at the end. `aif run` and Python's aif.Episode are both this, so the same
// config and seed give the same files from either.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "aif/episode.hpp"
#include "aif/run_log.hpp"

namespace aif {

class RecordedEpisode {
 public:
  struct Options {
    bool log_steps = true;       // steps.csv and the top-down figures (drawn from the path)
    bool log_candidates = false; // candidates.csv
  };

  // Checks the config (validate_config) and the scene against it (validate_scene), naming
  // `config_source` / `scene_source` in the one-line InputError; then builds the episode. The
  // wall clock starts here.
  RecordedEpisode(const Config& config, const std::string& config_source, const Scene& scene,
                  const std::string& scene_source, uint64_t seed, Options options);

  Episode& episode() { return episode_; }
  const Episode& episode() const { return episode_; }

  // The episode's steps (see Episode), each recorded in the log.
  const StepRecord& step();
  const StepRecord& step_with(Command u, bool routines = true);
  const StepRecord& step_primitive(const std::string& name, bool routines = true);

  // Calibrates (if calibration.enabled) and steps until done; `on_step` sees every record.
  void run(const std::function<void(const StepRecord&)>& on_step = {});

  // From construction to the end of the episode (or to now while it runs).
  double wall_time() const;

  // What `aif run --out dir` writes: steps.csv and the figures when logging steps,
  // candidates.csv when logging candidates, the maps and summary.json always. All of them are
  // written into a temporary folder beside `dir` that then replaces it (StagedFolder), so they
  // appear together or not at all, and a folder of an earlier run is replaced whole; a folder
  // holding anything else is refused (InputError), as is a path that cannot be a folder. A
  // failure of the system (a full disk) is an IoError and leaves nothing. `what` names the
  // folder in errors ("--out", "write_outputs").
  void write(const std::string& dir, const std::string& what = "--out") const;

  // The checks of write() on `dir`, writing nothing: run them before the episode, so a folder
  // that will be refused is refused before the work. InputError.
  static void check_output_folder(const std::string& dir, const std::string& what = "--out");

  bool logging() const { return log_.options().steps || log_.options().candidates; }

 private:
  template <class StepFn>
  const StepRecord& recorded(StepFn&& step_fn);
  void note_end();

  using Clock = std::chrono::steady_clock;
  Clock::time_point t0_;
  Episode episode_;
  RunLog log_;
  std::optional<double> wall_;  // fixed when the episode ends
};

}  // namespace aif
