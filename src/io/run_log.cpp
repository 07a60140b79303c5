#include "aif/run_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <system_error>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"
#include "aif/scene_io.hpp"

namespace aif {

void ensure_output_dir(const std::string& dir, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(what + " " + dir + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : std::string()));
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(what + " " + dir + ": the output folder is not writable");
}

bool is_run_output(const std::filesystem::directory_entry& entry) {
  return is_output_named(entry, {"steps.csv", "candidates.csv", "config.yaml", "scene.yaml", "summary.json", "map.pgm",
                                 "map.yaml", "uncertainty.pgm", "visits.pgm", "topdown.png", "topdown.svg"});
}

void RunLog::record(const StepRecord& r, const Planner& planner) {
  record_rows(r, planner);
  if (options_.figures) path_.add(r);
}

void RunLog::record(const StepRecord& r, const Episode& episode) {
  record_rows(r, episode.planner());
  if (options_.figures) path_.add(r, episode);
}

void RunLog::record_rows(const StepRecord& r, const Planner& planner) {
  if (options_.steps) {
    if (steps_.empty()) steps_ = steps_csv_header(planner);
    append_steps_csv_row(steps_, r, planner);
  }
  if (options_.candidates) {
    if (candidates_.empty()) candidates_ = candidates_csv_header(planner);
    append_candidates_csv_rows(candidates_, r, planner);
  }
}

void RunLog::write(const std::string& dir, const Episode& episode, double wall_time_s) const {
  namespace fs = std::filesystem;
  auto put = [&](const char* name, const std::string& text) {
    AtomicFile f((fs::path(dir) / name).string());
    f.write(text);
    f.commit();
  };
  const Planner& planner = episode.planner();
  if (options_.steps) put("steps.csv", steps_.empty() ? steps_csv_header(planner) : steps_);
  if (options_.candidates)
    put("candidates.csv", candidates_.empty() ? candidates_csv_header(planner) : candidates_);
  // What the episode ran with: the effective config (as aif eval writes it) and the room. With
  // summary.json's seed they make the run again step for step, so aif fit can replay the
  // logged choices under the planner as an observer; config.yaml also defines the voices
  // candidates.csv scores, and which folders may pool.
  put("config.yaml", config_to_yaml(episode.config()));
  put("scene.yaml", scene_to_yaml(episode.scene()));
  write_maps(dir, episode.belief());
  const EpisodeSummary s = episode.summary();
  if (options_.figures) {
    TopdownPath path = path_;
    path.finish(episode);
    write_topdown(dir, episode, s, path);
  }
  // Last, so a summary.json next to the others means the run's files are all complete.
  put("summary.json", summary_to_json(s, wall_time_s).dump(2) + "\n");
}

}  // namespace aif
