// The recovery study: the same bits at one and two threads, cells that are what their samples
// say (bias, RMSE, estimates within 10%, coverage, recomputed here from the samples), agents it
// cannot study refused; and `aif recovery` on the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "aif/error.hpp"
#include "aif/fit/recovery.hpp"
#include "aif/scene.hpp"
#include "cli_fixture.hpp"

namespace aif::fit {
namespace {

Config softmax_agent(double precision) {
  Config c;
  c.planner.selection = Selection::kSoftmax;
  c.planner.precision = precision;
  c.task.max_steps = 150;
  return c;
}

RecoveryOptions small_study(int jobs) {
  RecoveryOptions o;
  o.sizes = {2, 4};
  o.repeats = 3;
  o.seed = 5;
  o.jobs = jobs;
  return o;
}

TEST(Recovery, SameStudyWhateverTheThreadCount) {
  const Config c = softmax_agent(3.0);
  const Recovery one = run_recovery(c, default_scene(), small_study(1));
  const Recovery two = run_recovery(c, default_scene(), small_study(2));
  ASSERT_EQ(one.samples.size(), 6u);
  ASSERT_EQ(two.samples.size(), 6u);
  for (size_t i = 0; i < one.samples.size(); ++i) {
    EXPECT_EQ(one.samples[i].seed, two.samples[i].seed) << i;
    EXPECT_EQ(one.samples[i].decisions, two.samples[i].decisions) << i;
    EXPECT_EQ(one.samples[i].estimate, two.samples[i].estimate) << i;
    EXPECT_EQ(one.samples[i].mean_entropy, two.samples[i].mean_entropy) << i;
  }
  // Samples in place order: sizes ascending, then repeats; every sample its own seed.
  EXPECT_EQ(one.samples[0].size, 2);
  EXPECT_EQ(one.samples[3].size, 4);
  EXPECT_EQ(one.samples[4].repeat, 1);
  for (size_t i = 1; i < one.samples.size(); ++i) EXPECT_NE(one.samples[i].seed, one.samples[i - 1].seed);
}

TEST(Recovery, CellsAreWhatTheSamplesSay) {
  const Recovery r = run_recovery(softmax_agent(3.0), default_scene(), small_study(2));
  // The parameters: every voice but the goal (the reference), then the precision.
  EXPECT_EQ(r.parameters, (std::vector<std::string>{"safety", "epistemic", "efficiency", "memory", "precision"}));
  EXPECT_EQ(r.reference, "goal");
  EXPECT_EQ(r.truth.back(), 3.0);
  EXPECT_EQ(r.truth.front(), Config{}.voices.safety.weight);
  ASSERT_EQ(r.cells.size(), 2u * r.parameters.size());
  for (const RecoveryCell& c : r.cells) {
    const size_t p = static_cast<size_t>(std::find(r.parameters.begin(), r.parameters.end(), c.parameter) -
                                         r.parameters.begin());
    ASSERT_LT(p, r.parameters.size());
    int fits = 0, within = 0, profile = 0, wald = 0;
    double sum = 0.0, squares = 0.0;
    for (const RecoverySample& s : r.samples) {
      if (s.size != c.size || !s.estimated) continue;
      ++fits;
      const double e = s.estimate[p] - c.truth;
      sum += e;
      squares += e * e;
      within += std::fabs(s.estimate[p] - c.truth) <= 0.1 * c.truth;
      profile += (!s.lower_bounded[p] || s.lower[p] <= c.truth) && (!s.upper_bounded[p] || c.truth <= s.upper[p]);
      wald += s.wald_lower[p] <= c.truth && c.truth <= s.wald_upper[p];
      EXPECT_NEAR(s.wald_upper[p] - s.estimate[p], 1.959963984540054 * s.se[p], 1e-9 * (1.0 + std::fabs(s.se[p])));
    }
    EXPECT_EQ(c.fits, fits) << c.parameter << " " << c.size;
    ASSERT_GT(fits, 0) << c.parameter << " " << c.size;
    EXPECT_NEAR(c.bias, sum / fits, 1e-12 * (1.0 + std::fabs(c.bias)));
    EXPECT_NEAR(c.rmse, std::sqrt(squares / fits), 1e-12 * (1.0 + c.rmse));
    EXPECT_EQ(c.within_10_percent, within);
    EXPECT_EQ(c.profile_covers, profile);
    EXPECT_EQ(c.wald_covers, wald);
  }
  for (const RecoverySample& s : r.samples) {
    EXPECT_GT(s.decisions, 0u);
    EXPECT_GT(s.mean_entropy, 0.0);
    EXPECT_LT(s.mean_entropy, std::log(9.0));
  }
}

TEST(Recovery, AgentsWithoutAPrecisionOrAPlannerAreRefused) {
  Config argmin;
  EXPECT_THROW(run_recovery(argmin, default_scene(), small_study(1)), InputError);
  Config reactive = softmax_agent(3.0);
  reactive.controller.kind = ControllerKind::kReactive;
  EXPECT_THROW(run_recovery(reactive, default_scene(), small_study(1)), InputError);
  RecoveryOptions none = small_study(1);
  none.sizes.clear();
  EXPECT_THROW(run_recovery(softmax_agent(3.0), default_scene(), none), InputError);
}

}  // namespace
}  // namespace aif::fit

namespace aif::testing {
namespace {

class RecoveryCli : public CliFixture {
 protected:
  RecoveryCli() : CliFixture("aif_recovery_cli_") {}
};

TEST_F(RecoveryCli, WritesTheStudyAndItsFigures) {
  const fs::path out = dir_ / "study";
  const CliResult r = run("recovery --precision 3 --max-steps 150 --episodes 4,2 --repeats 2 --wald-only --jobs 2 --out " +
                          out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("precision"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "recovery.json"));
  EXPECT_EQ(j["episodes"], (std::vector<int>{2, 4}));  // sorted
  EXPECT_EQ(j["repeats"], 2);
  EXPECT_EQ(j["truth"]["precision"], 3.0);
  EXPECT_EQ(j["intervals"], "wald");
  EXPECT_EQ(j["cells"].size(), 10u);
  EXPECT_TRUE(j["cells"][0]["profile_covers"].is_null());
  EXPECT_EQ(j["samples"].size(), 4u);
  for (const char* f : {"recovery_error.svg", "recovery_error.png", "recovery_coverage.svg", "recovery_coverage.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "recovery_error.svg").find("<text"), std::string::npos);
}

TEST_F(RecoveryCli, BadInputIsOneLineAndWritesNothing) {
  const fs::path out = dir_ / "refused";
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--episodes 10", "needs a precision"},
           {"--precision 0 --episodes 10", "--precision"},
           {"--precision nan --episodes 10", "--precision"},
           {"--precision 3 --episodes 10,x", "--episodes 10,x: x: expected a number of episodes"},
           {"--precision 3 --episodes 10,10", "10 twice"},
           {"--precision 3 --episodes ,", "expected sample sizes"},
           {"--precision 3 --repeats 0", "--repeats"},
           {"--precision 3 --set controller.kind=reactive", "the planner makes no decisions"},
       }) {
    const CliResult r = run("recovery " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace aif::testing
