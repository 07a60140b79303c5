#include "bench_batch.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aif/episode.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Bytes malloc has handed out and not had back: unlike the resident size, it does not depend
// on what earlier runs freed and the allocator kept. Only glibc's own allocator tells
// (mallinfo2); a sanitizer's replaces it and leaves mallinfo2 at 0, and other C libraries have
// none: then false, and the heap is not measured.
constexpr bool kHeapMeasurable =
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    false;
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    true;
#else
    false;
#endif

size_t heap_in_use() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  if (kHeapMeasurable) return mallinfo2().uordblks;
#endif
  return 0;
}

struct BatchRun {
  double seconds = 0.0;
  long long ended = 0;
  int threads = 0;
  size_t buffer_bytes = 0;
  long resident_growth_kib = 0;
  double heap_bytes = 0.0;  // heap in use with the batch built and stepped, minus before
};

// The batch, planner-driven, for k steps; construction (and calibration) included.
BatchRun run_batch(const Config& config, const Scene& scene, const std::vector<uint64_t>& seeds,
                   const BatchOptions& options, long long k, int advance) {
  BatchRun r;
  const long rss_before = resident_kib();
  const size_t heap_before = heap_in_use();
  const auto t0 = Clock::now();
  {
    EpisodeBatch batch(config, {scene}, seeds, options);
    r.threads = batch.threads();
    for (long long s = 0; s < k; s += advance) {
      batch.advance(static_cast<int>(std::min<long long>(advance, k - s)));  // advance(1) is step()
      r.ended += static_cast<long long>(batch.finished().size());
    }
    r.resident_growth_kib = resident_kib() - rss_before;
    r.heap_bytes = static_cast<double>(heap_in_use()) - static_cast<double>(heap_before);
    r.buffer_bytes = batch.buffer_bytes();
  }
  r.seconds = seconds(t0, Clock::now());
  return r;
}

struct AloneRun {
  double seconds = 0.0;
  double step_seconds = 0.0;  // the steps only, without building the episodes
};

// The same episodes, one at a time on this thread: each slot's seeds in turn, the next episode
// built as soon as one ends (as the batch does), the same number of steps.
AloneRun run_alone(const Config& config, const Scene& scene, const std::vector<uint64_t>& seeds,
                   long long k) {
  AloneRun r;
  const auto t0 = Clock::now();
  for (const uint64_t first : seeds) {
    uint64_t s = first;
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
      r.step_seconds += seconds(a, Clock::now());
      s = next_episode_seed(s);
      e.reset();
      e = make();
      a = Clock::now();
    }
    r.step_seconds += seconds(a, Clock::now());
  }
  r.seconds = seconds(t0, Clock::now());
  return r;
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
  const auto steps = static_cast<long long>(n) * k;
  const auto per_second = [&](double s) { return static_cast<double>(steps) / s; };

  // Rounds of batch then alone, one right after the other, so that load from elsewhere on the
  // machine slows both alike; the speed-up is the median of the rounds' ratios. The memory is
  // the first round's: its batch runs before anything else was allocated and freed.
  std::vector<double> batch_sps, alone_sps, alone_step_sps, speedups;
  BatchRun first;
  for (int round = 0; round < o.rounds; ++round) {
    const BatchRun b = run_batch(config, scene, seeds, options, k, o.advance);
    const AloneRun a = run_alone(config, scene, seeds, k);
    if (round == 0) first = b;
    batch_sps.push_back(per_second(b.seconds));
    alone_sps.push_back(per_second(a.seconds));
    alone_step_sps.push_back(per_second(a.step_seconds));
    speedups.push_back(a.seconds / b.seconds);
  }
  const double slots = static_cast<double>(n);
  return nlohmann::ordered_json{
      {"rays", to_string(config.world.rays)},
      {"batch", o.slots},
      {"threads", first.threads},
      {"batch_rays", kBatchRaysWords[static_cast<size_t>(o.rays)]},
      {"batch_steps", k},
      {"advance", o.advance},
      {"steps", steps},
      {"rounds", o.rounds},
      {"episodes_ended", first.ended},
      {"batch_steps_per_second", median(batch_sps)},
      {"single_steps_per_second", median(alone_sps)},
      {"speedup", median(speedups)},
      {"speedups", speedups},
      {"single_step_only_steps_per_second", median(alone_step_sps)},
      // null where it cannot be measured (kHeapMeasurable)
      {"heap_bytes_per_slot", kHeapMeasurable ? nlohmann::ordered_json(first.heap_bytes / slots) : nlohmann::ordered_json()},
      {"resident_growth_bytes_per_slot", static_cast<double>(first.resident_growth_kib) * 1024.0 / slots},
      {"buffer_bytes_per_slot", static_cast<double>(first.buffer_bytes) / slots},
      {"sizeof_episode", sizeof(Episode)},
  };
}

void print_batch_bench(const nlohmann::ordered_json& j) {
  std::printf("rays backend      %s\n", j["rays"].get<std::string>().c_str());
  std::printf("batch             %d slots x %lld steps (%lld steps, %lld episodes ended), %d threads, rays %s\n",
              j["batch"].get<int>(), j["batch_steps"].get<long long>(), j["steps"].get<long long>(),
              j["episodes_ended"].get<long long>(), j["threads"].get<int>(),
              j["batch_rays"].get<std::string>().c_str());
  std::printf("steps per call    %d (%s)\n", j["advance"].get<int>(),
              j["advance"].get<int>() == 1 ? "step()" : "advance()");
  std::printf("rounds            %d, each the batch then the same episodes alone (medians below)\n",
              j["rounds"].get<int>());
  std::printf("batch steps/s     %.0f\n", j["batch_steps_per_second"].get<double>());
  std::printf("alone steps/s     %.0f (the same episodes one at a time; %.0f counting the steps only)\n",
              j["single_steps_per_second"].get<double>(), j["single_step_only_steps_per_second"].get<double>());
  std::printf("speed-up          %.2f (rounds:", j["speedup"].get<double>());
  for (const auto& s : j["speedups"]) std::printf(" %.2f", s.get<double>());
  std::printf(")\n");
  const std::string heap = j["heap_bytes_per_slot"].is_null()
                               ? std::string("heap not measured (no glibc allocator)")
                               : std::to_string(std::lround(j["heap_bytes_per_slot"].get<double>() / 1024.0)) + " KiB heap";
  std::printf("memory per slot   %s (%.0f KiB resident growth; buffers %.0f bytes, sizeof(Episode) %d)\n",
              heap.c_str(), j["resident_growth_bytes_per_slot"].get<double>() / 1024.0,
              j["buffer_bytes_per_slot"].get<double>(), j["sizeof_episode"].get<int>());
}

}  // namespace aif::cli
