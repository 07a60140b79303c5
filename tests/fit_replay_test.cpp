// The replay of a run folder's logged choices under the planner as an observer: the scores it
// gives are the ones the observer gave live, the choices are the logged ones, routines' steps
// are left out, and a log that the replay does not reproduce is refused at its step.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "aif/config.hpp"
#include "aif/error.hpp"
#include "aif/fit/decision_sources.hpp"
#include "aif/primitives.hpp"
#include "aif/recorded_episode.hpp"
#include "fit/choices.hpp"
#include "fit/replay.hpp"
#include "cli_fixture.hpp"

namespace aif::fit {
namespace {

namespace fs = std::filesystem;
using aif::testing::slurp;
using aif::testing::write_text;

// A controller of its own through the primitives: a fixed, varied sequence of names.
std::string scripted_primitive(int step, const std::vector<Primitive>& primitives) {
  static const int order[] = {0, 0, 2, 0, 4, 1, 3, 0, 6, 0, 5, 7, 0, 8, 1};
  return primitives[static_cast<size_t>(order[step % 15])].name;
}

struct LiveChoice {
  std::vector<double> scores;  // the observer's raw scores, candidates x voices
  int chosen = -1;
};

class FitReplay : public aif::testing::ScratchFixture {
 protected:
  FitReplay() : ScratchFixture("aif_fit_replay_") {}
  Config config_;
  std::vector<std::string> voices_{"goal", "safety", "epistemic", "efficiency", "memory"};

  // Runs `steps` steps of the scripted controller with the observer on, records what the
  // observer scored live, and writes the run folder.
  fs::path scripted_run(const std::string& name, int steps, std::vector<LiveChoice>* live, int* routine_steps) {
    RecordedEpisode run(config_, "config", default_scene(), "scene", 7, {});
    run.episode().set_observer(true);
    run.episode().calibrate();
    *routine_steps = 0;
    for (int k = 0; k < steps && !run.episode().done(); ++k) {
      const StepRecord& r = run.step_primitive(scripted_primitive(k, run.episode().planner().primitives()));
      if (r.routine) {
        ++*routine_steps;
        continue;
      }
      EXPECT_TRUE(r.observed);
      const Evaluation& e = run.episode().planner().last_evaluation();
      LiveChoice c;
      for (size_t i = 0; i < e.candidates; ++i)
        for (size_t m = 0; m < e.voices; ++m) c.scores.push_back(e.raw(i, m));
      c.chosen = r.primitive;
      live->push_back(c);
    }
    const fs::path out = dir_ / name;
    run.write(out.string());
    return out;
  }
};

TEST_F(FitReplay, TheReplayScoresWhatTheObserverScoredLive) {
  std::vector<LiveChoice> live;
  int routine_steps = 0;
  const fs::path run = scripted_run("run", 150, &live, &routine_steps);
  ASSERT_TRUE(replayable(run));
  const FolderDecisions d = replay_run_folder(run, config_, voices_, 3);
  EXPECT_EQ(d.source, "replay");
  EXPECT_EQ(d.controller, "primitives");
  EXPECT_EQ(d.steps, static_cast<long long>(live.size()) + routine_steps);
  EXPECT_EQ(d.routine_steps, routine_steps);
  ASSERT_EQ(d.decisions.size(), live.size());
  EXPECT_EQ(d.assignment.primitives, static_cast<long long>(live.size()));
  EXPECT_EQ(d.assignment.nearest, 0);
  for (size_t n = 0; n < live.size(); ++n) {
    EXPECT_EQ(d.decisions.episode(n), 3);
    EXPECT_EQ(static_cast<int>(d.decisions.chosen(n)), live[n].chosen) << n;
    ASSERT_EQ(d.decisions.candidates(n) * voices_.size(), live[n].scores.size());
    for (size_t c = 0; c < d.decisions.candidates(n); ++c)
      for (size_t k = 0; k < voices_.size(); ++k)
        ASSERT_EQ(d.decisions.row(n, c)[k], live[n].scores[c * voices_.size() + k]) << n << " " << c << " " << k;
  }
  // The sequence varies: the fit has something to explain.
  std::set<size_t> chosen;
  for (size_t n = 0; n < d.decisions.size(); ++n) chosen.insert(d.decisions.chosen(n));
  EXPECT_GE(chosen.size(), 5u);
}

TEST_F(FitReplay, AnObserverChangesNothingTheEpisodeDoes) {
  Episode plain(config_, default_scene(), 11), observed(config_, default_scene(), 11);
  observed.set_observer(true);
  for (int k = 0; k < 200 && !plain.done(); ++k) {
    const std::string name = scripted_primitive(k, plain.planner().primitives());
    const StepRecord a = plain.step_primitive(name, false);
    const StepRecord& b = observed.step_primitive(name, false);
    ASSERT_EQ(a.state.x, b.state.x) << k;
    ASSERT_EQ(a.state.y, b.state.y) << k;
    ASSERT_EQ(a.state.theta, b.state.theta) << k;
    EXPECT_FALSE(a.observed);
    EXPECT_TRUE(b.observed);
  }
  EXPECT_EQ(plain.belief().logodds, observed.belief().logodds);
}

TEST_F(FitReplay, ALogTheReplayDoesNotReproduceIsRefusedAtItsStep) {
  std::vector<LiveChoice> live;
  int routine_steps = 0;
  const fs::path run = scripted_run("run", 60, &live, &routine_steps);
  const std::string steps = slurp(run / "steps.csv");
  // Row of step 30: its x moved by 2e-9 m, more than the replay allows.
  size_t at = 0;
  for (int line = 0; line < 31; ++line) at = steps.find('\n', at) + 1;
  const size_t x_start = steps.find(',', steps.find(',', steps.find(',', at) + 1) + 1) + 1;
  const size_t x_end = steps.find(',', x_start);
  const double x = std::stod(steps.substr(x_start, x_end - x_start));
  std::string moved = steps;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x + 2e-9);
  moved.replace(x_start, x_end - x_start, buf);
  write_text(run / "steps.csv", moved);
  try {
    replay_run_folder(run, config_, voices_, 0);
    FAIL() << "the moved pose was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("steps.csv:32: the replay diverges at step 30: the pose"), std::string::npos) << m;
  }
  // Within the tolerance it is the same run.
  std::snprintf(buf, sizeof buf, "%.17g", x + 0.5e-9);
  moved = steps;
  moved.replace(x_start, x_end - x_start, buf);
  write_text(run / "steps.csv", moved);
  EXPECT_EQ(replay_run_folder(run, config_, voices_, 0).decisions.size(), live.size());
  // Another seed is another run: the start differs.
  write_text(run / "steps.csv", steps);
  std::string summary = slurp(run / "summary.json");
  const size_t seed = summary.find("\"seed\": 7");
  ASSERT_NE(seed, std::string::npos);
  summary.replace(seed, 9, "\"seed\": 8");
  write_text(run / "summary.json", summary);
  EXPECT_THROW(replay_run_folder(run, config_, voices_, 0), InputError);
}

// Hand-computed distances in units of the clip (v 1.0, omega 1.2): (0.8, 0.3) is nearest
// left_arc (0.9, 0.45): (0.1)^2 + (0.15 / 1.2)^2 = 0.025625, against forward's
// (0.2)^2 + (0.3 / 1.2)^2 = 0.1025. (0.8, 0) lies as far from forward as from slow_forward:
// the first wins.
TEST(NearestPrimitive, IsMeasuredInUnitsOfTheClip) {
  const std::vector<Primitive> p = make_primitives(Config{}.primitives);
  const NearestPrimitive a = nearest_primitive(p, {0.8, 0.3}, 1.0, 1.2);
  EXPECT_EQ(p[a.index].name, "left_arc");
  EXPECT_NEAR(a.v_error, 0.1, 1e-12);
  EXPECT_NEAR(a.omega_error, 0.15, 1e-12);
  const NearestPrimitive tie = nearest_primitive(p, {0.8, 0.0}, 1.0, 1.2);
  EXPECT_EQ(p[tie.index].name, "forward");
  // The scale decides: (0.2, 0.7) is nearer pivot_left (0, 0.95) at the clip,
  // 0.04 + (0.25 / 1.2)^2 = 0.0834 against gentle_left's 0.1225 + (0.05 / 1.2)^2 = 0.1242,
  // but nearer gentle_left with omega counted in tenths: 0.1225 + 0.25 against 0.04 + 6.25.
  EXPECT_EQ(p[nearest_primitive(p, {0.2, 0.7}, 1.0, 1.2).index].name, "pivot_left");
  EXPECT_EQ(p[nearest_primitive(p, {0.2, 0.7}, 1.0, 0.1).index].name, "gentle_left");
  const NearestPrimitive exact = nearest_primitive(p, {-0.6, 0.0}, 1.0, 1.2);
  EXPECT_EQ(p[exact.index].name, "reverse");
  EXPECT_EQ(exact.v_error, 0.0);
}

TEST(ChoiceAssignment, PoolsMeansWeightedByTheirCounts) {
  ChoiceAssignment a, b;
  a.add_nearest(0.1, 0.2);
  a.add_nearest(0.3, 0.0);
  b.add_nearest(0.4, 0.6);
  b.add_exact();
  a.append(b);
  EXPECT_EQ(a.nearest, 3);
  EXPECT_EQ(a.primitives, 1);
  EXPECT_NEAR(a.mean_v_error, (0.1 + 0.3 + 0.4) / 3, 1e-12);
  EXPECT_NEAR(a.mean_omega_error, (0.2 + 0.0 + 0.6) / 3, 1e-12);
  EXPECT_EQ(a.max_v_error, 0.4);
  EXPECT_EQ(a.max_omega_error, 0.6);
}

}  // namespace
}  // namespace aif::fit
