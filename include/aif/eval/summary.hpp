// Aggregates over episodes: means with 95% confidence intervals (Student t), success rates with
// Wilson score intervals, and the summary.json of a run or a merged group of runs.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/eval/metrics.hpp"

namespace aif::eval {

// Two-sided 95% quantile of Student's t with `df` degrees of freedom (df >= 1).
double t_quantile_975(int df);

struct Estimate {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1)
  double lo = 0.0, hi = 0.0;  // 95% CI of the mean; both = mean when n < 2
};
Estimate mean_ci(std::span<const double> values);

struct Proportion {
  int n = 0, k = 0;
  double rate = 0.0;
  double lo = 0.0, hi = 0.0;  // Wilson score 95% interval
};
Proportion wilson(int successes, int n);

// The metrics a summary averages, in table order: {json key, EpisodeMetrics member}.
struct MetricColumn {
  const char* key;
  double (*get)(const EpisodeMetrics&);
};
const std::vector<MetricColumn>& summary_metrics();

// summary.json for `episodes` (sorted by index, as everything derived from them must be, so
// sums do not depend on completion order). `run` is the run's identity (run.json), `expected`
// how many episodes the run has in all. "families" holds the same aggregates per family (the
// episodes' `family`, in the order first seen: episodes, success rate, oracle_unreachable,
// metrics, reasons). Wall-clock figures sit under "timing" only (the last key), so two
// identical runs have identical summaries apart from it.
nlohmann::ordered_json summarize(const std::vector<EpisodeMetrics>& episodes,
                                 const nlohmann::ordered_json& run, int expected,
                                 double run_wall_time_s);

// `text` (a label, a family name) as one cell of a Markdown table: on one line with its control
// characters escaped and cut when long (printable.hpp), each "|" as "\|" so it cannot end the
// cell and add columns or rows.
std::string markdown_cell(std::string_view text);

// One Markdown table of summaries: the header and one row per summary.
std::string markdown_table(const std::vector<nlohmann::ordered_json>& summaries);

// Does any summary hold more than one family (a suite run)?
bool has_several_families(const std::vector<nlohmann::ordered_json>& summaries);
// One row per run label, one column per family (in the order first seen), each cell
// "success % / mean SPL"; runs with one label share a row (the first run with a family fills
// its cell), a family a run lacks leaves its cell empty.
std::string family_table(const std::vector<nlohmann::ordered_json>& summaries);
// A block of rows per family, one row per run: the columns of markdown_table (no timing).
std::string family_blocks(const std::vector<nlohmann::ordered_json>& summaries);
// Both, with a heading line each, as `aif eval` and `aif report` print them.
std::string by_family_section(const std::vector<nlohmann::ordered_json>& summaries);

}  // namespace aif::eval
