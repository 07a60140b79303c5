// aif eval: many episodes in parallel (default room, procedural rooms, a folder of scenes or a
// frozen suite), for one controller and ablation, sharded and resumable; episodes.jsonl +
// summary.json.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/eval/runner.hpp"
#include "aif/eval/summary.hpp"
#include "aif/files.hpp"
#include "aif/presets.hpp"
#include "aif/voice_registry.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "random_scene_options.hpp"

namespace aif::cli {

namespace {

struct EvalCliOptions {
  CommonOptions common;  // --config, --set (the seed is --seed below)
  RandomSceneOptions room;
  int episodes = -1;
  std::string scenes = "default";
  std::string suite;     // a frozen suite (suites/<name>), instead of --scenes
  std::string families;  // with --suite: only these of its families
  uint64_t seed = 0;
  int jobs = 0;
  std::string controller;
  std::string out = "out/eval";
  std::string shard = "1/1";
  bool resume = false;
  std::string ablate;
  bool no_adapt = false;
  bool no_calibrate = false;
  std::string max_steps;  // --max-steps as typed ("" without)
  std::string label;
  bool quiet = false;
};

// The progress of the run: on a terminal
// "eval [########------] 523/1000  52%  41.3 ep/s  ETA 0:11  success 95.0%", redrawn in place;
// in a log "aif eval: 523/1000 episodes (52%), 41.3 ep/s, ETA 0:11, success 95.0%".
std::string progress_text(const eval::Progress& p, bool terminal) {
  const double f = p.total > 0 ? static_cast<double>(p.done) / p.total : 1.0;
  const int fresh = p.done - p.resumed;
  const double rate = p.elapsed_s > 0.0 ? fresh / p.elapsed_s : 0.0;
  const double eta = rate > 0.0 ? (p.total - p.done) / rate : -1.0;
  const std::string when = std::string(p.finished ? "took " : "ETA ") + clock_text(p.finished ? p.elapsed_s : eta);
  const double success = p.done > 0 ? 100.0 * p.successes / p.done : 0.0;
  char buf[256];
  if (terminal) {
    const int width = 28;
    const int fill = static_cast<int>(f * width);
    std::string bar(static_cast<size_t>(fill), '#');
    bar += std::string(static_cast<size_t>(width - fill), '-');
    std::snprintf(buf, sizeof buf, "eval [%s] %d/%d %3d%%  %.1f ep/s  %s  success %.1f%%", bar.c_str(), p.done,
                  p.total, static_cast<int>(100.0 * f), rate, when.c_str(), success);
  } else {
    std::snprintf(buf, sizeof buf, "%d/%d episodes (%d%%), %.1f ep/s, %s, success %.1f%%", p.done, p.total,
                  static_cast<int>(100.0 * f), rate, when.c_str(), success);
  }
  return buf;
}

// A suite fixes its scenes, episodes and seeds: the options that would choose them are refused.
void check_suite_options(const EvalCliOptions& o, const CLI::App& cmd) {
  if (o.suite.empty()) {
    if (cmd.count("--families") > 0)
      throw InputError("--families " + o.families + ": selects families of a suite; it needs --suite");
    return;
  }
  if (cmd.count("--scenes") > 0)
    throw InputError("--suite " + o.suite + ": runs the suite's own scenes; it takes no --scenes (got --scenes " +
                     o.scenes + ")");
  if (cmd.count("--episodes") > 0)
    throw InputError("--episodes: the suite fixes the episodes (each scene once per episode seed); it takes no --episodes");
  if (cmd.count("--seed") > 0)
    throw InputError("--seed: the suite fixes every episode's seed; it takes no --seed");
}

int run(const EvalCliOptions& o, const CLI::App& cmd) {
  check_suite_options(o, cmd);
  if (const std::string knob = given_random_scene_option(cmd); !knob.empty() && (!o.suite.empty() || o.scenes != "random"))
    throw InputError(knob + ": shapes procedural rooms; it needs --scenes random (got " +
                     (o.suite.empty() ? "--scenes " + o.scenes : "--suite " + o.suite) + ")");
  eval::EvalSpec spec;
  Config config;
  if (!o.common.preset.empty()) apply_preset(o.common.preset, config);
  if (!o.common.config_path.empty()) load_config_file(o.common.config_path, config);
  apply_random_scene_options(cmd, o.room, config);
  nlohmann::ordered_json choices;
  choices["preset"] = o.common.preset.empty() ? "default" : o.common.preset;
  // The choices of this command line, in the order they apply: controller, ablations, --set.
  if (!o.controller.empty()) {
    const auto kind = parse_choice<ControllerKind>(o.controller);
    if (!kind) throw InputError("--controller " + o.controller + ": expected aif, reactive, random, frontier or coverage");
    config.controller.kind = *kind;
  }
  // Runs are labelled by preset (the default agent by its controller alone, as before).
  const std::string kind = to_string(config.controller.kind);
  std::string label = o.common.preset.empty() || o.common.preset == "default"
                          ? kind
                          : o.common.preset + (config.controller.kind == ControllerKind::kActiveInference ? "" : " " + kind);
  std::vector<std::string> ablated;
  for (const std::string& v : split_list(o.ablate)) {
    if (!builtin_voices().contains(v)) {
      std::string known;
      for (const std::string& n : builtin_voices().names()) (known += known.empty() ? "" : ", ") += n;
      throw InputError("--ablate " + o.ablate + ": " + v + ": expected voice names from " + known);
    }
    apply_config_override("voices." + v + ".enabled=false", config);
    ablated.push_back(v);
    label += " -" + v;
  }
  if (o.no_adapt) {
    config.model.adapt = false;
    label += " -adapt";
  }
  if (o.no_calibrate) {
    config.calibration.enabled = false;
    label += " -calibrate";
  }
  apply_max_steps(o.max_steps, config);
  for (const std::string& a : o.common.overrides) {
    apply_config_override(a, config);
    label += " " + a;
  }
  validate_config(config, config_source(o.common), o.common.overrides);
  choices["controller"] = to_string(config.controller.kind);
  choices["ablate"] = ablated;
  choices["adapt"] = config.model.adapt;
  choices["calibrate"] = config.calibration.enabled;
  choices["max_steps"] = config.task.max_steps;
  choices["set"] = o.common.overrides;
  // The config file by its contents (its path is in run.json's "paths", not compared).
  choices["config_file_fnv1a64"] = o.common.config_path.empty() ? "" : fnv1a64_hex(read_file(o.common.config_path));

  spec.config = config;
  spec.scenes = o.suite.empty() ? eval::load_scene_set(o.scenes, config)
                                : eval::load_suite_set(o.suite, split_list(o.families), config);
  spec.episodes = spec.scenes.kind == eval::SceneSet::Kind::kSuite ? static_cast<int>(spec.scenes.suite.episodes.size())
                  : o.episodes >= 0                                ? o.episodes
                  : spec.scenes.kind == eval::SceneSet::Kind::kFiles ? static_cast<int>(spec.scenes.scenes.size())
                                                                      : 100;
  spec.seed = o.seed;
  spec.shard = eval::parse_shard(o.shard);
  if (spec.episodes < 1)
    throw InputError((o.suite.empty() ? "--scenes " + o.scenes : "--suite " + o.suite) + ": no episodes to run");
  // Shard K holds episodes K-1, K-1+N, ...: none when K exceeds the episodes (more shards than
  // episodes, as in a fixed Slurm array over a small run). Not bad input, as the run's other
  // shards hold all its episodes: said, nothing run, nothing written, exit 0.
  if (spec.shard.index > spec.episodes) {
    std::fprintf(stderr, "aif: warning: --shard %s: holds none of the run's %d episodes; nothing to run or report\n",
                 o.shard.c_str(), spec.episodes);
    return 0;
  }
  spec.label = o.label.empty() ? label : o.label;
  spec.choices = choices;
  spec.config_path = o.common.config_path;

  eval::EvalOptions options;
  options.out = o.out;
  options.jobs = o.jobs > 0 ? o.jobs : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256);
  options.resume = o.resume;
  ProgressLine line("aif eval", o.quiet);
  if (!o.quiet)
    options.progress = [&line](const eval::Progress& p) {
      if (p.finished || line.due()) line.update(progress_text(p, line.terminal()), p.finished);
    };
  const nlohmann::ordered_json summary = eval::run_eval(spec, options);
  if (!o.quiet) {
    std::fputs(eval::markdown_table({summary}).c_str(), stdout);
    if (eval::has_several_families({summary})) std::fputs(eval::by_family_section({summary}).c_str(), stdout);
  }
  // Even --quiet says where the results went.
  std::printf("episodes in %s/episodes.jsonl, summary in %s/summary.json\n", printable(o.out).c_str(), printable(o.out).c_str());
  return 0;
}

}  // namespace

Action register_eval(CLI::App& app) {
  auto o = std::make_shared<EvalCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "run many episodes in parallel and write episodes.jsonl and summary.json (means, 95% CIs, SPL)");
  cmd->add_option("--episodes", o->episodes, "episodes in the run (default 100; with a folder: one per file)")
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  cmd->add_option("--scenes", o->scenes, "default | random | a folder of scene files")->capture_default_str();
  cmd->add_option("--suite", o->suite,
                  "a frozen suite instead of --scenes: its name (v1: suites/v1) or its folder; it fixes the "
                  "episodes and seeds");
  cmd->add_option("--families", o->families, "with --suite: only these of its families, e.g. divider,house");
  add_seed_option(*cmd, o->seed, "run seed: episode i's seed and room come from it and i alone")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "worker threads, 1 to " + std::to_string(eval::kMaxJobs) + " (default: the number of cores)")
      ->check(integer_in(1, eval::kMaxJobs));
  cmd->add_option("--controller", o->controller, "aif (the paper's agent) | reactive | random | frontier | coverage (default: the config's)");
  cmd->add_option("--out", o->out, "run folder")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run only shard K of N: episodes i with i mod N = K - 1")
      ->capture_default_str();
  cmd->add_flag("--resume", o->resume, "keep the episodes already in --out and run the rest");
  cmd->add_option("--ablate", o->ablate, "voices to switch off, e.g. epistemic,memory");
  cmd->add_flag("--no-adapt", o->no_adapt, "no online model adaptation (sec 7.1)");
  cmd->add_flag("--no-calibrate", o->no_calibrate, "no calibration phase (sec 7.2)");
  add_max_steps_option(*cmd, o->max_steps);
  cmd->add_option("--label", o->label, "name of the run in tables and plots (default from the choices)");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary table: only the line naming the output files");
  add_config_options(*cmd, o->common);
  add_random_scene_options(*cmd, o->room);
  return [o, cmd] { return run(*o, *cmd); };
}

}  // namespace aif::cli
