// Many episodes at once: N collect-and-return episodes stepped together on a pool of threads,
// each choosing its own action with the agent (step()) or taking one from outside
// (step_primitives, step_commands), with finished episodes replaced by new ones (Gymnasium's
// autoreset), and what each slot observes laid out as structure-of-arrays buffers owned by the
// batch: one contiguous array per field, row i for slot i, at addresses that never change
// (Python views them without copying: aif.vector.CollectReturnVectorEnv).
//
// Determinism: every episode owns its world, belief, model and random streams, and slot i's
// seeds follow from the seed it was given alone (next_episode_seed), so the buffers and the
// summaries after any sequence of calls are the same bytes whatever the number of threads and
// whichever thread steps which slot. Slot i equals an aif::Episode with the same seed stepped
// alone (tests/episode_batch_test.cpp checks both).
//
// A layer of its own (aif_batch: aif_core + threads), since the core runs without threads.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "aif/batch/collect_return.hpp"
#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/episode_summary.hpp"
#include "aif/scene.hpp"

namespace aif {

namespace batch {
class WorkerPool;
}

// When a slot whose episode ended starts the next one (Gymnasium's AutoresetMode).
enum class AutoReset {
  kSameStep,  // within the step that ended it: the step's observation is the new episode's
              // first, the ended one's last is kept in BatchEnded::observation
  kNextStep,  // on the following step, which only resets the slot (reward 0, flags false)
  kDisabled,  // never: the slot stays ended (its steps do nothing) until reset()
};
inline constexpr std::array<const char*, 3> kAutoResetWords{"same_step", "next_step", "disabled"};

// What the observation's rays are.
enum class BatchRays {
  kCurrent,  // fresh ranges from the pose after the step (aif.gym's CollectReturnEnv): one
             // more fan of ray tests per step
  kSensed,   // the ranges the step sensed, from the pose before it (its noise and dropout
             // included; free); at a reset, fresh ranges
};
inline constexpr std::array<const char*, 2> kBatchRaysWords{"current", "sensed"};

struct BatchOptions {
  int threads = 1;           // threads stepping the batch, the caller's included (>= 1)
  AutoReset auto_reset = AutoReset::kSameStep;
  bool calibrate = true;     // a new episode calibrates (sec 7.2) when calibration.enabled,
                             // as aif run, aif bench and aif.gym do
  bool routines = true;      // external actions: the grasp, post-pickup and escape routines
                             // still take over when they trigger (Episode::step_with)
  BatchRays rays = BatchRays::kCurrent;
  RewardWeights reward;      // the task's reward (collect_return.hpp)
};

// The seed of the episode a slot starts after the one with `seed` ended (auto-reset).
uint64_t next_episode_seed(uint64_t seed);

// One observation per slot (aif.gym's observation, plus the pose), structure of arrays.
struct BatchObservation {
  std::vector<double> rays;           // N x R: range of every ray (m), see BatchRays
  std::vector<double> goal_bearing;   // N: to the current goal, wrapped to [-pi, pi) (rad)
  std::vector<double> goal_distance;  // N: to the current goal (m)
  std::vector<int8_t> has_object;     // N: 1 once the object is held
  std::vector<double> velocities;     // N x 2: the plant's [v, omega] (m/s, rad/s)
  std::vector<double> pose;           // N x 3: the plant's [x, y, theta] (m, m, rad)
};

// What the last step did in each slot, and each slot's current episode. After a same-step
// reset the slot shows its new episode (phase kSeek, primitive -1, counters 0) but the ended
// step's reward, terminated and truncated; the ended step's own fields are in BatchEnded.
struct BatchStep {
  std::vector<double> reward;         // N: RewardWeights
  std::vector<uint8_t> terminated;    // N: 0/1, the episode succeeded
  std::vector<uint8_t> truncated;     // N: 0/1, it ended otherwise (the step cap)
  std::vector<int8_t> phase;          // N: Phase of the step (kSeek after a reset)
  std::vector<int32_t> primitive;     // N: the primitive it applied, -1 for none
  std::vector<uint8_t> blocked;       // N: 0/1, the plant refused the motion
  std::vector<uint8_t> routine;       // N: 0/1, a routine acted instead of the controller
  // The slot's current episode (after a same-step reset, the new one's).
  std::vector<uint64_t> seed;         // N
  std::vector<int32_t> steps;         // N: steps taken
  std::vector<int32_t> routine_steps; // N: of which a routine acted
  std::vector<double> episode_return; // N: sum of the rewards so far
};

// The episodes that ended in the last step: where ended[i], slot i's are filled in.
struct BatchEnded {
  std::vector<uint8_t> ended;         // N: 0/1
  BatchObservation observation;       // its last observation (AutoReset::kSameStep only; in
                                      // the other modes it is still the slot's observation)
  std::vector<uint64_t> seed;         // N
  std::vector<int32_t> steps;         // N
  std::vector<int32_t> routine_steps; // N
  std::vector<double> episode_return; // N
  std::vector<int8_t> phase;          // N: its last step's, as in BatchStep
  std::vector<int32_t> primitive;     // N
  std::vector<uint8_t> blocked;       // N
  std::vector<uint8_t> routine;       // N
  std::vector<EpisodeSummary> summary;  // N: Episode::summary() at its end
};

// An episode that ended during the last call that stepped the batch (EpisodeBatch::finished).
struct FinishedEpisode {
  size_t slot = 0;
  uint64_t seed = 0;
  int32_t steps = 0;
  int32_t routine_steps = 0;
  double episode_return = 0.0;
  EpisodeSummary summary;
};

class EpisodeBatch {
 public:
  // seeds.size() slots (>= 1); slot i runs in scenes[i], or all in scenes[0] when one is
  // given. The config and scenes must be valid (validate_config, validate_scene: as for an
  // Episode). InputError for a bad count; the episodes are built and observed (as reset()).
  EpisodeBatch(const Config& config, std::vector<Scene> scenes, std::span<const uint64_t> seeds,
               BatchOptions options = {});
  ~EpisodeBatch();
  EpisodeBatch(const EpisodeBatch&) = delete;
  EpisodeBatch& operator=(const EpisodeBatch&) = delete;

  // New episodes in every slot (seeds.size() == size()), or only where mask[i] != 0 (the
  // other slots and their seeds untouched; mask.size() == size()).
  void reset(std::span<const uint64_t> seeds);
  void reset(std::span<const uint64_t> seeds, std::span<const uint8_t> mask);

  // One step of every slot, its action chosen by the agent (Episode::step).
  void step();
  // `steps` steps of every slot, each chosen by the agent: exactly what `steps` calls of step()
  // leave in every buffer, but each slot takes its steps in a row on one thread, so its
  // episode's memory stays in that core's cache and the threads meet once, not once a step
  // (docs/benchmarks.md, "Batched episodes"). The episodes that ended on the way are in
  // finished(). InputError for steps < 1. If an episode throws, the other slots still take all
  // their steps, the exception of the lowest slot is rethrown, finished() is empty, and the
  // batch must be reset() before it steps again (as after a step()).
  void advance(int steps);
  // One step of every slot with primitive primitives[i] (an index into primitive_names()),
  // as Episode::step_primitive. InputError, before anything steps, for an index out of range.
  void step_primitives(std::span<const int32_t> primitives);
  // One step of every slot with the command (commands[2i], commands[2i+1]) = (v, omega),
  // clipped by the plant, as Episode::step_with. InputError, before anything steps, for a
  // number that is not finite.
  void step_commands(std::span<const double> commands);

  size_t size() const { return slots_.size(); }
  size_t ray_count() const { return ray_count_; }
  int threads() const;                   // the threads the pool got (see WorkerPool)
  const BatchOptions& options() const { return options_; }
  const Config& config() const { return config_; }
  const std::vector<std::string>& primitive_names() const { return primitive_names_; }

  const BatchObservation& observation() const { return observation_; }
  const BatchStep& last_step() const { return step_; }
  const BatchEnded& ended() const { return ended_; }
  // Every episode that ended during the last step(), step_primitives(), step_commands() or
  // advance(): by slot, and within a slot in the order they ended (empty after a reset()).
  const std::vector<FinishedEpisode>& finished() const { return finished_; }
  const Episode& episode(size_t i) const { return *slots_.at(i).episode; }

  // Bytes of the buffers above (without the summaries' heap), for the docs' memory figure.
  size_t buffer_bytes() const;

 private:
  struct Slot {
    const Scene* scene = nullptr;
    std::unique_ptr<Episode> episode;
    bool reset_pending = false;  // AutoReset::kNextStep: ended in the last step
    std::vector<FinishedEpisode> finished;  // ended during the current call
  };
  enum class Mode { kAgent, kPrimitive, kCommand };

  void start(size_t i, uint64_t seed);     // a new episode in slot i, observed
  void observe(size_t i);                  // observation_ row i from slot i's episode
  void step_slot(size_t i, Mode mode, const int32_t* primitives, const double* commands);
  void step_all(Mode mode, const int32_t* primitives, const double* commands, int steps = 1);
  void check_usable() const;

  Config config_;
  std::vector<Scene> scenes_;
  BatchOptions options_;
  size_t ray_count_ = 0;
  std::vector<std::string> primitive_names_;
  std::vector<Slot> slots_;
  BatchObservation observation_;
  BatchStep step_;
  BatchEnded ended_;
  std::vector<FinishedEpisode> finished_;
  std::unique_ptr<batch::WorkerPool> pool_;
  bool failed_ = false;  // a step threw: reset() before the next step
};

}  // namespace aif
