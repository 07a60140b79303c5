// aif bench: agent steps per second on the default episode loop (single thread, no logging),
// against the floor set by the 17 ray tests alone (from the backend world.rays selects),
// replayed at the same poses; then the same episodes again, timed part by part (StepProfile)
// and with each step's row recorded as `aif run` records it, for the share of each part.
// With --batch N: the batch of episodes on --threads threads against the same episodes alone
// (bench_batch.cpp).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/episode.hpp"
#include "aif/run_log.hpp"
#include "aif/step_profile.hpp"
#include "bench_batch.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

struct BenchOptions {
  CommonOptions common;
  int episodes = 20;
  bool json = false;
  int batch = 0;  // --batch N: bench the batch instead
  BatchBenchOptions batch_options;
  std::string batch_rays = "sensed";
};

using Clock = std::chrono::steady_clock;

int bench(const BenchOptions& o) {
  const Config config = resolve_config(o.common);
  const Scene scene = resolve_scene(o.common, config);
  if (o.batch > 0) {
    BatchBenchOptions b = o.batch_options;
    b.slots = o.batch;
    b.rays = o.batch_rays == "current" ? BatchRays::kCurrent : BatchRays::kSensed;
    const nlohmann::ordered_json j = bench_batch(config, scene, o.common.seed, b);
    if (o.json) std::printf("%s\n", j.dump().c_str());
    else print_batch_bench(j);
    return 0;
  }
  // The floor: the same ray fans at the same poses, with nothing else. Each episode's replay
  // runs right after it, so both see the same machine state (clock, caches, neighbours).
  World floor_world(scene, config, {scene.object[0], scene.object[1]});
  const RayFan fan = make_ray_fan(config.sensing);
  std::vector<double> ranges(fan.angles.size());
  double sink = 0.0;

  long long steps = 0;
  double step_seconds = 0.0, ray_seconds = 0.0;
  std::vector<Pose2> poses;
  for (int e = 0; e < o.episodes; ++e) {
    Episode episode(config, scene, o.common.seed + static_cast<uint64_t>(e));
    if (config.calibration.enabled) episode.calibrate();
    poses.clear();
    const auto t0 = Clock::now();
    while (!episode.done()) {
      poses.push_back(episode.plant_state().pose());
      episode.step();
    }
    const auto t1 = Clock::now();
    for (const Pose2& p : poses) {
      floor_world.cast_fan(p, fan, config.sensing.range, ranges);
      sink += ranges[0];
    }
    const auto t2 = Clock::now();
    step_seconds += std::chrono::duration<double>(t1 - t0).count();
    ray_seconds += std::chrono::duration<double>(t2 - t1).count();
    steps += episode.steps_taken();
  }

  // The profile pass: the same episodes, each part timed, each row recorded (steps.csv's text,
  // kept in memory). Its step time is longer than the first pass's by the timers and the log.
  StepProfile profile;
  double profiled_seconds = 0.0;
  for (int e = 0; e < o.episodes; ++e) {
    Episode episode(config, scene, o.common.seed + static_cast<uint64_t>(e));
    if (config.calibration.enabled) episode.calibrate();
    episode.set_profile(&profile);
    RunLog log(RunLog::Options{.steps = true, .candidates = false, .figures = false});
    const auto t0 = Clock::now();
    while (!episode.done()) {
      const StepRecord& r = episode.step();
      const auto logged = Clock::now();
      log.record(r, episode.planner());
      profile.add(StepPart::kLogging, logged);
    }
    profiled_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double other_seconds = std::max(0.0, profiled_seconds - profile.sum());
  const auto share = [&](double seconds) { return seconds / profiled_seconds; };

  const double step_us = 1e6 * step_seconds / static_cast<double>(steps);
  const double ray_us = 1e6 * ray_seconds / static_cast<double>(steps);
  const double sps = static_cast<double>(steps) / step_seconds;
  // Episodes per second as well: an agent that finishes in fewer steps spreads its per-episode
  // work (the first searches, the grasp) over fewer of them.
  const double eps = o.episodes / step_seconds;
  // The planner's rest: what a planned step does besides the rollouts and the voices (the goal,
  // the routines' triggers, the field's aim, commitment, the timers' own reads).
  double planner_inside = profile.rollout_seconds;
  for (const StepProfile::VoiceTime& v : profile.voice_seconds) planner_inside += v.seconds;
  const double planner_rest =
      std::max(0.0, profile.seconds[static_cast<std::size_t>(StepPart::kPlanner)] - planner_inside);
  if (o.json) {
    nlohmann::ordered_json j{{"rays", to_string(config.world.rays)},
                             {"steps_per_second", sps}, {"episodes_per_second", eps},
                             {"ray_floor_us", ray_us},
                             {"step_us", step_us}, {"ratio", step_us / ray_us},
                             {"steps", steps}, {"episodes", o.episodes}};
    nlohmann::ordered_json shares;
    for (std::size_t k = 0; k < kStepPartNames.size(); ++k)
      shares[kStepPartNames[k]] = share(profile.seconds[k]);
    shares["other"] = share(other_seconds);
    j["shares"] = shares;
    nlohmann::ordered_json planner{{"rollouts", share(profile.rollout_seconds)}};
    for (const StepProfile::VoiceTime& v : profile.voice_seconds) planner[v.name] = share(v.seconds);
    planner["rest"] = share(planner_rest);
    j["planner_shares"] = planner;
    j["profiled_step_us"] = 1e6 * profiled_seconds / static_cast<double>(steps);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("rays backend      %s\n", to_string(config.world.rays));
    std::printf("episodes          %d (%lld steps)\n", o.episodes, steps);
    std::printf("agent steps/s     %.0f\n", sps);
    std::printf("episodes/s        %.1f\n", eps);
    std::printf("step              %.2f us\n", step_us);
    std::printf("ray floor (%zu rays) %.2f us\n", fan.angles.size(), ray_us);
    std::printf("ratio             %.2f\n", step_us / ray_us);
    std::printf("shares of a step (timed again, with its row logged: %.2f us)\n",
                1e6 * profiled_seconds / static_cast<double>(steps));
    const auto row = [&](const char* name, double seconds) {
      std::printf("  %-12s %5.1f%%  %6.2f us\n", name, 100.0 * share(seconds),
                  1e6 * seconds / static_cast<double>(steps));
    };
    for (std::size_t k = 0; k < kStepPartNames.size(); ++k) {
      row(kStepPartNames[k], profile.seconds[k]);
      if (static_cast<StepPart>(k) != StepPart::kPlanner) continue;
      const auto sub = [&](const std::string& name, double seconds) {
        row(("  " + name).c_str(), seconds);
      };
      sub("rollouts", profile.rollout_seconds);
      for (const StepProfile::VoiceTime& v : profile.voice_seconds) sub(v.name, v.seconds);
      sub("rest", planner_rest);
    }
    row("other", other_seconds);
  }
  return sink < 0 ? 1 : 0;  // keeps the ray loop from being optimised away
}

}  // namespace

Action register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "measure agent steps per second and the ray floor");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  cmd->add_option("--episodes", o->episodes, "episodes to run (seeds seed .. seed+N-1)")->capture_default_str()
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  cmd->add_flag("--json", o->json, "print one JSON object");
  CLI::Option* batch = cmd->add_option("--batch", o->batch,
                  "bench a batch of N episodes (seeds seed .. seed+N-1, restarted as they end) against "
                  "the same episodes alone")
      ->check(integer_in(1, 65536));
  cmd->add_option("--threads", o->batch_options.threads, "--batch: threads stepping the batch")
      ->capture_default_str()->check(integer_in(1, 256))->needs(batch);
  cmd->add_option("--batch-steps", o->batch_options.batch_steps,
                  "--batch: steps of the batch (default: about 64,000 episode steps in all)")
      ->check(integer_in(1, std::numeric_limits<int>::max()))->needs(batch);
  cmd->add_option("--advance", o->batch_options.advance,
                  "--batch: steps per call: 1 steps the batch with step(), K > 1 with advance(K), each "
                  "slot K steps in a row")
      ->capture_default_str()->check(integer_in(1, 1000000))->needs(batch);
  cmd->add_option("--rounds", o->batch_options.rounds,
                  "--batch: rounds of the batch then the same episodes alone (medians reported)")
      ->capture_default_str()->check(integer_in(1, 1000))->needs(batch);
  cmd->add_option("--batch-rays", o->batch_rays,
                  "--batch: the observation's rays, sensed (the step's own) or current (a fresh fan)")
      ->capture_default_str()->check(CLI::IsMember({"sensed", "current"}))->needs(batch);
  return [o] { return bench(*o); };
}

}  // namespace aif::cli
