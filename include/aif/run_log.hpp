// What `aif run` records while an episode runs and writes when it ends: steps.csv and
// candidates.csv (optional), config.yaml and scene.yaml (what it ran with), the ROS-format
// maps, topdown.png/svg and summary.json. The CLI and the Python bindings share this, so the
// same config and seed give the same files from either.
#pragma once

#include <filesystem>
#include <string>

#include "aif/episode.hpp"
#include "aif/topdown.hpp"

namespace aif {

// Creates `dir` (and parents) or throws InputError "<what> <dir>: cannot create ...".
void ensure_output_dir(const std::string& dir, const std::string& what = "--out");

// The files a run's folder holds (steps.csv ... topdown.svg, and a "<name>.tmp" an older aif
// left behind), which a new run into the folder replaces whole: regular files of these names.
bool is_run_output(const std::filesystem::directory_entry& entry);

class RunLog {
 public:
  struct Options {
    bool steps = true;        // steps.csv
    bool candidates = false;  // candidates.csv
    bool figures = true;      // topdown.png and topdown.svg
  };
  explicit RunLog(Options options) : options_(options) {}

  // After every step, with its record. Headers are taken at the first record, so voices added
  // before the first step get their columns.
  void record(const StepRecord& r, const Planner& planner);
  // The same, with the episode as it is after the step: the top-down figure then shows the
  // object search's belief too (task.object_known false).
  void record(const StepRecord& r, const Episode& episode);

  // Writes every file into `dir` (each through a temporary name renamed when complete).
  void write(const std::string& dir, const Episode& episode, double wall_time_s) const;

  const Options& options() const { return options_; }

 private:
  void record_rows(const StepRecord& r, const Planner& planner);  // steps.csv, candidates.csv

  Options options_;
  std::string steps_, candidates_;
  TopdownPath path_;
};

}  // namespace aif
