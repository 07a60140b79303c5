// The run folder's protocol (`aif eval --out`): one writer at a time (a lock on episodes.jsonl),
// --resume only into a run of the same identity, episodes appended one whole line at a time, and
// a new run that fails before its first episode leaves nothing behind.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config.hpp"
#include "aif/eval/metrics.hpp"
#include "aif/eval/runner.hpp"

namespace aif::eval {

// The complete lines of an episodes.jsonl and where the last one ends.
struct EpisodeLines {
  std::vector<EpisodeMetrics> episodes;
  size_t complete = 0;  // bytes up to and including the last newline
  size_t size = 0;
};

class RunFolder {
 public:
  // Opens options.out for the run of `identity`, writing nothing: refuses a file in its place,
  // another writer (an existing episodes.jsonl is locked before it is read), episodes without
  // --resume and --resume into another run; reads the episodes already there. Throws InputError.
  RunFolder(const EvalOptions& options, const nlohmann::ordered_json& identity);
  // A new run leaving by an exception after begin() and before its first episode takes its
  // files away again, and the folder if it made it.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::vector<EpisodeMetrics>& found() const { return found_.episodes; }  // from before
  const std::string& episodes_file() const { return episodes_file_; }

  // Refuses a new run into a folder holding other files, then writes: the folder, the lock,
  // run.json and config.yaml (of a new run), and takes away a summary.json from before.
  void begin(const Config& config);
  // One episode's line, written whole (callers serialise).
  void append(const std::string& line);
  void write_summary(const nlohmann::ordered_json& summary);

 private:
  void undo_fresh();

  const EvalOptions& options_;
  const nlohmann::ordered_json& identity_;
  std::filesystem::path dir_, run_path_, episodes_path_;
  std::string episodes_file_;
  // episodes.jsonl, open (and locked) from the constructor on, closed however the folder is left.
  struct CloseOnExit {
    int fd = -1;
    ~CloseOnExit();
  } episodes_;
  EpisodeLines found_;
  bool has_episodes_ = false, has_run_ = false;
  bool fresh_ = false, made_dir_ = false, began_ = false, wrote_episode_ = false;
};

}  // namespace aif::eval
