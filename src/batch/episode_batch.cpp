// The batch of include/aif/batch/episode_batch.hpp: slots of episodes, one parallel loop per
// call (WorkerPool), each slot writing only its own rows of the buffers.
#include "aif/batch/episode_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch/batch_memory.hpp"
#include "aif/episode.hpp"
#include "aif/episode_summary.hpp"
#include "aif/error.hpp"
#include "aif/math.hpp"
#include "aif/observation.hpp"
#include "aif/phase.hpp"
#include "aif/plant.hpp"
#include "aif/primitives.hpp"
#include "aif/rng.hpp"
#include "aif/step_record.hpp"
#include "aif/world.hpp"
#include "worker_pool.hpp"

namespace aif {

namespace {

void size_observation(BatchObservation& o, size_t n, size_t rays) {
  o.rays.assign(n * rays, 0.0);
  o.goal_bearing.assign(n, 0.0);
  o.goal_distance.assign(n, 0.0);
  o.has_object.assign(n, 0);
  o.velocities.assign(n * 2, 0.0);
  o.pose.assign(n * 3, 0.0);
}

template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

size_t observation_bytes(const BatchObservation& o) {
  return bytes(o.rays) + bytes(o.goal_bearing) + bytes(o.goal_distance) + bytes(o.has_object) +
         bytes(o.velocities) + bytes(o.pose);
}

// Row i of `from` into row i of `to`.
void copy_row(const BatchObservation& from, BatchObservation& to, size_t i, size_t rays) {
  std::copy_n(from.rays.begin() + static_cast<std::ptrdiff_t>(i * rays), rays,
              to.rays.begin() + static_cast<std::ptrdiff_t>(i * rays));
  to.goal_bearing[i] = from.goal_bearing[i];
  to.goal_distance[i] = from.goal_distance[i];
  to.has_object[i] = from.has_object[i];
  for (size_t k = 0; k < 2; ++k) to.velocities[2 * i + k] = from.velocities[2 * i + k];
  for (size_t k = 0; k < 3; ++k) to.pose[3 * i + k] = from.pose[3 * i + k];
}

// The fields a slot's current episode shows in BatchStep and an ended episode keeps in
// BatchEnded, in one list, so that sizing, restarting and copying them cannot miss one:
// f(step_field, ended_field, value at the start of an episode).
// (Step, Ended: BatchStep and BatchEnded, const or not.)
template <class Step, class Ended, class F>
void for_each_episode_field(Step& s, Ended& e, F&& f) {
  f(s.phase, e.phase, static_cast<int8_t>(Phase::kSeek));
  f(s.primitive, e.primitive, int32_t{-1});
  f(s.blocked, e.blocked, uint8_t{0});
  f(s.routine, e.routine, uint8_t{0});
  f(s.seed, e.seed, uint64_t{0});
  f(s.steps, e.steps, int32_t{0});
  f(s.routine_steps, e.routine_steps, int32_t{0});
  f(s.episode_return, e.episode_return, 0.0);
}

}  // namespace

uint64_t next_episode_seed(uint64_t seed) {
  // 53 bits, as aif eval's seeds: exact in a double, so JSON tools keep them.
  Rng rng(seed ^ 0x3C6EF372FE94F82Bull);
  return rng.next_u64() >> 11;
}

EpisodeBatch::EpisodeBatch(const Config& config, std::vector<Scene> scenes,
                           std::span<const uint64_t> seeds, BatchOptions options)
    : config_(config), scenes_(std::move(scenes)), options_(options) {
  const size_t n = seeds.size();
  if (n == 0) throw InputError("EpisodeBatch: expected at least one seed, got none");
  if (scenes_.size() != 1 && scenes_.size() != n) {
    throw InputError("EpisodeBatch: expected one scene or one per seed (" + std::to_string(n) +
                     "), got " + std::to_string(scenes_.size()));
  }
  if (options_.threads < 1)
    throw InputError("EpisodeBatch: threads: expected an integer >= 1, got " + std::to_string(options_.threads));
  check_batch_memory(n, config_, scenes_.front());  // before anything large is allocated
  slots_.resize(n);
  for (size_t i = 0; i < n; ++i) slots_[i].scene = &scenes_[scenes_.size() == 1 ? 0 : i];
  // The primitives and the fan from a throwaway planner's config: the same for every slot.
  for (const Primitive& p : make_primitives(config_.primitives)) primitive_names_.push_back(p.name);
  ray_count_ = ray_angles(config_.sensing).size();

  size_observation(observation_, n, ray_count_);
  size_observation(ended_.observation, n, ray_count_);
  step_.reward.assign(n, 0.0);
  step_.terminated.assign(n, 0);
  step_.truncated.assign(n, 0);
  for_each_episode_field(step_, ended_, [n](auto& step, auto& ended, auto fresh) {
    step.assign(n, fresh);
    ended.assign(n, fresh);
  });
  ended_.ended.assign(n, 0);
  ended_.summary.resize(n);

  pool_ = std::make_unique<batch::WorkerPool>(options_.threads);
  reset(seeds);
}

EpisodeBatch::~EpisodeBatch() = default;

int EpisodeBatch::threads() const { return pool_->threads(); }

size_t EpisodeBatch::buffer_bytes() const {
  size_t total = observation_bytes(observation_) + observation_bytes(ended_.observation) +
                 bytes(step_.reward) + bytes(step_.terminated) + bytes(step_.truncated) +
                 bytes(ended_.ended) + ended_.summary.size() * sizeof(EpisodeSummary);
  for_each_episode_field(step_, ended_, [&total](auto& step, auto& ended, auto) {
    total += bytes(step) + bytes(ended);
  });
  return total;
}

void EpisodeBatch::reset(std::span<const uint64_t> seeds) {
  const std::vector<uint8_t> all(size(), 1);
  reset(seeds, all);
}

void EpisodeBatch::reset(std::span<const uint64_t> seeds, std::span<const uint8_t> mask) {
  if (seeds.size() != size())
    throw InputError("EpisodeBatch.reset: expected " + std::to_string(size()) + " seeds, got " +
                     std::to_string(seeds.size()));
  if (mask.size() != size())
    throw InputError("EpisodeBatch.reset: expected a mask of " + std::to_string(size()) + ", got " +
                     std::to_string(mask.size()));
  finished_.clear();  // finished() tells of the last step, and a reset is not one
  pool_->run(size(), [&](size_t i) {
    if (!mask[i]) return;
    ended_.ended[i] = 0;
    start(i, seeds[i]);
  });
  failed_ = false;
}

void EpisodeBatch::start(size_t i, uint64_t seed) {
  Slot& slot = slots_[i];
  slot.episode.reset();  // the old episode's memory first, so the peak stays one per slot
  slot.episode = std::make_unique<Episode>(config_, *slot.scene, seed);
  slot.reset_pending = false;
  if (options_.calibrate && config_.calibration.enabled) slot.episode->calibrate();
  step_.reward[i] = 0.0;
  step_.terminated[i] = 0;
  step_.truncated[i] = 0;
  for_each_episode_field(step_, ended_, [i](auto& step, auto&, auto fresh) { step[i] = fresh; });
  step_.seed[i] = seed;
  observe(i);
}

void EpisodeBatch::observe(size_t i) {
  const Episode& e = *slots_[i].episode;
  const PlanarState& s = e.plant_state();
  double* rays = observation_.rays.data() + i * ray_count_;
  if (options_.rays == BatchRays::kSensed && e.steps_taken() > 0) {
    std::copy_n(e.observation().ranges.begin(), ray_count_, rays);
  } else {
    current_rays(e, std::span<double>(rays, ray_count_));
  }
  const TaskObservation o = observe_task(e);
  observation_.goal_bearing[i] = o.goal_bearing;
  observation_.goal_distance[i] = o.goal_distance;
  observation_.has_object[i] = o.has_object;
  observation_.velocities[2 * i] = o.v;
  observation_.velocities[2 * i + 1] = o.omega;
  observation_.pose[3 * i] = s.x;
  observation_.pose[3 * i + 1] = s.y;
  observation_.pose[3 * i + 2] = s.theta;
}

void EpisodeBatch::check_usable() const {
  if (failed_)
    throw std::logic_error("EpisodeBatch: a step failed (an episode raised); reset() before stepping again");
}

void EpisodeBatch::step() {
  check_usable();
  step_all(Mode::kAgent, nullptr, nullptr);
}

void EpisodeBatch::advance(int steps) {
  check_usable();
  if (steps < 1)
    throw InputError("EpisodeBatch.advance: steps: expected an integer >= 1, got " + std::to_string(steps));
  step_all(Mode::kAgent, nullptr, nullptr, steps);
}

void EpisodeBatch::step_primitives(std::span<const int32_t> primitives) {
  check_usable();
  if (primitives.size() != size())
    throw InputError("EpisodeBatch.step: expected " + std::to_string(size()) + " actions, got " +
                     std::to_string(primitives.size()));
  const auto count = static_cast<int32_t>(primitive_names_.size());
  for (size_t i = 0; i < size(); ++i) {
    if (primitives[i] < 0 || primitives[i] >= count) {
      throw InputError("EpisodeBatch.step: action " + std::to_string(i) + ": expected a primitive in [0, " +
                       std::to_string(count - 1) + "], got " + std::to_string(primitives[i]));
    }
  }
  step_all(Mode::kPrimitive, primitives.data(), nullptr);
}

void EpisodeBatch::step_commands(std::span<const double> commands) {
  check_usable();
  if (commands.size() != 2 * size())
    throw InputError("EpisodeBatch.step: expected " + std::to_string(size()) + " commands (v, omega), got " +
                     std::to_string(commands.size()) + " numbers");
  for (size_t k = 0; k < commands.size(); ++k) {
    if (!std::isfinite(commands[k])) {
      throw InputError("EpisodeBatch.step: action " + std::to_string(k / 2) + ": " +
                       (k % 2 ? "omega" : "v") + ": expected a finite number");
    }
  }
  step_all(Mode::kCommand, nullptr, commands.data());
}

void EpisodeBatch::step_all(Mode mode, const int32_t* primitives, const double* commands,
                            int steps) {
  finished_.clear();
  try {
    pool_->run(size(), [&](size_t i) {
      slots_[i].finished.clear();
      for (int s = 0; s < steps; ++s) step_slot(i, mode, primitives, commands);
    });
  } catch (...) {
    failed_ = true;
    throw;
  }
  // (Each slot's list is emptied when its task starts, so a failed call leaves nothing stale.)
  for (const Slot& slot : slots_) finished_.insert(finished_.end(), slot.finished.begin(), slot.finished.end());
}

void EpisodeBatch::step_slot(size_t i, Mode mode, const int32_t* primitives, const double* commands) {
  ended_.ended[i] = 0;
  Slot& slot = slots_[i];
  if (slot.reset_pending) {  // AutoReset::kNextStep: this step only starts the next episode
    start(i, next_episode_seed(step_.seed[i]));
    return;
  }
  Episode& e = *slot.episode;
  if (e.done()) {  // AutoReset::kDisabled: an ended slot stays as it is
    step_.reward[i] = 0.0;
    return;
  }

  const TaskStepStart begin = task_step_start(e);
  const StepRecord* r = nullptr;
  switch (mode) {
    case Mode::kAgent: r = &e.step(); break;
    case Mode::kPrimitive:
      r = &e.step_primitive(primitive_names_[static_cast<size_t>(primitives[i])], options_.routines);
      break;
    case Mode::kCommand:
      r = &e.step_with(Command{commands[2 * i], commands[2 * i + 1]}, options_.routines);
      break;
  }

  const TaskStepResult t = task_step_result(options_.reward, begin, e, *r);
  step_.reward[i] = t.reward;
  step_.terminated[i] = t.terminated ? 1 : 0;
  step_.truncated[i] = t.truncated ? 1 : 0;
  step_.phase[i] = static_cast<int8_t>(r->phase);
  step_.primitive[i] = r->primitive;
  step_.blocked[i] = r->blocked ? 1 : 0;
  step_.routine[i] = t.routine ? 1 : 0;
  step_.steps[i] = e.steps_taken();
  step_.routine_steps[i] += t.routine ? 1 : 0;
  step_.episode_return[i] += t.reward;
  observe(i);
  if (!e.done()) return;

  ended_.ended[i] = 1;
  for_each_episode_field(step_, ended_, [i](auto& step, auto& ended, auto) { ended[i] = step[i]; });
  ended_.summary[i] = e.summary();
  slot.finished.push_back(FinishedEpisode{i, ended_.seed[i], ended_.steps[i], ended_.routine_steps[i],
                                          ended_.episode_return[i], ended_.summary[i]});
  switch (options_.auto_reset) {
    case AutoReset::kSameStep: {
      copy_row(observation_, ended_.observation, i, ray_count_);
      // The new episode's first observation and counters, with the ended step's reward and
      // flags (Gymnasium's same-step autoreset).
      const double last_reward = step_.reward[i];
      const uint8_t terminated = step_.terminated[i], truncated = step_.truncated[i];
      start(i, next_episode_seed(step_.seed[i]));
      step_.reward[i] = last_reward;
      step_.terminated[i] = terminated;
      step_.truncated[i] = truncated;
      break;
    }
    case AutoReset::kNextStep: slot.reset_pending = true; break;
    case AutoReset::kDisabled: break;
  }
}

}  // namespace aif
