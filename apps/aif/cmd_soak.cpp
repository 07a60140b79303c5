// aif soak: many episodes back to back in one process, to show that memory does not grow.
// Resident memory is sampled after the first episode (when every buffer has reached its working
// size) and at the end; growth is reported as a percentage of the first sample. Every step's pose
// is checked against the walls and the boxes: a footprint in one (only the centre under
// plant.collision ray) fails the soak.
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "aif/episode.hpp"
#include "aif/footprint_intrusion.hpp"
#include "aif/outputs.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"

namespace aif::cli {

namespace {

struct SoakOptions {
  CommonOptions common;
  long long steps = 1000000;
  double max_growth_percent = 5.0;
  bool json = false;
  bool quiet = false;
};

int soak(const SoakOptions& o) {
  const Config config = resolve_config(o.common);
  const Scene scene = resolve_scene(o.common, config);
  const auto t0 = std::chrono::steady_clock::now();
  long long steps = 0;
  int episodes = 0, successes = 0;
  long after_first = 0, peak = 0;
  ProgressLine line("aif soak", o.quiet);
  // "steps 120000/1000000 (12%) in 31 episodes, 2400 steps/s, ETA 6:06, resident 52 MiB".
  const auto show = [&](bool final) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = el > 0.0 ? steps / el : 0.0;
    const double eta = rate > 0.0 ? (o.steps - steps) / rate : -1.0;
    char buf[256];
    std::snprintf(buf, sizeof buf, "steps %lld/%lld (%d%%) in %d episodes, %.0f steps/s, %s %s, resident %ld MiB",
                  steps, o.steps, static_cast<int>(100.0 * static_cast<double>(steps) / static_cast<double>(o.steps)),
                  episodes, rate, final ? "took" : "ETA", clock_text(final ? el : eta).c_str(),
                  resident_kib() / 1024);
    line.update(buf, final);
  };
  while (steps < o.steps) {
    Episode e(config, scene, o.common.seed + static_cast<uint64_t>(episodes));
    if (config.calibration.enabled) e.calibrate();
    long long episode_steps = 0;
    while (!e.done() && steps < o.steps) {
      e.step();
      ++steps;
      ++episode_steps;
      const PlanarState& p = e.plant_state();
      const double depth = footprint_intrusion(scene, {p.x, p.y}, guarded_radius(config));
      if (depth > kFootprintIntrusionTolerance) {
        if (line.terminal()) show(true);  // end the redrawn line before the message
        std::fprintf(stderr,
                     "aif: soak: episode %d (seed %llu), step %lld: the robot's footprint at "
                     "(%.4f, %.4f) reaches %.4f m into a wall or a box\n",
                     episodes + 1,
                     static_cast<unsigned long long>(o.common.seed + static_cast<uint64_t>(episodes)),
                     episode_steps, p.x, p.y, depth);
        return 1;
      }
      if (line.due()) show(false);
    }
    successes += e.success() ? 1 : 0;
    ++episodes;
    const long rss = resident_kib();
    if (episodes == 1) after_first = rss;
    peak = std::max(peak, rss);
  }
  show(true);
  const long end = resident_kib();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double growth = after_first > 0 ? 100.0 * (end - after_first) / after_first : 0.0;
  if (o.json) {
    nlohmann::ordered_json j{{"steps", steps},           {"episodes", episodes},
                             {"successes", successes},   {"rss_after_first_kib", after_first},
                             {"rss_end_kib", end},       {"rss_peak_kib", peak},
                             {"growth_percent", growth}, {"seconds", seconds}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("steps %lld in %d episodes (%d successes), %.1f s\n", steps, episodes, successes,
                seconds);
    std::printf("resident memory: %ld KiB after the first episode, %ld KiB at the end "
                "(peak %ld KiB): %+.2f%%\n",
                after_first, end, peak, growth);
  }
  if (growth >= o.max_growth_percent) {
    std::fprintf(stderr, "aif: resident memory: grew %.2f%%, at or above --max-growth %s\n", growth,
                 format_double(o.max_growth_percent).c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Action register_soak(CLI::App& app) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* cmd = app.add_subcommand(
      "soak", "run episodes back to back for N steps and report resident-memory growth");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  cmd->add_option("--steps", o->steps, "agent steps in total")
      ->capture_default_str()
      ->check(integer_in(1, std::numeric_limits<long long>::max()));
  cmd->add_option("--max-growth", o->max_growth_percent,
                  "exit 1 if memory grows by this many percent or more")
      ->capture_default_str()
      ->check(number_in(0.0, std::numeric_limits<double>::infinity(), true));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr (the result is still printed)");
  return [o] { return soak(*o); };
}

}  // namespace aif::cli
