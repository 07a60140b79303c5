// aif run: one episode, headless, with its logs and maps in --out.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/model.hpp"
#include "aif/outputs.hpp"
#include "aif/recorded_episode.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

struct RunOptions {
  CommonOptions common;
  std::string max_steps;  // --max-steps as typed ("" without)
  std::string out = "out";
  bool no_calibrate = false;
  bool quiet = false;
  bool log_candidates = false;
};

int run(const RunOptions& o) {
  Config config = resolve_config(o.common, [&](Config& c) { apply_max_steps(o.max_steps, c); });
  if (o.no_calibrate) config.calibration.enabled = false;
  const Scene scene = resolve_scene(o.common, config);
  RecordedEpisode::check_output_folder(o.out);  // written at the end, all or nothing

  const bool live = !o.quiet && ::isatty(STDERR_FILENO);
  RecordedEpisode run(config, config_source(o.common), scene, scene_source(o.common),
                      o.common.seed, RecordedEpisode::Options{true, o.log_candidates});
  auto last_print = std::chrono::steady_clock::now();
  run.run([&](const StepRecord& r) {
    if (!live) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print > std::chrono::milliseconds(100) || run.episode().done()) {
      last_print = now;
      std::fprintf(stderr, "\r  %-11s step %5d  goal %5.2f m  %-22s", to_string(r.phase),
                   r.step + 1, r.goal_distance, r.policy.c_str());
    }
  });
  if (live) std::fprintf(stderr, "\n");
  run.write(o.out);
  const double wall = run.wall_time();
  const EpisodeSummary s = run.episode().summary();

  if (!o.quiet) {
    std::printf("%s after %d steps (%.1f s simulated, %.2f s wall, %.0f steps/s)\n",
                s.reason().c_str(), s.steps, s.sim_time_s, wall,
                wall > 0 ? s.steps / wall : 0.0);
    std::printf("  pickup step %d, home step %d, path %.2f m, blocked %d, escapes %d, grasps %d\n",
                s.pickup_step, s.home_step, s.path_length_m, s.blocked_steps, s.escapes,
                s.grasp_attempts);
    std::printf("  model error vs plant: initial %.4f, calibrated %.4f, final %.4f\n",
                params_distance(s.model_initial, s.plant),
                params_distance(s.model_calibrated, s.plant),
                params_distance(s.model_final, s.plant_final));
    std::printf("  map precision %.3f, recall %.3f; outputs in %s/\n", s.map.precision,
                s.map.recall, printable(o.out).c_str());
  }
  return 0;
}

}  // namespace

Action register_run(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one episode headless and write its logs");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  add_max_steps_option(*cmd, o->max_steps);
  cmd->add_option("--out", o->out, "output folder (created if missing)")->capture_default_str();
  cmd->add_flag("--no-calibrate", o->no_calibrate, "skip the calibration phase (sec 7.2)");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary on the terminal");
  cmd->add_flag("--log-candidates", o->log_candidates,
                "also write candidates.csv (every candidate's voice scores per step)");
  return [o] { return run(*o); };
}

}  // namespace aif::cli
