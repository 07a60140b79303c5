// The batch of include/aif/batch/episode_batch.hpp: the same bytes whatever the thread count,
// each slot the same as an Episode stepped alone, the three autoreset modes, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "aif/batch/episode_batch.hpp"
#include "aif/error.hpp"
#include "aif/outputs.hpp"
#include "aif/rng.hpp"
#include "episode/episode_state.hpp"

namespace aif {
namespace {

// A short step cap, so that within a few hundred steps some episodes succeed, others reach
// the cap, and slots restart at different steps.
Config batch_test_config(int max_steps = 260) {
  Config c;
  c.task.max_steps = max_steps;
  return c;
}

std::vector<uint64_t> batch_seeds(size_t n, uint64_t first = 0) {
  std::vector<uint64_t> s(n);
  for (size_t i = 0; i < n; ++i) s[i] = first + i;
  return s;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

std::string summary_text(const EpisodeSummary& s) { return summary_to_json(s, 0.0).dump(); }

// Every buffer of the batch, byte for byte, and the summaries of the episodes that ended.
void expect_same_batch(const EpisodeBatch& a, const EpisodeBatch& b, int step) {
  const BatchObservation &oa = a.observation(), &ob = b.observation();
  EXPECT_TRUE(same_bytes(oa.rays, ob.rays)) << "step " << step;
  EXPECT_TRUE(same_bytes(oa.goal_bearing, ob.goal_bearing)) << "step " << step;
  EXPECT_TRUE(same_bytes(oa.goal_distance, ob.goal_distance)) << "step " << step;
  EXPECT_TRUE(same_bytes(oa.has_object, ob.has_object)) << "step " << step;
  EXPECT_TRUE(same_bytes(oa.velocities, ob.velocities)) << "step " << step;
  EXPECT_TRUE(same_bytes(oa.pose, ob.pose)) << "step " << step;
  const BatchStep &sa = a.last_step(), &sb = b.last_step();
  EXPECT_TRUE(same_bytes(sa.reward, sb.reward)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.terminated, sb.terminated)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.truncated, sb.truncated)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.phase, sb.phase)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.primitive, sb.primitive)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.blocked, sb.blocked)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.routine, sb.routine)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.seed, sb.seed)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.steps, sb.steps)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.routine_steps, sb.routine_steps)) << "step " << step;
  EXPECT_TRUE(same_bytes(sa.episode_return, sb.episode_return)) << "step " << step;
  const BatchEnded &ea = a.ended(), &eb = b.ended();
  ASSERT_TRUE(same_bytes(ea.ended, eb.ended)) << "step " << step;
  EXPECT_TRUE(same_bytes(ea.observation.rays, eb.observation.rays)) << "step " << step;
  EXPECT_TRUE(same_bytes(ea.observation.pose, eb.observation.pose)) << "step " << step;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!ea.ended[i]) continue;
    EXPECT_EQ(summary_text(ea.summary[i]), summary_text(eb.summary[i])) << "step " << step << " slot " << i;
  }
}

// The actions of step k for slot i in the external modes: fixed pseudo-random draws.
std::vector<int32_t> batch_primitives(size_t n, int k) {
  std::vector<int32_t> a(n);
  Rng rng(static_cast<uint64_t>(k) * 7919u + 1);
  for (size_t i = 0; i < n; ++i) a[i] = static_cast<int32_t>(rng.next_u64() % 9);
  return a;
}

std::vector<double> batch_commands(size_t n, int k) {
  std::vector<double> c(2 * n);
  Rng rng(static_cast<uint64_t>(k) * 104729u + 3);
  for (size_t i = 0; i < n; ++i) {
    c[2 * i] = rng.uniform(-0.3, 1.2);  // beyond v_cmd_max: clipped by the plant
    c[2 * i + 1] = rng.uniform(-1.5, 1.5);
  }
  return c;
}

enum class BatchDrive { kAgent, kPrimitives, kCommands };

void drive(EpisodeBatch& b, BatchDrive how, int k) {
  switch (how) {
    case BatchDrive::kAgent: b.step(); break;
    case BatchDrive::kPrimitives: b.step_primitives(batch_primitives(b.size(), k)); break;
    case BatchDrive::kCommands: b.step_commands(batch_commands(b.size(), k)); break;
  }
}

// What most tests set up: the short-cap config, and batches of it in the default room.
class EpisodeBatchTest : public ::testing::Test {
 protected:
  std::unique_ptr<EpisodeBatch> make_batch(const std::vector<uint64_t>& seeds, BatchOptions o = {}) const {
    return std::make_unique<EpisodeBatch>(config, std::vector<Scene>{default_scene()}, seeds, o);
  }

  const Config config = batch_test_config();
};

TEST_F(EpisodeBatchTest, SameBytesWhateverTheThreadCount) {
  const std::vector<uint64_t> seeds = batch_seeds(6, 10);
  for (const BatchDrive how : {BatchDrive::kAgent, BatchDrive::kPrimitives, BatchDrive::kCommands}) {
    SCOPED_TRACE(static_cast<int>(how));
    std::vector<std::unique_ptr<EpisodeBatch>> batches;
    for (const int threads : {1, 2, 4}) {
      BatchOptions o;
      o.threads = threads;
      batches.push_back(make_batch(seeds, o));
    }
    EXPECT_EQ(batches[2]->threads(), 4);
    int successes = 0, caps = 0;
    for (int k = 0; k < 600; ++k) {
      for (auto& b : batches) drive(*b, how, k);
      for (size_t t = 1; t < batches.size(); ++t) expect_same_batch(*batches[0], *batches[t], k);
      const EpisodeBatch& b = *batches[0];
      for (size_t i = 0; i < b.size(); ++i) {
        successes += b.ended().ended[i] && b.last_step().terminated[i];
        caps += b.ended().ended[i] && b.last_step().truncated[i];
      }
      if (HasFailure()) return;
    }
    EXPECT_GE(successes + caps, 6);  // every slot restarted at least once
    if (how == BatchDrive::kAgent) EXPECT_GE(successes, 1);
  }
}

// Slot i of a batch against an Episode with the slot's seed stepped alone, in every mode: the
// plant, the sensed ranges, the observation, and at each end the summary and the next seed.
TEST_F(EpisodeBatchTest, EachSlotEqualsAnEpisodeSteppedAlone) {
  const std::vector<uint64_t> seeds{3, 41, 7};
  for (const BatchDrive how : {BatchDrive::kAgent, BatchDrive::kPrimitives, BatchDrive::kCommands}) {
    SCOPED_TRACE(static_cast<int>(how));
    BatchOptions o;
    o.threads = 2;
    const std::unique_ptr<EpisodeBatch> batch = make_batch(seeds, o);
    EpisodeBatch& b = *batch;
    std::vector<std::unique_ptr<Episode>> alone;
    auto start_alone = [&](size_t i, uint64_t seed) {
      alone[i] = std::make_unique<Episode>(config, default_scene(), seed);
      alone[i]->calibrate();
    };
    alone.resize(seeds.size());
    for (size_t i = 0; i < seeds.size(); ++i) start_alone(i, seeds[i]);
    int endings = 0;
    for (int k = 0; k < 560; ++k) {
      const std::vector<int32_t> primitives = batch_primitives(b.size(), k);
      const std::vector<double> commands = batch_commands(b.size(), k);
      drive(b, how, k);
      for (size_t i = 0; i < b.size(); ++i) {
        Episode& e = *alone[i];
        switch (how) {
          case BatchDrive::kAgent: e.step(); break;
          case BatchDrive::kPrimitives: e.step_primitive(b.primitive_names()[static_cast<size_t>(primitives[i])]); break;
          case BatchDrive::kCommands: e.step_with(Command{commands[2 * i], commands[2 * i + 1]}); break;
        }
        if (b.ended().ended[i]) {
          ++endings;
          ASSERT_TRUE(e.done());
          EXPECT_EQ(summary_text(e.summary()), summary_text(b.ended().summary[i]));
          EXPECT_EQ(b.ended().seed[i], e.setup().seed);
          EXPECT_EQ(b.ended().steps[i], e.steps_taken());
          EXPECT_EQ(b.last_step().terminated[i], e.success() ? 1 : 0);
          EXPECT_EQ(b.last_step().truncated[i], e.success() ? 0 : 1);
          EXPECT_EQ(b.ended().observation.pose[3 * i], e.plant_state().x);
          start_alone(i, next_episode_seed(e.setup().seed));
          EXPECT_EQ(b.last_step().seed[i], alone[i]->setup().seed);
        } else {
          ASSERT_FALSE(e.done());
          ASSERT_EQ(e.observation().ranges, b.episode(i).observation().ranges) << "step " << k << " slot " << i;
          EXPECT_EQ(summary_text(e.summary()), summary_text(b.episode(i).summary()));
        }
        // The observation: the fresh fan from the pose now, and the goal cue of aif.gym.
        const PlanarState& s = alone[i]->plant_state();
        std::vector<double> fresh(b.ray_count());
        alone[i]->world().cast_rays(s.pose(), alone[i]->ray_angles(), config.sensing.range, fresh);
        const std::vector<double> row(b.observation().rays.begin() + static_cast<std::ptrdiff_t>(i * b.ray_count()),
                                      b.observation().rays.begin() + static_cast<std::ptrdiff_t>((i + 1) * b.ray_count()));
        EXPECT_EQ(row, fresh);
        EXPECT_EQ(b.observation().pose[3 * i + 2], s.theta);
        EXPECT_EQ(b.observation().velocities[2 * i], s.v);
        const Vec2 g = alone[i]->goal();
        EXPECT_EQ(b.observation().goal_distance[i], std::hypot(g.x - s.x, g.y - s.y));
        EXPECT_EQ(b.observation().has_object[i], alone[i]->has_object() ? 1 : 0);
        EXPECT_EQ(b.last_step().steps[i], alone[i]->steps_taken());
      }
      if (HasFailure()) return;
    }
    EXPECT_GE(endings, 3);
  }
}

// An ended episode as finished() keeps it, as text: slot, seed, counters, return, summary.
std::string finished_text(const FinishedEpisode& f) {
  return std::to_string(f.slot) + " " + std::to_string(f.seed) + " " + std::to_string(f.steps) +
         " " + std::to_string(f.routine_steps) + " " + std::to_string(f.episode_return) + " " +
         summary_text(f.summary);
}

// advance(k) against k calls of step(): every buffer the same bytes after each call, in the
// three autoreset modes and on 1 and 2 threads, with calls long enough for a slot to end twice
// within one; finished() holds what the steps' ended() showed, by slot and in order.
TEST_F(EpisodeBatchTest, AdvanceEqualsThatManySteps) {
  const std::vector<uint64_t> seeds = batch_seeds(5, 30);
  const int calls[] = {1, 7, 50, 2, 600, 41};  // 701 steps; the cap is 260
  for (const AutoReset mode : {AutoReset::kSameStep, AutoReset::kNextStep, AutoReset::kDisabled}) {
    for (const int threads : {1, 2}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(mode)) + " threads " + std::to_string(threads));
      BatchOptions o;
      o.auto_reset = mode;
      o.threads = threads;
      const std::unique_ptr<EpisodeBatch> stepped = make_batch(seeds, o), advanced = make_batch(seeds, o);
      std::vector<std::vector<std::string>> by_step(seeds.size()), by_advance(seeds.size());
      int taken = 0, most_in_one_call = 0;
      for (const int k : calls) {
        for (int s = 0; s < k; ++s) {
          stepped->step();
          // step() fills finished() too: exactly the slots ended() marks, in slot order.
          size_t f = 0;
          for (size_t i = 0; i < stepped->size(); ++i) {
            if (!stepped->ended().ended[i]) continue;
            ASSERT_LT(f, stepped->finished().size());
            const FinishedEpisode& e = stepped->finished()[f++];
            EXPECT_EQ(e.slot, i);
            EXPECT_EQ(e.seed, stepped->ended().seed[i]);
            EXPECT_EQ(e.steps, stepped->ended().steps[i]);
            EXPECT_EQ(summary_text(e.summary), summary_text(stepped->ended().summary[i]));
            by_step[i].push_back(finished_text(e));
          }
          EXPECT_EQ(f, stepped->finished().size());
        }
        advanced->advance(k);
        taken += k;
        std::vector<int> per_slot(seeds.size(), 0);
        size_t last_slot = 0;
        for (const FinishedEpisode& e : advanced->finished()) {
          EXPECT_GE(e.slot, last_slot);  // by slot
          last_slot = e.slot;
          by_advance[e.slot].push_back(finished_text(e));
          most_in_one_call = std::max(most_in_one_call, ++per_slot[e.slot]);
        }
        expect_same_batch(*stepped, *advanced, taken);
        EXPECT_EQ(by_advance, by_step) << "after step " << taken;
        if (HasFailure()) return;
      }
      if (mode != AutoReset::kDisabled) EXPECT_GE(most_in_one_call, 2);
    }
  }
  const std::unique_ptr<EpisodeBatch> b = make_batch(seeds);
  EXPECT_THROW(b->advance(0), InputError);
  EXPECT_EQ(b->last_step().steps[0], 0);
}

// One slot that ends, in the three modes: what the ending step and the one after show.
TEST(EpisodeBatch, AutoResetModes) {
  const Config config = batch_test_config(40);  // seed 5 reaches the cap at step 40
  const std::vector<uint64_t> seeds{5};
  auto make = [&](AutoReset mode) {
    BatchOptions o;
    o.auto_reset = mode;
    auto b = std::make_unique<EpisodeBatch>(config, std::vector<Scene>{default_scene()}, seeds, o);
    for (int k = 0; k < 39; ++k) b->step();
    EXPECT_EQ(b->last_step().steps[0], 39);
    EXPECT_FALSE(b->ended().ended[0]);
    b->step();  // the 40th: the cap
    EXPECT_TRUE(b->ended().ended[0]);
    EXPECT_EQ(b->ended().steps[0], 40);
    EXPECT_EQ(b->ended().summary[0].reason(), "step_cap");
    EXPECT_EQ(b->last_step().truncated[0], 1);
    EXPECT_EQ(b->last_step().terminated[0], 0);
    return b;
  };
  auto same = make(AutoReset::kSameStep);
  auto next = make(AutoReset::kNextStep);
  auto off = make(AutoReset::kDisabled);

  // Same step: the new episode at once; the ended one's last observation kept aside, equal
  // to what the other modes show as the observation of that step.
  const uint64_t second = next_episode_seed(5);
  EXPECT_EQ(same->last_step().seed[0], second);
  EXPECT_EQ(same->last_step().steps[0], 0);
  EXPECT_EQ(same->ended().observation.rays, next->observation().rays);
  EXPECT_EQ(same->ended().observation.pose, next->observation().pose);
  EXPECT_EQ(same->ended().episode_return[0], next->last_step().episode_return[0]);
  EXPECT_EQ(same->last_step().reward[0], next->last_step().reward[0]);
  EXPECT_EQ(same->ended().phase[0], next->last_step().phase[0]);
  EXPECT_EQ(same->last_step().phase[0], static_cast<int8_t>(Phase::kSeek));
  EXPECT_EQ(next->last_step().seed[0], 5u);

  // Next step: that step only resets (reward 0, flags down) and shows the same new episode.
  next->step();
  EXPECT_FALSE(next->ended().ended[0]);
  EXPECT_EQ(next->last_step().seed[0], second);
  EXPECT_EQ(next->last_step().steps[0], 0);
  EXPECT_EQ(next->last_step().reward[0], 0.0);
  EXPECT_EQ(next->last_step().truncated[0], 0);
  EXPECT_EQ(next->observation().rays, same->observation().rays);
  same->step();
  next->step();
  EXPECT_EQ(next->observation().pose, same->observation().pose);

  // Disabled: the slot stays ended until reset(), which restarts only the masked slots.
  const std::vector<double> pose = off->observation().pose;
  for (int k = 0; k < 3; ++k) off->step();
  EXPECT_EQ(off->observation().pose, pose);
  EXPECT_EQ(off->last_step().steps[0], 40);
  EXPECT_EQ(off->last_step().reward[0], 0.0);
  EXPECT_EQ(off->last_step().truncated[0], 1);
  EXPECT_FALSE(off->ended().ended[0]);  // it ended once, not again
  const std::vector<uint64_t> fresh{99};
  off->reset(fresh, std::vector<uint8_t>{0});
  EXPECT_EQ(off->last_step().seed[0], 5u);
  off->reset(fresh, std::vector<uint8_t>{1});
  EXPECT_EQ(off->last_step().seed[0], 99u);
  EXPECT_EQ(off->last_step().steps[0], 0);
  EXPECT_EQ(off->last_step().truncated[0], 0);
}

// The sensed rays: the ranges the step itself sensed (Episode::observation), a fresh fan only
// at a reset.
TEST_F(EpisodeBatchTest, SensedRaysAreTheStepsOwnRanges) {
  BatchOptions o;
  o.rays = BatchRays::kSensed;
  const std::vector<uint64_t> seeds{1, 2};
  const std::unique_ptr<EpisodeBatch> sensed = make_batch(seeds, o), current = make_batch(seeds);
  EpisodeBatch& b = *sensed;
  EXPECT_EQ(b.observation().rays, current->observation().rays);  // at the reset: both fresh
  for (int k = 0; k < 5; ++k) {
    b.step();
    for (size_t i = 0; i < b.size(); ++i) {
      const std::vector<double>& sensed = b.episode(i).observation().ranges;
      EXPECT_TRUE(std::equal(sensed.begin(), sensed.end(),
                             b.observation().rays.begin() + static_cast<std::ptrdiff_t>(i * b.ray_count())));
    }
  }
}

TEST_F(EpisodeBatchTest, OneSceneOrOnePerSlot) {
  Scene wide = default_scene();
  wide.width = 7.0;
  const std::vector<uint64_t> seeds{1, 1};
  EpisodeBatch b(config, {default_scene(), wide}, seeds);
  EXPECT_EQ(b.episode(0).scene().width, 6.0);
  EXPECT_EQ(b.episode(1).scene().width, 7.0);
  EXPECT_THROW(EpisodeBatch(config, {default_scene(), wide}, std::vector<uint64_t>{1, 2, 3}), InputError);
}

TEST_F(EpisodeBatchTest, BadInputChangesNothing) {
  const std::vector<uint64_t> seeds{1, 2};
  EXPECT_THROW(EpisodeBatch(config, {default_scene()}, std::vector<uint64_t>{}), InputError);
  BatchOptions zero;
  zero.threads = 0;
  EXPECT_THROW(EpisodeBatch(config, {default_scene()}, seeds, zero), InputError);
  const std::unique_ptr<EpisodeBatch> batch = make_batch(seeds);
  EpisodeBatch& b = *batch;
  b.step();
  const std::vector<double> pose = b.observation().pose;
  EXPECT_THROW(b.step_primitives(std::vector<int32_t>{0, 9}), InputError);
  EXPECT_THROW(b.step_primitives(std::vector<int32_t>{-1, 0}), InputError);
  EXPECT_THROW(b.step_primitives(std::vector<int32_t>{0}), InputError);
  EXPECT_THROW(b.step_commands(std::vector<double>{0.1, 0.0, NAN, 0.0}), InputError);
  EXPECT_THROW(b.step_commands(std::vector<double>{0.1, 0.0}), InputError);
  EXPECT_THROW(b.reset(std::vector<uint64_t>{1}), InputError);
  EXPECT_EQ(b.observation().pose, pose);
  EXPECT_EQ(b.last_step().steps[0], 1);
  EXPECT_EQ(b.last_step().steps[1], 1);
}

TEST(EpisodeBatch, NextSeedIsFixedAnd53Bits) {
  // A batch's later episodes, and the Python environment's, rely on these never changing.
  EXPECT_EQ(next_episode_seed(5), 7738239348756336ull);
  EXPECT_EQ(next_episode_seed(0), 8746015278458442ull);
  EXPECT_NE(next_episode_seed(5), next_episode_seed(6));
  for (uint64_t s : {0ull, 1ull, ~0ull}) EXPECT_LT(next_episode_seed(s), 1ull << 53);
}

}  // namespace
}  // namespace aif
