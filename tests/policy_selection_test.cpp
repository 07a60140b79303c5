// planner.selection and planner.precision in whole episodes: argmin with a precision only adds
// the posterior to the record; softmax draws from it on a stream of its own, the same per seed
// in an Episode and in a batch at any thread count; the fresh decisions follow q; bad values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "aif/batch/episode_batch.hpp"
#include "aif/config_io.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/scene.hpp"
#include "episode/episode_state.hpp"

namespace aif {
namespace {

Config with_selection(Selection s, std::optional<double> precision, int max_steps = 400) {
  Config c;
  c.task.max_steps = max_steps;
  c.planner.selection = s;
  c.planner.precision = precision;
  return c;
}

std::vector<StepRecord> run_records(const Config& c, uint64_t seed) {
  Episode e(c, default_scene(), seed);
  e.calibrate();
  std::vector<StepRecord> out;
  while (!e.done()) out.push_back(e.step());
  return out;
}

TEST(PolicySelection, ArgminWithAPrecisionOnlyAddsThePosterior) {
  const auto plain = run_records(with_selection(Selection::kArgmin, std::nullopt), 2);
  const auto with_q = run_records(with_selection(Selection::kArgmin, 3.0), 2);
  ASSERT_EQ(plain.size(), with_q.size());
  int planned = 0;
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].state.x, with_q[i].state.x) << "step " << i;
    EXPECT_EQ(plain[i].policy, with_q[i].policy) << "step " << i;
    EXPECT_TRUE(std::isnan(plain[i].policy_entropy));
    if (!with_q[i].planned) {
      EXPECT_TRUE(std::isnan(with_q[i].policy_logq)) << "a routine's step has no posterior";
      continue;
    }
    ++planned;
    EXPECT_GE(with_q[i].policy_entropy, 0.0);
    EXPECT_LE(with_q[i].policy_entropy, std::log(9.0) + 1e-12);
    EXPECT_LE(with_q[i].policy_logq, 0.0);
  }
  EXPECT_GT(planned, 40);
}

TEST(PolicySelection, TheEvaluationCarriesANormalisedPosterior) {
  Episode e(with_selection(Selection::kSoftmax, 2.0), default_scene(), 4);
  e.calibrate();
  for (int i = 0; i < 60 && !e.done(); ++i) {
    const StepRecord& r = e.step();
    if (!r.planned) continue;
    const Evaluation& ev = e.planner().last_evaluation();
    ASSERT_EQ(ev.q.size(), ev.candidates);
    EXPECT_NEAR(std::accumulate(ev.q.begin(), ev.q.end(), 0.0), 1.0, 1e-12);
    const auto k = static_cast<size_t>(r.primitive);
    EXPECT_EQ(r.policy_logq, ev.log_q[k]);
    EXPECT_NEAR(std::exp(ev.log_q[k]), ev.q[k], 1e-15);
    EXPECT_EQ(r.policy_entropy, ev.entropy);
  }
}

TEST(PolicySelection, SoftmaxIsTheSamePerSeedAndLeavesTheWorldsDrawsAlone) {
  const Config soft = with_selection(Selection::kSoftmax, 1.0);
  const auto a = run_records(soft, 7), b = run_records(soft, 7);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].state.x, b[i].state.x) << "step " << i;
    EXPECT_EQ(a[i].policy, b[i].policy) << "step " << i;
  }
  // The start (jittered home, object, heading) is drawn from the world's stream: unchanged.
  const auto argmin = run_records(with_selection(Selection::kArgmin, std::nullopt), 7);
  EXPECT_EQ(a.front().state.x, argmin.front().state.x);
  EXPECT_EQ(a.front().state.theta, argmin.front().state.theta);
  // ... and the choices differ somewhere (at beta = 1 the posterior is far from one-hot).
  size_t differ = 0;
  for (size_t i = 0; i < std::min(a.size(), argmin.size()); ++i) differ += a[i].policy != argmin[i].policy;
  EXPECT_GT(differ, 0u);
}

TEST(PolicySelection, TheFreshDecisionsAreDrawsFromQ) {
  // For a draw c ~ q, E[ln q(c)] = -H(q): the mean of d = ln q(c) + H over the fresh decisions
  // (commitment "new") is 0 within its standard error. The argmin instead takes the largest q,
  // whose ln q exceeds -H: d > 0 on every step where q is not uniform.
  std::vector<double> d;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    for (const StepRecord& r : run_records(with_selection(Selection::kSoftmax, 1.5, 500), seed))
      if (r.planned && r.commitment == CommitmentReason::kNew) d.push_back(r.policy_logq + r.policy_entropy);
  }
  ASSERT_GT(d.size(), 300u);
  const double n = static_cast<double>(d.size());
  const double mean = std::accumulate(d.begin(), d.end(), 0.0) / n;
  double ss = 0.0;
  for (double x : d) ss += (x - mean) * (x - mean);
  const double se = std::sqrt(ss / (n - 1.0) / n);
  EXPECT_LT(std::abs(mean), 5.0 * se) << "mean " << mean << " se " << se << " n " << n;
  EXPECT_GT(se, 0.0);
}

TEST(PolicySelection, ABatchAtAnyThreadCountMatchesEpisodesAlone) {
  const Config soft = with_selection(Selection::kSoftmax, 1.0, 300);
  const std::vector<uint64_t> seeds{0, 1, 2, 3};
  std::vector<std::vector<double>> poses;
  for (int threads : {1, 2}) {
    BatchOptions o;
    o.threads = threads;
    EpisodeBatch batch(soft, {default_scene()}, seeds, o);
    for (int i = 0; i < 120; ++i) batch.step();
    poses.push_back(batch.observation().pose);
  }
  EXPECT_EQ(poses[0], poses[1]);
  for (size_t i = 0; i < seeds.size(); ++i) {
    Episode e(soft, default_scene(), seeds[i]);
    e.calibrate();
    for (int k = 0; k < 120 && !e.done(); ++k) e.step();
    EXPECT_EQ(poses[0][3 * i], e.state().plant.x) << "slot " << i;
    EXPECT_EQ(poses[0][3 * i + 2], e.state().plant.theta) << "slot " << i;
  }
}

std::string config_error(const std::vector<std::string>& sets) {
  Config c;
  try {
    for (const std::string& s : sets) apply_config_override(s, c);
    validate_config(c, "config", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PolicySelection, BadPrecisionsAndSoftmaxWithoutOneAreRefused) {
  for (const char* bad : {"0", "-1", ".nan", ".inf", "-.inf", "x"}) {
    const std::string why = config_error({std::string("planner.precision=") + bad});
    EXPECT_NE(why.find("--set planner.precision: expected null or a"), std::string::npos) << bad << ": " << why;
  }
  EXPECT_EQ(config_error({"planner.precision=null"}), "");
  EXPECT_EQ(config_error({"planner.precision=0.5"}), "");
  EXPECT_EQ(config_error({"planner.selection=softmax"}),
            "--set planner.selection: softmax selection needs planner.precision (beta > 0, in 1/J units), got none");
  EXPECT_EQ(config_error({"planner.selection=softmax", "planner.precision=2"}), "");
  EXPECT_NE(config_error({"planner.selection=argmax"}).find("one of argmin|softmax"), std::string::npos);
  // The defaults print as the paper's rule with no precision, and read back.
  const std::string yaml = config_to_yaml(Config{});
  EXPECT_NE(yaml.find("  selection: argmin"), std::string::npos);
  EXPECT_NE(yaml.find("  precision: null"), std::string::npos);
  Config c;
  apply_config_override("planner.precision=0.25", c);
  EXPECT_EQ(std::get<std::optional<double>>(config_value(c, "planner.precision")), 0.25);
  EXPECT_EQ(config_value_yaml(c, "planner.precision"), "0.25");
  // A Config built in code that skips validation is refused by the episode's planner.
  Config unchecked;
  unchecked.planner.selection = Selection::kSoftmax;
  EXPECT_THROW(Episode(unchecked, default_scene(), 0), InputError);
}

}  // namespace
}  // namespace aif
