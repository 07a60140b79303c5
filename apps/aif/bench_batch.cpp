#include "bench_batch.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "aif/episode.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

nlohmann::ordered_json bench_batch(const Config& config, const Scene& scene, uint64_t seed,
                                   const BatchBenchOptions& o) {
  const auto n = static_cast<size_t>(o.slots);
  const long long k = o.batch_steps > 0 ? o.batch_steps : (64000 + o.slots - 1) / o.slots;
  std::vector<uint64_t> seeds(n);
  for (size_t i = 0; i < n; ++i) seeds[i] = seed + i;
  BatchOptions options;
  options.threads = o.threads;
  options.rays = o.rays;

  // The batch first, so that its resident growth is its own (not memory the loop freed).
  long long ended = 0;
  int threads = 0;
  size_t buffer_bytes = 0;
  const long rss_before = resident_kib();
  const auto t0 = Clock::now();
  long rss_after = 0;
  {
    EpisodeBatch batch(config, {scene}, seeds, options);
    threads = batch.threads();
    for (long long s = 0; s < k; ++s) {
      batch.step();
      for (const uint8_t e : batch.ended().ended) ended += e;
    }
    rss_after = resident_kib();
    buffer_bytes = batch.buffer_bytes();
  }
  const auto t1 = Clock::now();

  // The same episodes, one at a time: each slot's seeds in turn, the next episode built as
  // soon as one ends (as the batch does), the same number of steps.
  double step_seconds = 0.0;
  const auto t2 = Clock::now();
  for (size_t i = 0; i < n; ++i) {
    uint64_t s = seeds[i];
    auto make = [&] {
      auto e = std::make_unique<Episode>(config, scene, s);
      if (config.calibration.enabled) e->calibrate();
      return e;
    };
    std::unique_ptr<Episode> e = make();
    auto a = Clock::now();
    for (long long j = 0; j < k; ++j) {
      e->step();
      if (!e->done()) continue;
      const auto b = Clock::now();
      step_seconds += seconds(a, b);
      s = next_episode_seed(s);
      e.reset();
      e = make();
      a = Clock::now();
    }
    step_seconds += seconds(a, Clock::now());
  }
  const auto t3 = Clock::now();

  const auto steps = static_cast<long long>(n) * k;
  const double batch_sps = static_cast<double>(steps) / seconds(t0, t1);
  const double single_sps = static_cast<double>(steps) / seconds(t2, t3);
  return nlohmann::ordered_json{
      {"rays", to_string(config.world.rays)},
      {"batch", o.slots},
      {"threads", threads},
      {"batch_rays", kBatchRaysWords[static_cast<size_t>(o.rays)]},
      {"batch_steps", k},
      {"steps", steps},
      {"episodes_ended", ended},
      {"batch_steps_per_second", batch_sps},
      {"single_steps_per_second", single_sps},
      {"speedup", batch_sps / single_sps},
      {"single_step_only_steps_per_second", static_cast<double>(steps) / step_seconds},
      {"resident_growth_bytes_per_slot",
       static_cast<double>(rss_after - rss_before) * 1024.0 / static_cast<double>(n)},
      {"buffer_bytes_per_slot", static_cast<double>(buffer_bytes) / static_cast<double>(n)},
      {"sizeof_episode", sizeof(Episode)},
  };
}

void print_batch_bench(const nlohmann::ordered_json& j) {
  std::printf("rays backend      %s\n", j["rays"].get<std::string>().c_str());
  std::printf("batch             %d slots x %lld steps (%lld steps, %lld episodes ended), %d threads, rays %s\n",
              j["batch"].get<int>(), j["batch_steps"].get<long long>(), j["steps"].get<long long>(),
              j["episodes_ended"].get<long long>(), j["threads"].get<int>(),
              j["batch_rays"].get<std::string>().c_str());
  std::printf("batch steps/s     %.0f\n", j["batch_steps_per_second"].get<double>());
  std::printf("alone steps/s     %.0f (the same episodes one at a time; %.0f counting the steps only)\n",
              j["single_steps_per_second"].get<double>(), j["single_step_only_steps_per_second"].get<double>());
  std::printf("speed-up          %.2f\n", j["speedup"].get<double>());
  std::printf("memory per slot   %.0f KiB resident growth (buffers %.0f bytes, sizeof(Episode) %d)\n",
              j["resident_growth_bytes_per_slot"].get<double>() / 1024.0,
              j["buffer_bytes_per_slot"].get<double>(), j["sizeof_episode"].get<int>());
}

}  // namespace aif::cli
