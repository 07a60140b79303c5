// Voices by name: the built-in registry, the planner built from config.planner.voices (order
// respected), and one-line refusals of an unknown or repeated name wherever a planner is made.
#include "aif/voice_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/belief.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/planner.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

using aif::testing::error_of;

const std::vector<std::string> kPaper = {"goal", "safety", "epistemic", "efficiency", "memory"};

std::vector<std::string> names_of(const Planner& p) {
  std::vector<std::string> out;
  for (const auto& v : p.voices()) out.push_back(v->name());
  return out;
}

TEST(VoiceRegistry, HasThePapersFiveFirstAndTheDefaultListsThem) {
  const auto& names = builtin_voices().names();
  ASSERT_GE(names.size(), kPaper.size());
  EXPECT_TRUE(std::equal(kPaper.begin(), kPaper.end(), names.begin()));
  EXPECT_EQ(Config{}.planner.voices, kPaper);
  for (const char* n : {"goal", "safety", "epistemic", "efficiency", "memory", "clearance"})
    EXPECT_TRUE(builtin_voices().contains(n)) << n;
  EXPECT_FALSE(builtin_voices().contains("foo"));
}

TEST(VoiceRegistry, MakesEachVoiceFromItsConfigBlock) {
  Config cfg;
  cfg.voices.memory.weight = 0.125;
  cfg.voices.epistemic.enabled = false;
  for (const std::string& n : builtin_voices().names()) {
    const std::unique_ptr<Voice> v = builtin_voices().make(n, cfg);
    ASSERT_TRUE(v) << n;
    EXPECT_EQ(v->name(), n);
  }
  EXPECT_EQ(builtin_voices().make("memory", cfg)->weight(), 0.125);
  EXPECT_FALSE(builtin_voices().make("epistemic", cfg)->enabled());
  EXPECT_EQ(builtin_voices().make("goal", cfg)->weight(), cfg.voices.goal.weight);
  // Only safety vetoes, above commitment.unsafe_safety.
  cfg.commitment.unsafe_safety = 1.0;
  EXPECT_TRUE(builtin_voices().make("safety", cfg)->vetoes(1.5));
  EXPECT_FALSE(builtin_voices().make("safety", cfg)->vetoes(0.5));
  EXPECT_FALSE(builtin_voices().make("goal", cfg)->vetoes(1e9));
}

TEST(VoiceRegistry, UnknownOrRepeatedNamesAreRefusedInOneLine) {
  std::string known;
  for (const std::string& n : builtin_voices().names()) (known += known.empty() ? "" : ", ") += n;
  EXPECT_EQ(builtin_voices().problem(kPaper), "");
  EXPECT_EQ(builtin_voices().problem({"goal", "foo"}),
            "unknown voice \"foo\" (known: " + known + ")");
  EXPECT_EQ(builtin_voices().problem({"memory", "goal", "memory"}),
            "voice \"memory\" listed twice");
  EXPECT_EQ(builtin_voices().problem({}), "expected at least one voice");
  EXPECT_EQ(error_of([] { (void)builtin_voices().make("foo", Config{}); }),
            "unknown voice \"foo\" (known: " + known + ")");
}

TEST(VoiceRegistry, ANameRegisteredTwiceIsAProgrammingError) {
  VoiceRegistry r;
  r.add("x", [](const Config&) { return std::unique_ptr<Voice>(); });
  EXPECT_THROW(r.add("x", [](const Config&) { return std::unique_ptr<Voice>(); }),
               std::logic_error);
  // A factory must make a voice of its own name.
  EXPECT_THROW((void)r.make("x", Config{}), std::logic_error);
}

TEST(Planner, IsBuiltFromTheConfigsListInItsOrder) {
  Config cfg;
  cfg.planner.voices = {"memory", "goal", "safety"};
  Planner planner(cfg, make_primitives(cfg.primitives));
  EXPECT_EQ(names_of(planner), cfg.planner.voices);
  EXPECT_EQ(planner.find_voice("epistemic"), nullptr);

  // Column m of the evaluation is the m-th listed voice: compare with the default planner.
  Planner paper(Config{}, make_primitives(cfg.primitives));
  Belief belief = make_belief(GridGeometry{72, 72, 6.0, 6.0});
  belief.mu = {1.0, 1.0, 0.0, 0.0, 0.0};
  belief.visits[static_cast<size_t>(belief.grid.cell_index(1.2, 1.0))] = 3.0;
  Observation obs;
  obs.min_range = 4.0;
  const PlanningContext ctx{belief, obs, {5.0, 1.0}};
  const Evaluation& e = planner.evaluate(ctx, cfg.model.initial);
  const Evaluation& p = paper.evaluate(ctx, cfg.model.initial);
  ASSERT_EQ(e.voices, 3u);
  for (size_t k = 0; k < e.candidates; ++k) {
    EXPECT_EQ(e.raw(k, 0), p.raw(k, 4));  // memory
    EXPECT_EQ(e.raw(k, 1), p.raw(k, 0));  // goal
    EXPECT_EQ(e.raw(k, 2), p.raw(k, 1));  // safety
    EXPECT_EQ(e.total[k], (p.weighted(k, 4) + p.weighted(k, 0)) + p.weighted(k, 1));
  }
}

TEST(Planner, TakesVoicesFromAnyRegistry) {
  // A registry of one's own: the built-ins plus a voice of a test.
  class Constant final : public ParamVoice<VoiceParams> {
   public:
    Constant() : ParamVoice("constant", VoiceParams{true, 2.0}) {}
    double score(const Rollout&, const PlanningContext&) const override { return 0.25; }
  };
  VoiceRegistry registry = builtin_voices();
  registry.add("constant", [](const Config&) { return std::make_unique<Constant>(); });
  Config cfg;
  cfg.planner.voices = {"constant", "goal"};
  Planner planner(cfg, make_primitives(cfg.primitives), registry);
  EXPECT_EQ(names_of(planner), cfg.planner.voices);
  Belief belief = make_belief(GridGeometry{72, 72, 6.0, 6.0});
  Observation obs;
  const Evaluation& e = planner.evaluate({belief, obs, {5.0, 1.0}}, cfg.model.initial);
  for (size_t k = 0; k < e.candidates; ++k) EXPECT_EQ(e.weighted(k, 0), 0.5);
  // The built-in registry does not know it.
  EXPECT_EQ(error_of([&] { Planner p(cfg, make_primitives(cfg.primitives)); }).rfind(
                "config: planner.voices: unknown voice \"constant\"", 0),
            0u);
}

TEST(Episode, RefusesAnUnknownOrRepeatedVoiceInOneLine) {
  Config cfg;
  cfg.planner.voices = {"goal", "foo"};
  const std::string unknown = error_of([&] { Episode e(cfg, default_scene(), 0); });
  EXPECT_EQ(unknown.rfind("config: planner.voices: unknown voice \"foo\" (known: goal, ", 0), 0u)
      << unknown;
  EXPECT_EQ(unknown.find('\n'), std::string::npos);
  cfg.planner.voices = {"goal", "goal"};
  EXPECT_EQ(error_of([&] { Episode e(cfg, default_scene(), 0); }),
            "config: planner.voices: voice \"goal\" listed twice");
}

TEST(Episode, RunsWithFewerVoices) {
  Config cfg;
  cfg.planner.voices = {"goal", "safety"};
  cfg.task.max_steps = 200;
  Episode e(cfg, default_scene(), 1);
  e.run();
  EXPECT_EQ(e.planner().voices().size(), 2u);
  EXPECT_GT(e.steps_taken(), 0);
}

}  // namespace
}  // namespace aif
