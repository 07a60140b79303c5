// aif recovery: a parameter-recovery study (docs/fitting.md#recovery). Agents with known
// weights and precision (softmax selection) run samples of episodes of several sizes; each
// sample is fitted as aif fit fits a folder, and the estimates are set against the truth:
// bias, RMSE, estimates within 10%, coverage of the 95% intervals. Writes OUT/recovery.json
// and two figures, and prints the table.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/error.hpp"
#include "aif/eval/plots.hpp"
#include "aif/eval/runner.hpp"
#include "aif/files.hpp"
#include "aif/fit/recovery.hpp"
#include "aif/outputs.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

namespace fs = std::filesystem;
using fit::Recovery;
using fit::RecoveryCell;

struct RecoveryCliOptions {
  CommonOptions common;
  std::string precision;  // --precision B: planner.selection=softmax, planner.precision=B
  std::string max_steps;
  std::string episodes = "10,30,100,300";
  int repeats = 20;
  int jobs = 0;
  bool wald_only = false;
  std::string out = "out/recovery";
  bool quiet = false;
};

bool is_recovery_output(const fs::directory_entry& entry) {
  return is_output_named(entry, {"recovery.json", "recovery_error.png", "recovery_error.svg",
                                 "recovery_coverage.png", "recovery_coverage.svg"});
}
const StagedFolder::Contents kRecoveryFolder{is_recovery_output, "a file aif recovery writes"};

std::vector<int> sample_sizes(const std::string& text) {
  std::vector<int> sizes;
  for (const std::string& item : split_list(text)) {
    int n = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc() || end != item.data() + item.size() || n < 1 || n > 100000)
      throw InputError("--episodes " + text + ": " + item + ": expected a number of episodes from 1 to 100000");
    if (std::find(sizes.begin(), sizes.end(), n) != sizes.end())
      throw InputError("--episodes " + text + ": " + item + " twice");
    sizes.push_back(n);
  }
  if (sizes.empty()) throw InputError("--episodes " + text + ": expected sample sizes, e.g. 10,30,100");
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

nlohmann::ordered_json cell_json(const RecoveryCell& c, int repeats, bool profiles) {
  nlohmann::ordered_json j;
  j["parameter"] = c.parameter;
  j["episodes"] = c.size;
  j["truth"] = c.truth;
  j["fits"] = c.fits;
  j["samples"] = repeats;
  const bool any = c.fits > 0;
  j["bias"] = any ? nlohmann::ordered_json(c.bias) : nullptr;
  j["relative_bias"] = any ? nlohmann::ordered_json(c.bias / c.truth) : nullptr;
  j["rmse"] = any ? nlohmann::ordered_json(c.rmse) : nullptr;
  j["relative_rmse"] = any ? nlohmann::ordered_json(c.rmse / c.truth) : nullptr;
  j["mean_se"] = any ? nlohmann::ordered_json(c.mean_se) : nullptr;
  j["within_10_percent"] = c.within_10_percent;
  j["profile_covers"] = profiles ? nlohmann::ordered_json(c.profile_covers) : nullptr;
  j["wald_covers"] = c.wald_covers;
  return j;
}

nlohmann::ordered_json study_json(const Recovery& r, const fit::RecoveryOptions& ro, const std::string& scene,
                                  const Config& config) {
  nlohmann::ordered_json j;
  j["format"] = 1;
  j["seed"] = ro.seed;
  j["scene"] = scene;
  j["episodes"] = ro.sizes;
  j["repeats"] = ro.repeats;
  j["intervals"] = ro.profiles ? "profile and wald" : "wald";
  j["reference"] = {{"voice", r.reference}, {"weight", r.reference_weight}};
  nlohmann::ordered_json truth = nlohmann::ordered_json::object();
  for (size_t p = 0; p < r.parameters.size(); ++p) truth[r.parameters[p]] = r.truth[p];
  j["truth"] = truth;
  j["config_digest"] = eval::config_digest(config);
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (const RecoveryCell& c : r.cells) cells.push_back(cell_json(c, ro.repeats, ro.profiles));
  j["cells"] = cells;
  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (const fit::RecoverySample& s : r.samples) {
    nlohmann::ordered_json e;
    e["episodes"] = s.size;
    e["repeat"] = s.repeat;
    e["seed"] = s.seed;
    e["outcome"] = fit::to_string(s.outcome);
    e["estimated"] = s.estimated;
    e["decisions"] = s.decisions;
    e["mean_entropy"] = s.mean_entropy;
    if (s.estimated) {
      nlohmann::ordered_json est = nlohmann::ordered_json::object();
      for (size_t p = 0; p < r.parameters.size(); ++p) {
        nlohmann::ordered_json v;
        v["estimate"] = s.estimate[p];
        v["se"] = s.se[p];
        if (ro.profiles) {
          v["lower"] = s.lower_bounded[p] ? nlohmann::ordered_json(s.lower[p]) : nullptr;
          v["upper"] = s.upper_bounded[p] ? nlohmann::ordered_json(s.upper[p]) : nullptr;
        }
        est[r.parameters[p]] = v;
      }
      e["parameters"] = est;
    }
    samples.push_back(e);
  }
  j["samples"] = samples;
  return j;
}

// The mean posterior entropy over a size's samples (nats): how stochastic the agent was.
double mean_entropy(const Recovery& r, int size) {
  double sum = 0.0;
  int n = 0;
  for (const fit::RecoverySample& s : r.samples)
    if (s.size == size) {
      sum += s.mean_entropy;
      ++n;
    }
  return n ? sum / n : 0.0;
}

void print_table(const Recovery& r, const fit::RecoveryOptions& ro) {
  std::printf("recovery: %d samples per size; weights relative to %s = %g (fixed)\n", ro.repeats,
              r.reference.c_str(), r.reference_weight);
  std::printf("  %-12s %8s %8s %6s %10s %9s %9s %9s %8s %8s\n", "parameter", "episodes", "truth", "fits", "bias",
              "rel.bias", "rel.RMSE", "within10%", "profile", "Wald");
  for (const RecoveryCell& c : r.cells) {
    char profile[32];
    std::snprintf(profile, sizeof profile, ro.profiles ? "%d/%d" : "-", c.profile_covers, c.fits);
    std::printf("  %-12s %8d %8.4g %6d %10.4g %8.1f%% %8.1f%% %6d/%-2d %8s %5d/%d\n", c.parameter.c_str(), c.size,
                c.truth, c.fits, c.bias, 100.0 * c.bias / c.truth, 100.0 * c.rmse / c.truth, c.within_10_percent,
                c.fits, profile, c.wald_covers, c.fits);
  }
  std::printf("mean policy entropy (nats) per size:");
  for (const int size : ro.sizes) std::printf(" %d: %.3f", size, mean_entropy(r, size));
  std::printf("\n");
}

// The x axis both figures share: the sample sizes on a log axis, the parameters side by side.
eval::PlotSpec over_sizes(const fit::RecoveryOptions& ro) {
  eval::PlotSpec spec;
  spec.x_label = "episodes per sample";
  spec.log_x = true;
  spec.x_min = ro.sizes.front();
  spec.x_max = ro.sizes.back();
  spec.x_pad = 0.05;
  spec.dodge = 7.0;
  return spec;
}

// A level line across the sizes (no error, the nominal coverage).
eval::PlotSeries level(const std::string& label, double y, const fit::RecoveryOptions& ro) {
  eval::PlotSeries s;
  s.label = label;
  s.x = {static_cast<double>(ro.sizes.front()), static_cast<double>(ro.sizes.back())};
  s.y = {y, y};
  return s;
}

// Each parameter's relative error (estimate / truth - 1): its mean (the bias) with bars of one
// RMSE either side, against the sample size.
void write_error_figure(const std::string& stem, const Recovery& r, const fit::RecoveryOptions& ro) {
  std::vector<eval::PlotSeries> series;
  double lo = -0.1, hi = 0.1;
  for (size_t p = 0; p < r.parameters.size(); ++p) {
    eval::PlotSeries s;
    s.label = r.parameters[p];
    for (const RecoveryCell& c : r.cells) {
      if (c.parameter != r.parameters[p] || c.fits == 0) continue;
      const double bias = c.bias / c.truth, rmse = c.rmse / c.truth;
      s.x.push_back(c.size);
      s.y.push_back(bias);
      s.lo.push_back(bias - rmse);
      s.hi.push_back(bias + rmse);
      lo = std::min(lo, bias - rmse);
      hi = std::max(hi, bias + rmse);
    }
    series.push_back(s);
  }
  series.push_back(level("no error", 0.0, ro));
  eval::PlotSpec spec = over_sizes(ro);
  spec.title = "Parameter recovery: error of the estimates";
  spec.note = "estimate / truth - 1: mean over " + std::to_string(ro.repeats) + " samples, bars +-1 RMSE";
  spec.y_label = "relative error";
  // Errors of several times the truth (an unidentified weight) run off the frame.
  spec.y_min = std::max(-2.0, std::floor(lo * 10.0) / 10.0);
  spec.y_max = std::min(2.0, std::ceil(hi * 10.0) / 10.0);
  eval::write_plot(stem, spec, series);
}

// How often each parameter's 95% interval covered the truth, with the nominal 0.95.
void write_coverage_figure(const std::string& stem, const Recovery& r, const fit::RecoveryOptions& ro) {
  std::vector<eval::PlotSeries> series;
  for (size_t p = 0; p < r.parameters.size(); ++p) {
    eval::PlotSeries s;
    s.label = r.parameters[p];
    for (const RecoveryCell& c : r.cells) {
      if (c.parameter != r.parameters[p] || c.fits == 0) continue;
      s.x.push_back(c.size);
      s.y.push_back(static_cast<double>(ro.profiles ? c.profile_covers : c.wald_covers) / c.fits);
    }
    series.push_back(s);
  }
  series.push_back(level("nominal 0.95", 0.95, ro));
  eval::PlotSpec spec = over_sizes(ro);
  spec.title = "Parameter recovery: coverage of the 95% intervals";
  spec.note = std::string(ro.profiles ? "profile-likelihood" : "Wald") + " intervals containing the truth, of " +
              std::to_string(ro.repeats) + " samples per size";
  spec.y_label = "coverage";
  spec.y_min = 0.5;
  spec.y_max = 1.0;
  eval::write_plot(stem, spec, series);
}

int run(const RecoveryCliOptions& o) {
  const Config config = resolve_config(o.common, [&](Config& c) {
    apply_max_steps(o.max_steps, c);
    if (o.precision.empty()) return;
    c.planner.selection = Selection::kSoftmax;
    c.planner.precision = std::stod(o.precision);  // checked by number_in
  });
  if (config.planner.selection != Selection::kSoftmax || !config.planner.precision)
    throw InputError("--precision: the agent to recover needs a precision (softmax selection): give --precision B");
  const Scene scene = resolve_scene(o.common, config);
  fit::RecoveryOptions ro;
  ro.sizes = sample_sizes(o.episodes);
  ro.repeats = o.repeats;
  ro.seed = o.common.seed;
  ro.jobs = o.jobs > 0 ? o.jobs : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256);
  ro.profiles = !o.wald_only;
  StagedFolder::check(o.out, "--out", kRecoveryFolder);

  const bool tty = !o.quiet && isatty(fileno(stderr));
  const Recovery r = fit::run_recovery(config, scene, ro, [&](int done, int total) {
    if (tty) std::fprintf(stderr, "\rrecovery: %d/%d samples fitted", done, total);
  });
  if (tty) std::fprintf(stderr, "\n");

  StagedFolder folder(o.out, "--out", kRecoveryFolder);
  try {
    const fs::path dir(folder.path());
    AtomicFile json((dir / "recovery.json").string());
    json.write(study_json(r, ro, scene_source(o.common), config).dump(2) + "\n");
    json.commit();
    write_error_figure((dir / "recovery_error").string(), r, ro);
    write_coverage_figure((dir / "recovery_coverage").string(), r, ro);
  } catch (const IoError& e) {
    throw IoError(folder.as_target(e.what()));
  } catch (const InputError& e) {
    throw InputError(folder.as_target(e.what()));
  }
  folder.commit();
  if (!o.quiet) print_table(r, ro);
  std::printf("recovery in %s/recovery.json\n", printable(o.out).c_str());
  return 0;
}

}  // namespace

Action register_recovery(CLI::App& app) {
  auto o = std::make_shared<RecoveryCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "recovery", "parameter-recovery study: fit agents of known weights and precision, report bias, RMSE, coverage");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  cmd->add_option("--precision", o->precision,
                  "the agents' policy precision beta (sets planner.selection=softmax; else the config's)")
      ->check(number_in(0.0, 1e6, true));
  add_max_steps_option(*cmd, o->max_steps);
  cmd->add_option("--episodes", o->episodes, "episodes per sample, comma-separated sizes")->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "samples per size")->check(integer_in(1, 10000))->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads (default: the number of cores)")->check(integer_in(1, 256));
  cmd->add_flag("--wald-only", o->wald_only, "Wald intervals only (no profile likelihoods: several times faster)");
  cmd->add_option("--out", o->out, "output folder (recovery.json and figures)")->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "no progress and no table: only the line naming the output");
  return [o] { return run(*o); };
}

}  // namespace aif::cli
