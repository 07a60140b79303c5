// Evaluation arithmetic: SPL (Anderson et al. 2018), confidence intervals, the JSON line of an
// episode, the summary's independence from the order episodes finished in, and its blocks and
// tables per room family.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "aif/error.hpp"
#include "aif/eval/metrics.hpp"
#include "aif/eval/summary.hpp"

namespace aif::eval {
namespace {

TEST(EvalMetrics, SplIsSuccessTimesOracleOverTheLongerOfPathAndOracle) {
  EXPECT_DOUBLE_EQ(spl(true, 8.0, 10.0), 0.8);
  EXPECT_DOUBLE_EQ(spl(true, 8.0, 8.0), 1.0);
  EXPECT_DOUBLE_EQ(spl(true, 8.0, 6.0), 1.0);  // shorter than the oracle (goal radii): capped
  EXPECT_DOUBLE_EQ(spl(false, 8.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(spl(false, 8.0, 4.0), 0.0);
  EXPECT_DOUBLE_EQ(spl(true, 0.0, 3.0), 1.0);  // home on the object
}

TEST(EvalMetrics, SoftSplCreditsTheTaskDone) {
  // 8 m oracle, 3 m of it left, 10 m walked: (1 - 3/8) x 8 / 10 = 0.5.
  EXPECT_DOUBLE_EQ(soft_spl(false, 8.0, 3.0, 10.0), 0.5);
  // Nothing done (more left than the oracle: wandered off) is 0, not negative.
  EXPECT_DOUBLE_EQ(soft_spl(false, 8.0, 9.0, 10.0), 0.0);
  // A success is SPL.
  EXPECT_DOUBLE_EQ(soft_spl(true, 8.0, 0.0, 10.0), 0.8);
  EXPECT_DOUBLE_EQ(soft_spl(false, 0.0, 0.0, 10.0), 0.0);
}

TEST(EvalMetrics, EpisodeMetricsFromASummary) {
  EpisodeSummary s;
  s.success = true;
  s.end = EndReason::kSuccess;
  s.steps = 400;
  s.path_length_m = 12.5;
  s.blocked_steps = 3;
  s.escapes = 1;
  s.grasp_attempts = 2;
  s.seed = 9;
  s.plant = {0.86, 1.1, 0.82, 1.45, 0.16};
  s.model_final = {0.86, 1.1, 0.82, 1.45, 0.19};
  s.map.precision = 0.9;
  s.map.recall = 0.7;
  const EpisodeMetrics m = episode_metrics(s, 10.0);
  EXPECT_DOUBLE_EQ(m.spl, 0.8);
  EXPECT_NEAR(m.model_error, 0.03, 1e-12);
  EXPECT_EQ(m.seed, 9u);
  EXPECT_EQ(m.blocked_steps, 3);
  // No oracle path (a jittered start boxed in): SPL is undefined, not 0, even for a success,
  // and its JSON line says null.
  const EpisodeMetrics none = episode_metrics(s, -1.0);
  EXPECT_TRUE(std::isnan(none.spl));
  EXPECT_TRUE(metrics_to_json(none)["spl"].is_null());
  const EpisodeMetrics back = metrics_from_json(nlohmann::json(metrics_to_json(none)), "x:1");
  EXPECT_TRUE(std::isnan(back.spl));
}

TEST(EvalStats, EpisodesWithoutAnOraclePathAreLeftOutOfTheOracleAndSplMeans) {
  std::vector<EpisodeMetrics> eps(3);
  for (int i = 0; i < 3; ++i) {
    eps[i].index = i;
    eps[i].success = true;
    eps[i].reason = "success";
    eps[i].path_length_m = 10.0;
  }
  eps[0].oracle_length_m = 8.0, eps[0].spl = 0.8;
  eps[1].oracle_length_m = 6.0, eps[1].spl = 0.6;
  eps[2].oracle_length_m = -1.0, eps[2].spl = std::nan("");
  const auto s = summarize(eps, {{"label", "x"}}, 3, 1.0);
  EXPECT_EQ(s["oracle_unreachable"], 1);
  EXPECT_DOUBLE_EQ(s["metrics"]["oracle_length_m"]["mean"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(s["metrics"]["spl"]["mean"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(s["metrics"]["path_length_m"]["mean"].get<double>(), 10.0);  // all three
  EXPECT_DOUBLE_EQ(s["success_rate"]["value"].get<double>(), 1.0);
  const std::string table = markdown_table({s});
  EXPECT_NE(table.find("| 0.700 ± "), std::string::npos) << table;
  EXPECT_NE(table.find("| 7.0 |"), std::string::npos) << table;
  // None defined: the means are null and the table says n/a.
  const auto none = summarize({eps[2]}, {{"label", "y"}}, 1, 1.0);
  EXPECT_TRUE(none["metrics"]["spl"]["mean"].is_null());
  EXPECT_NE(markdown_table({none}).find("| n/a |"), std::string::npos) << markdown_table({none});
}

TEST(EvalMetrics, JsonLineRoundTripsAndEndsWithWallTime) {
  EpisodeMetrics m;
  m.index = 17;
  m.scene = "random";
  m.scene_seed = (1ull << 53) - 1;
  m.seed = 12345;
  m.clutter = 0.1234;
  m.success = true;
  m.reason = "success";
  m.steps = 321;
  m.pickup_step = 100;
  m.home_step = 321;
  m.path_length_m = 0.1 + 0.2;
  m.oracle_length_m = 7.25;
  m.spl = 0.5;
  m.model_error = 1e-5;
  m.wall_time_s = 0.02;
  const auto j = metrics_to_json(m);
  EXPECT_EQ(j.back(), 0.02);
  const std::string line = j.dump();
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const EpisodeMetrics back = metrics_from_json(nlohmann::json::parse(line), "x");
  EXPECT_EQ(metrics_to_json(back).dump(), line);
  EXPECT_FALSE(j.contains("object_entropy_bits")) << "the object's place given: no series, no key";
  nlohmann::json bad = nlohmann::json::parse(line);
  bad.erase("spl");
  EXPECT_THROW(metrics_from_json(bad, "x:3"), InputError);
  bad = nlohmann::json::parse(line);
  bad["steps"] = "many";
  EXPECT_THROW(metrics_from_json(bad, "x:3"), InputError);
}

TEST(EvalStats, MeanCiAndWilson) {
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  const Estimate e = mean_ci(v);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.sd, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(e.hi - e.mean, 3.182 * std::sqrt(5.0 / 3.0) / 2.0, 1e-9);
  EXPECT_NEAR(t_quantile_975(1000), 1.962, 1e-3);
  EXPECT_NEAR(t_quantile_975(40), 2.021, 1e-3);
  const Estimate one = mean_ci(std::vector<double>{7.0});
  EXPECT_EQ(one.lo, 7.0);
  EXPECT_EQ(one.hi, 7.0);
  // Wilson: 90 of 100 -> [0.8256, 0.9448]; all successes keep a lower bound below 1.
  const Proportion p = wilson(90, 100);
  EXPECT_NEAR(p.lo, 0.8256, 1e-4);
  EXPECT_NEAR(p.hi, 0.9448, 1e-4);
  const Proportion all = wilson(100, 100);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.9630, 1e-4);
}

TEST(EvalStats, SummaryDependsOnTheEpisodesNotTheirOrder) {
  std::vector<EpisodeMetrics> eps;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    EpisodeMetrics m;
    m.index = i;
    m.success = u(gen) < 0.8;
    m.reason = m.success ? "success" : "step_cap";
    m.spl = m.success ? u(gen) : 0.0;
    m.path_length_m = 10.0 * u(gen);
    m.wall_time_s = u(gen);
    eps.push_back(m);
  }
  const auto a = summarize(eps, {{"label", "x"}}, 50, 1.0);
  auto shuffled = eps;
  std::shuffle(shuffled.begin(), shuffled.end(), gen);
  for (auto& m : shuffled) m.wall_time_s = 0.5;  // wall time only changes "timing"
  std::sort(shuffled.begin(), shuffled.end(),
            [](const EpisodeMetrics& x, const EpisodeMetrics& y) { return x.index < y.index; });
  auto b = summarize(shuffled, {{"label", "x"}}, 50, 9.0);
  auto a2 = a;
  a2.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a2.dump(), b.dump());
  EXPECT_EQ(a.back().dump(), a["timing"].dump());  // timing is the last key
  EXPECT_TRUE(a["complete"].get<bool>());
  const std::string table = markdown_table({a});
  EXPECT_NE(table.find("| x |"), std::string::npos);
}

// Episodes of `family` with `k` successes out of `n` (SPL 0.5 each success), from index `first`.
std::vector<EpisodeMetrics> family_episodes(const std::string& family, int n, int k, int first) {
  std::vector<EpisodeMetrics> out;
  for (int i = 0; i < n; ++i) {
    EpisodeMetrics m;
    m.index = first + i;
    m.family = family;
    m.success = i < k;
    m.reason = m.success ? "success" : "step_cap";
    m.spl = m.success ? 0.5 : 0.0;
    m.oracle_length_m = 8.0;
    out.push_back(m);
  }
  return out;
}

TEST(EvalStats, SummaryHasABlockPerFamilyInTheOrderFirstSeen) {
  auto a = family_episodes("divider", 4, 1, 0), b = family_episodes("corridor", 2, 2, 10);
  std::vector<EpisodeMetrics> all = {a[0], a[1], b[0], a[2], b[1], a[3]};
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.index < y.index; });
  const auto s = summarize(all, {{"label", "x"}}, 6, 1.0);
  ASSERT_EQ(s["families"].size(), 2u);
  EXPECT_EQ(s["families"].begin().key(), "divider");
  for (const auto& [name, mine] : {std::pair{"divider", a}, std::pair{"corridor", b}}) {
    const auto alone = summarize(mine, {}, static_cast<int>(mine.size()), 0.0);
    const auto& block = s["families"][name];
    EXPECT_EQ(block["episodes"], mine.size());
    for (const char* key : {"success_rate", "oracle_unreachable", "metrics", "reasons"})
      EXPECT_EQ(block[key], alone[key]) << name << " " << key;
  }
  EXPECT_EQ(s["families"]["divider"]["success_rate"]["successes"], 1);
  EXPECT_EQ(s["families"]["corridor"]["success_rate"]["value"], 1.0);
  // The family is in the episode's line; a line from before families reads as none.
  nlohmann::ordered_json line = metrics_to_json(a[0]);
  EXPECT_EQ(std::next(line.begin()).key(), "family");
  EXPECT_EQ(metrics_from_json(line, "x").family, "divider");
  line.erase("family");
  EXPECT_EQ(metrics_from_json(line, "x").family, "");
  line["family"] = 3;
  EXPECT_THROW(metrics_from_json(line, "x"), InputError);
}

TEST(EvalStats, FamilyTableHasARowPerRunLabelAndAColumnPerFamily) {
  auto with = [](const std::string& label, std::vector<EpisodeMetrics> eps) {
    std::sort(eps.begin(), eps.end(), [](const auto& x, const auto& y) { return x.index < y.index; });
    return summarize(eps, {{"label", label}}, static_cast<int>(eps.size()), 0.0);
  };
  auto suite = family_episodes("furnished", 4, 4, 0);
  for (const auto& m : family_episodes("divider", 4, 1, 4)) suite.push_back(m);
  const std::vector<nlohmann::ordered_json> runs = {
      with("aif", suite), with("reactive", family_episodes("furnished", 5, 4, 0)),
      with("aif", family_episodes("house", 2, 0, 0))};  // another aif run: its cell joins aif's row
  EXPECT_TRUE(has_several_families(runs));
  EXPECT_FALSE(has_several_families({runs[1], runs[2]}));
  EXPECT_EQ(family_table(runs),
            "| run | furnished | divider | house |\n"
            "|---|--:|--:|--:|\n"
            "| aif | 100.0% / 0.50 | 25.0% / 0.12 | 0.0% / 0.00 |\n"
            "| reactive | 80.0% / 0.40 | | |\n");
  const std::string blocks = family_blocks(runs);
  EXPECT_NE(blocks.find("| furnished | aif | 4 | 100.0% [51.0, 100.0] | 0.500 |"), std::string::npos) << blocks;
  EXPECT_NE(blocks.find("| furnished | reactive | 5 | 80.0% "), std::string::npos) << blocks;
  EXPECT_LT(blocks.find("| furnished | reactive"), blocks.find("| divider | aif"));  // by family
  EXPECT_NE(blocks.find("| house | aif | 2 | 0.0% "), std::string::npos) << blocks;
}

}  // namespace
}  // namespace aif::eval

namespace aif::eval {
namespace {

// The object search's entropy series: rounded to 0.001 bit when the metrics are made (so the
// line read back is the episode as it ran), written as object_entropy_bits just before
// wall_time_s, read back as written; anything but a list of numbers is refused.
TEST(EvalMetrics, ObjectEntropySeriesIsRoundedAndRoundTrips) {
  EpisodeSummary s;
  s.steps = 25;
  s.object_entropy = {12.339850002884626, 9.87654321, 0.00049, 1.0};
  const EpisodeMetrics m = episode_metrics(s, 5.0);
  EXPECT_EQ(m.object_entropy, (std::vector<double>{12.34, 9.877, 0.0, 1.0}));
  const auto j = metrics_to_json(m);
  ASSERT_TRUE(j.contains("object_entropy_bits"));
  auto it = j.end();
  --it;
  EXPECT_EQ(it.key(), "wall_time_s");
  --it;
  EXPECT_EQ(it.key(), "object_entropy_bits");
  const std::string line = j.dump();
  EXPECT_NE(line.find("\"object_entropy_bits\":[12.34,9.877,0.0,1.0]"), std::string::npos) << line;
  const EpisodeMetrics back = metrics_from_json(nlohmann::json::parse(line), "x");
  EXPECT_EQ(back.object_entropy, m.object_entropy);
  EXPECT_EQ(metrics_to_json(back).dump(), line);
  for (const char* bad_value : {"3", "[1, \"a\"]", "{}"}) {
    nlohmann::json bad = nlohmann::json::parse(line);
    bad["object_entropy_bits"] = nlohmann::json::parse(bad_value);
    EXPECT_THROW(metrics_from_json(bad, "x:3"), InputError) << bad_value;
  }
}

}  // namespace
}  // namespace aif::eval
