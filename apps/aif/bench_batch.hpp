// aif bench --batch N: the batch of episodes (include/aif/batch/episode_batch.hpp) against the
// same episodes stepped one at a time, and the batch's memory per slot.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "aif/batch/episode_batch.hpp"

namespace aif::cli {

struct BatchBenchOptions {
  int slots = 64;             // --batch
  int threads = 1;            // --threads
  long long batch_steps = 0;  // --batch-steps; 0: about 64,000 episode steps in all
  BatchRays rays = BatchRays::kSensed;  // --batch-rays
  int rounds = 5;             // --rounds: batch-then-alone pairs; the medians are reported
  int advance = 1;            // --advance: steps per call (EpisodeBatch::advance; 1: step())
};

// Rounds of: the batch (planner-driven, same-step autoreset) for the batch steps, then the same
// episodes alone on this thread (slot i's seeds seed + i, then next_episode_seed: each built,
// calibrated when calibration.enabled and stepped, the same steps in all); both timings include
// the episodes' construction and calibration. Reports the medians over the rounds (speed-up:
// the median of each round's ratio) and the first round's memory per slot. The JSON object
// `aif bench --batch --json` prints.
nlohmann::ordered_json bench_batch(const Config& config, const Scene& scene, uint64_t seed,
                                   const BatchBenchOptions& o);

// The text form of that object.
void print_batch_bench(const nlohmann::ordered_json& j);

}  // namespace aif::cli
