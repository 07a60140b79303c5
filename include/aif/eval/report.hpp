// `aif report`: finds the runs under the given folders, merges the shards (and repeated pieces)
// of each run, and compares the runs: a Markdown table, merged episodes and summaries, plots.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/eval/metrics.hpp"
#include "aif/eval/plots.hpp"

namespace aif::eval {

struct RunGroup {
  nlohmann::ordered_json identity;  // run.json without "shard"
  std::string label;                // unique among the groups on the same scenes
  std::string legend;               // unique among all groups (label, plus scenes if shared)
  std::string slug;                 // label as a file name
  int expected = 0;                 // episodes of the whole run
  std::vector<std::string> folders;
  std::vector<EpisodeMetrics> episodes;  // merged, sorted by index, one per index
  int duplicates = 0;                    // identical copies dropped
  std::vector<int> conflicts;            // indices whose copies differ beyond wall time
};

// Every folder holding a run.json at or below each path (three levels deep at most), grouped
// by identity (comparable_identity, shard aside), in the order first seen. Throws InputError
// naming the file when a path holds no run, a folder cannot be listed, or a run.json is
// malformed (not an object, no string label, no non-negative integer episodes).
std::vector<RunGroup> load_runs(const std::vector<std::string>& paths);

// summary.json of a merged group (as `aif eval` writes for one folder).
nlohmann::ordered_json group_summary(const RunGroup& group);

struct ReportOptions {
  std::string out;            // folder for report.md, summary.json, episodes/, plots ("": none);
                              // refused when it is one of `inputs` or of the run folders
  std::vector<std::string> inputs;  // the folders given to aif report
  bool plots = true;
  // The by-family tables (eval/summary.hpp) after the main one: always, or (false) only when a
  // run holds several families (a suite).
  bool by_family = false;
  double clutter_bin = 0.04;  // width of the clutter bins of the plots (-)
  int min_bin_episodes = 10;  // bins with fewer episodes are left out
};

// The Markdown report (the table first, then the by-family tables when asked for or when a run
// holds several families); with options.out also writes the files.
std::string write_report(const std::vector<RunGroup>& groups, const ReportOptions& options);

// The object belief's entropy over the steps of a run (task.object_known false), as `aif
// report` plots it: x every kObjectEntropyEvery steps up to the longest episode, y the mean over
// the episodes that kept the series (EpisodeMetrics::object_entropy) of the entropy after that
// step, an episode that had ended counting with its last value, and lo / hi the 95% interval of
// that mean, cut to [0, the run's largest entropy]. No points when no episode kept it (the
// object's place given).
PlotSeries object_entropy_series(const RunGroup& group);

// Equal apart from wall_time_s?
bool same_outcome(const EpisodeMetrics& a, const EpisodeMetrics& b);

}  // namespace aif::eval
