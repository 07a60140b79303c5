// aif fit on run and eval folders: what it writes, that an eval folder's episodes run again give
// the decisions a run folder logs, and its bad input (one line, exit 2, nothing written).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace aif::testing {
namespace {

class FitCli : public CliFixture {
 protected:
  FitCli() : CliFixture("aif_fit_cli_") {}
  fs::path logged_run(const std::string& name, const std::string& args) {
    const fs::path out = dir_ / name;
    const CliResult r = run("run --quiet --log-candidates --out " + out.string() + " " + args);
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }
  // The command fails as bad input, naming `what`, and writes no --out folder.
  void refused(const std::string& args, const std::string& what) {
    const fs::path out = dir_ / "refused";
    const CliResult r = run("fit " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("aif: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(FitCli, ArgminRunsAreSeparatedAndSaidSo) {
  const fs::path a = logged_run("a", "--seed 1 --max-steps 150");
  const fs::path b = logged_run("b", "--seed 2 --max-steps 150");
  EXPECT_TRUE(fs::exists(a / "config.yaml"));
  const fs::path out = dir_ / "fit";
  const CliResult r = run("fit " + a.string() + " " + b.string() + " --truth --compare --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("perfect separation"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "fit.json"));
  EXPECT_EQ(j["outcome"], "separated");
  EXPECT_EQ(j["reference"]["voice"], "goal");
  const auto& params = j["parameters"];
  ASSERT_FALSE(params.empty());
  EXPECT_EQ(params.back()["name"], "precision");
  EXPECT_TRUE(params.back()["estimate"].is_null());  // no huge number posing as an estimate
  EXPECT_TRUE(params.back()["consistent_region"]["upper"].is_null());
  EXPECT_EQ(j["statistics"]["episodes"], 2);
  EXPECT_GT(j["statistics"]["decisions"].get<int>(), 10);
  EXPECT_EQ(j["statistics"]["held_out"]["folds"], 2);
  EXPECT_TRUE(j.contains("compare"));
  for (const char* f : {"fit.json", "fit_estimates.png", "fit_estimates.svg"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "fit_estimates.svg").find("<text"), std::string::npos);
}

TEST_F(FitCli, AnEvalFolderRunsItsEpisodesAgain) {
  const fs::path eval = dir_ / "eval";
  ASSERT_EQ(run("eval --quiet --jobs 1 --episodes 1 --max-steps 120 --out " + eval.string()).status, 0);
  const auto line = nlohmann::json::parse(slurp(eval / "episodes.jsonl"));
  const fs::path logged = logged_run("run", "--max-steps 120 --seed " + std::to_string(line["seed"].get<uint64_t>()));
  const fs::path f1 = dir_ / "f1", f2 = dir_ / "f2";
  ASSERT_EQ(run("fit --quiet --out " + f1.string() + " " + eval.string()).status, 0);
  ASSERT_EQ(run("fit --quiet --out " + f2.string() + " " + logged.string()).status, 0);
  const auto j1 = nlohmann::json::parse(slurp(f1 / "fit.json")), j2 = nlohmann::json::parse(slurp(f2 / "fit.json"));
  EXPECT_EQ(j1["statistics"]["decisions"], j2["statistics"]["decisions"]);
  EXPECT_EQ(j1["parameters"], j2["parameters"]);
}

// A softmax agent's choices have a finite maximum; --truth reports its configured precision.
TEST_F(FitCli, SoftmaxEvalsReportTheirPrecisionAsTheTruth) {
  const fs::path eval = dir_ / "eval";
  ASSERT_EQ(run("eval --quiet --episodes 4 --max-steps 200 --set planner.selection=softmax "
                "--set planner.precision=3 --out " + eval.string()).status, 0);
  const fs::path out = dir_ / "fit";
  const CliResult r = run("fit --quiet --truth --out " + out.string() + " " + eval.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "fit.json"));
  EXPECT_EQ(j["outcome"], "estimated");
  const auto& precision = j["parameters"].back();
  EXPECT_EQ(precision["name"], "precision");
  EXPECT_EQ(precision["truth"], 3.0);
  EXPECT_GT(precision["estimate"].get<double>(), 0.0);
  // The reference (the goal weight) is fixed at its configured value, which is its truth.
  EXPECT_EQ(j["parameters"].front()["name"], "goal");
  EXPECT_EQ(j["parameters"].front()["truth"], j["parameters"].front()["estimate"]);
}

TEST_F(FitCli, BadInputIsRefused) {
  const fs::path a = logged_run("a", "--seed 1 --max-steps 60");
  const fs::path heavier = logged_run("heavier", "--seed 1 --max-steps 60 --set voices.safety.weight=2");
  refused(a.string() + " " + heavier.string(), "voices.safety.weight");
  // A run folder with neither candidates.csv nor its scene cannot be fitted.
  const fs::path plain = dir_ / "plain";
  ASSERT_EQ(run("run --quiet --max-steps 5 --out " + plain.string()).status, 0);
  fs::remove(plain / "scene.yaml");
  refused(plain.string(), "neither candidates.csv nor what a replay needs");
  refused(a.string() + " --voices goal,nonesuch", "nonesuch");
  // A score that is not a number, a file cut off, no decisions at all.
  const std::string csv = slurp(a / "candidates.csv");
  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  for (const char* f : {"steps.csv", "config.yaml", "summary.json"}) fs::copy_file(a / f, bad / f);
  const size_t second_line = csv.find('\n') + 1;
  std::string nan = csv;
  const size_t field = nan.find(',', nan.find(',', nan.find(',', nan.find(',', nan.find(',', second_line) + 1) + 1) + 1) + 1);
  nan.replace(field + 1, nan.find(',', field + 1) - field - 1, "nan");
  write_text(bad / "candidates.csv", nan);
  refused(bad.string(), "not a finite number");
  write_text(bad / "candidates.csv", csv.substr(0, csv.size() - 7));
  refused(bad.string(), "truncated");
  write_text(bad / "candidates.csv", csv.substr(0, second_line));
  refused(bad.string(), "no decisions to fit");
}

// A run folder without candidates.csv is replayed: the planner's own logged choices give the
// decisions its candidates.csv gives.
TEST_F(FitCli, ARunWithoutCandidatesIsReplayed) {
  const fs::path logged = logged_run("logged", "--seed 3 --max-steps 150");
  const fs::path plain = dir_ / "plain";
  ASSERT_EQ(run("run --quiet --seed 3 --max-steps 150 --out " + plain.string()).status, 0);
  EXPECT_FALSE(fs::exists(plain / "candidates.csv"));
  const fs::path f1 = dir_ / "f1", f2 = dir_ / "f2";
  ASSERT_EQ(run("fit --quiet --out " + f1.string() + " " + logged.string()).status, 0);
  const CliResult r = run("fit --quiet --out " + f2.string() + " " + plain.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j1 = nlohmann::json::parse(slurp(f1 / "fit.json")), j2 = nlohmann::json::parse(slurp(f2 / "fit.json"));
  EXPECT_EQ(j1["sources"][0]["source"], "candidates");
  EXPECT_EQ(j2["sources"][0]["source"], "replay");
  EXPECT_EQ(j2["sources"][0]["controller"], "planner");
  EXPECT_EQ(j2["sources"][0]["steps"], 150);
  EXPECT_EQ(j1["statistics"]["decisions"], j2["statistics"]["decisions"]);
  EXPECT_EQ(j1["parameters"], j2["parameters"]);
  // A step moved: refused at its row, nothing written.
  std::string steps = slurp(plain / "steps.csv");
  size_t at = 0;
  for (int line = 0; line < 41; ++line) at = steps.find('\n', at) + 1;  // the row of step 40
  const size_t x = steps.find(',', steps.find(',', steps.find(',', at) + 1) + 1) + 1;
  steps.insert(x, "1");  // x of 1.23 becomes 11.23
  write_text(plain / "steps.csv", steps);
  refused(plain.string(), "the replay diverges at step 40");
}

// A baseline's choices: the planner observes its commands and assigns each to the nearest
// primitive, and the fit says how far they were.
TEST_F(FitCli, ABaselinesEvalIsFittedUnderTheObserver) {
  const fs::path eval = dir_ / "eval";
  ASSERT_EQ(run("eval --quiet --jobs 1 --episodes 1 --max-steps 150 --set controller.kind=reactive --out " +
                eval.string()).status, 0);
  const fs::path out = dir_ / "fit";
  const CliResult r = run("fit --out " + out.string() + " " + eval.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("assigned to the nearest primitive"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "fit.json"));
  const auto& s = j["sources"][0];
  EXPECT_EQ(s["source"], "rerun");
  EXPECT_EQ(s["controller"], "reactive");
  EXPECT_EQ(s["steps"], 150);
  EXPECT_EQ(s["decisions"].get<long long>() + s["routine_steps"].get<long long>(), 150);
  const auto& a = s["assignment"];
  EXPECT_GT(a["nearest"].get<long long>(), 0);
  EXPECT_EQ(a["nearest"].get<long long>() + a["primitives"].get<long long>(), s["decisions"].get<long long>());
  // No command is farther from its primitive than the clip allows.
  EXPECT_LE(a["max_v_error"].get<double>(), 2.0);
  EXPECT_GT(a["mean_v_error"].get<double>() + a["mean_omega_error"].get<double>(), 0.0);
}

}  // namespace
}  // namespace aif::testing
