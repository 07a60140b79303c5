// aif report DIR [DIR ...]: merge the shards of each run found below the folders, print the
// comparison table (Markdown) and write report.md, summary.json, merged episodes and plots.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "aif/eval/report.hpp"
#include "aif/printable.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

struct ReportCliOptions {
  std::vector<std::string> dirs;
  std::string out = "report";
  bool no_plots = false;
  bool by_family = false;
  double clutter_bin = 0.04;
};

int run(const ReportCliOptions& o) {
  const std::vector<eval::RunGroup> groups = eval::load_runs(o.dirs);
  eval::ReportOptions options;
  options.out = o.out;
  options.inputs = o.dirs;
  options.plots = !o.no_plots;
  options.by_family = o.by_family;
  options.clutter_bin = o.clutter_bin;
  const std::string md = eval::write_report(groups, options);
  std::fputs(md.c_str(), stdout);
  for (const eval::RunGroup& g : groups)
    if (!g.conflicts.empty())
      std::fprintf(stderr, "aif: warning: %s: %zu episodes differ between copies\n", printable(g.label).c_str(),
                   g.conflicts.size());
  if (!o.out.empty())
    std::printf("\nreport in %s/ (report.md, summary.json, episodes/*.jsonl%s)\n", printable(o.out).c_str(),
                o.no_plots ? "" : ", plots as PNG and SVG");
  return 0;
}

}  // namespace

Action register_report(CLI::App& app) {
  auto o = std::make_shared<ReportCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "merge shards and runs of aif eval, print a comparison table and write plots");
  cmd->add_option("dirs", o->dirs, "run folders, or folders holding them (searched 3 levels deep)")
      ->required();
  cmd->add_option("--out", o->out, "report folder (empty: print the table only)")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "skip the PNG/SVG plots");
  cmd->add_flag("--by-family", o->by_family,
                "also the tables by room family (runs x families; printed anyway when a run has several)");
  cmd->add_option("--clutter-bin", o->clutter_bin, "bin width of the clutter axis")
      ->check(number_in(0.005, 1.0))
      ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace aif::cli
