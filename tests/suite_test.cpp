// Frozen evaluation suites (include/aif/suite.hpp, suites/, scripts/make-suite.sh): v1 is what
// the generator makes, byte for byte; a suite is found by name or folder; its manifest is read
// strictly; `aif eval --suite` runs every family, writes the family of each episode and a
// summary per family, and shards, resumes and replays like any other run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/eval/report.hpp"
#include "aif/eval/runner.hpp"
#include "aif/eval/summary.hpp"
#include "aif/files.hpp"
#include "aif/scene_io.hpp"
#include "aif/suite.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

namespace fs = std::filesystem;
using aif::testing::CliResult;
using aif::testing::error_of;
using aif::testing::slurp;

const fs::path kSource = AIF_SOURCE_DIR;
const fs::path kV1 = kSource / "suites" / "v1";
const fs::path kTiny = kSource / "tests" / "data" / "suites" / "tiny";

// Every file below `root`, by its path relative to it.
std::set<std::string> files_below(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  return out;
}

class Suites : public aif::testing::CliFixture {
 protected:
  Suites() : CliFixture("aif_suite_") {}

  // A copy of the tiny suite to edit.
  fs::path copy_of_tiny() {
    const fs::path to = dir_ / "tiny";
    fs::copy(kTiny, to, fs::copy_options::recursive);
    return to;
  }
  std::string load_error(const fs::path& folder, const std::vector<std::string>& families = {}) {
    return error_of([&] { load_suite(folder.string(), Config{}, families); });
  }
};

TEST_F(Suites, V1IsWhatTheGeneratorMakesByteForByte) {
  const fs::path fresh = dir_ / "v1";
  const std::string cmd = (kSource / "scripts" / "make-suite.sh").string() + " v1 " + fresh.string() + " " +
                          AIF_CLI_PATH + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::set<std::string> files = files_below(kV1);
  ASSERT_EQ(files_below(fresh), files);
  EXPECT_EQ(files.size(), 351u);  // the manifest and 7 x 50 scenes
  for (const std::string& f : files)
    EXPECT_EQ(slurp(fresh / f), slurp(kV1 / f))
        << "suites/v1/" << f << " is not what the generator makes: v1 is frozen; a generator change "
        << "that alters its rooms needs a new suite version (scripts/make-suite.sh)";
}

TEST_F(Suites, V1HoldsEveryFamilyWithItsSeeds) {
  const Suite s = load_suite(kV1.string(), Config{});
  EXPECT_EQ(s.name, "v1");
  // Pinned: regenerated files that replaced the committed ones would still equal the generator's,
  // so the contents are held here too. Never change these; make a new version instead.
  EXPECT_EQ(s.manifest_digest, "0bffc784cb7589d0");
  EXPECT_EQ(s.scenes_digest, "d03593770fa706b4");
  std::vector<std::string> names;
  for (const SuiteFamily& f : s.families) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{kRoomFamilyWords.begin(), kRoomFamilyWords.end()}));
  EXPECT_EQ(s.scenes.size(), 350u);
  EXPECT_EQ(s.episodes.size(), 700u);
  for (const SuiteScene& scene : s.scenes) {
    // Each file says how it was made: its family and seed.
    const std::string head = slurp(kV1 / scene.file).substr(0, 60);
    const std::string made = scene.family == "furnished"
                                 ? "# aif scene random --seed " + std::to_string(scene.seed) + " "
                                 : "# aif scene random --family " + scene.family + " --seed " +
                                       std::to_string(scene.seed) + " ";
    EXPECT_EQ(head.rfind(made, 0), 0u) << scene.file << ": " << head;
  }
  // Episodes run each scene once per episode seed, in the manifest's order.
  EXPECT_EQ(s.episodes[0].scene, 0);
  EXPECT_EQ(s.episodes[0].seed, 1u);
  EXPECT_EQ(s.episodes[1].scene, 0);
  EXPECT_EQ(s.episodes[1].seed, 2u);
  EXPECT_EQ(s.scenes[static_cast<size_t>(s.episodes[699].scene)].file, "house/house-50.yaml");
}

TEST_F(Suites, FoundByNameOrFolder) {
  EXPECT_EQ(find_suite(kTiny.string()), kTiny.string());
  ::setenv("AIF_SUITES", (kSource / "tests" / "data" / "suites").c_str(), 1);
  EXPECT_EQ(fs::path(find_suite("tiny")), kSource / "tests" / "data" / "suites" / "tiny");
  ::unsetenv("AIF_SUITES");
  const std::string e = error_of([] { find_suite("v0"); });
  EXPECT_EQ(e.rfind("--suite v0: no suite of that name or folder with suite.yaml (looked in v0, suites/v0", 0), 0u)
      << e;
}

TEST_F(Suites, ManifestErrorsNameTheFileAndKey) {
  const fs::path t = copy_of_tiny();
  const fs::path manifest = t / "suite.yaml";
  const std::string good = slurp(manifest);
  const auto with = [&](const std::string& text) {
    std::ofstream(manifest) << text;
    return load_error(t);
  };
  const std::string m = manifest.string();
  EXPECT_EQ(with("suite: tiny\nfamilies:\n  - {family: divider, scene_seeds: [3], episode_seeds: [1], x: 1}\n"),
            m + ": families[0].x: unknown key (expected family, scene_seeds, episode_seeds)");
  EXPECT_EQ(with("suite: tiny\nfamilies:\n  - {family: divider, scene_seeds: [3]}\n"),
            m + ": families[0].episode_seeds: missing");
  EXPECT_EQ(with("suite: tiny\nfamilies:\n  - {family: divider, scene_seeds: [3, -1], episode_seeds: [1]}\n"),
            m + ": families[0].scene_seeds: expected a list of distinct non-negative integers, got [3, -1]");
  EXPECT_EQ(with("suite: tiny\nfamilies:\n  - {family: divider, scene_seeds: [3], episode_seeds: [1]}\n"
                 "  - {family: divider, scene_seeds: [3], episode_seeds: [2]}\n"),
            m + ": families[1].family: divider is listed twice");
  EXPECT_EQ(with("families: []\n"), m + ": suite: missing");
  EXPECT_EQ(with("suite: tiny\nfamilies:\n  - {family: divider, scene_seeds: [4], episode_seeds: [1]}\n"),
            (t / "divider" / "divider-4.yaml").string() + ": cannot open file");
  std::ofstream(manifest) << good;
  EXPECT_EQ(load_error(t, {"house"}), "--families: house: not a family of suite tiny (divider, corridor)");
  std::ofstream(t / "divider" / "divider-3.yaml") << "room: {width: 6, height: 6}\nhome: [9, 9]\nobject: [3, 3]\n";
  EXPECT_NE(load_error(t).find("divider-3.yaml: home: (9, 9) is not inside"), std::string::npos) << load_error(t);
}

class EvalSuite : public Suites {
 protected:
  void SetUp() override {
    Suites::SetUp();
    spec_.config.task.max_steps = 300;
    spec_.scenes = eval::load_suite_set(kTiny.string(), {}, spec_.config);
    spec_.episodes = static_cast<int>(spec_.scenes.suite.episodes.size());
    spec_.label = "test";
  }
  nlohmann::ordered_json run_into(const std::string& name, eval::Shard shard = {}, bool resume = false) {
    eval::EvalSpec s = spec_;
    s.shard = shard;
    eval::EvalOptions o;
    o.out = (dir_ / name).string();
    o.jobs = 2;
    o.resume = resume;
    return eval::run_eval(s, o);
  }
  std::vector<eval::EpisodeMetrics> episodes(const std::string& name) {
    auto e = eval::read_episodes((dir_ / name / "episodes.jsonl").string());
    std::sort(e.begin(), e.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
    for (auto& m : e) m.wall_time_s = 0.0;
    return e;
  }
  eval::EvalSpec spec_;
};

TEST_F(EvalSuite, EveryEpisodeNamesItsFamilySceneAndSeeds) {
  const nlohmann::ordered_json summary = run_into("run");
  const auto eps = episodes("run");
  ASSERT_EQ(eps.size(), 5u);
  const std::vector<std::string> scenes = {"divider/divider-3.yaml", "divider/divider-3.yaml",
                                           "divider/divider-3.yaml", "corridor/corridor-2.yaml",
                                           "corridor/corridor-5.yaml"};
  const std::vector<uint64_t> scene_seeds = {3, 3, 3, 2, 5}, seeds = {1, 2, 3, 7, 7};
  for (size_t k = 0; k < eps.size(); ++k) {
    EXPECT_EQ(eps[k].family, k < 3 ? "divider" : "corridor");
    EXPECT_EQ(eps[k].scene, scenes[k]);
    EXPECT_EQ(eps[k].scene_seed, scene_seeds[k]);
    EXPECT_EQ(eps[k].seed, seeds[k]);
  }
  // An episode replays from its file and seed alone.
  Config c = spec_.config;
  Episode replay(c, load_scene_file((kTiny / eps[4].scene).string()), eps[4].seed);
  replay.run();
  EXPECT_EQ(replay.summary().steps, eps[4].steps);
  EXPECT_EQ(replay.summary().success, eps[4].success);

  // run.json: the suite by name, families and digests; the summary per family, in suite order.
  const nlohmann::json id = nlohmann::json::parse(slurp(dir_ / "run" / "run.json"));
  EXPECT_EQ(id["scenes"], "suite tiny");
  EXPECT_EQ(id["suite"]["name"], "tiny");
  EXPECT_EQ(id["suite"]["families"], nlohmann::json({"divider", "corridor"}));
  EXPECT_EQ(id["suite"]["manifest_fnv1a64"], fnv1a64_hex(slurp(kTiny / "suite.yaml")));
  EXPECT_EQ(id["episodes"], 5);
  std::vector<std::string> order;
  for (auto it = summary["families"].begin(); it != summary["families"].end(); ++it) order.push_back(it.key());
  EXPECT_EQ(order, (std::vector<std::string>{"divider", "corridor"}));
  for (const std::string f : {"divider", "corridor"}) {
    std::vector<eval::EpisodeMetrics> mine;
    for (const auto& m : eps)
      if (m.family == f) mine.push_back(m);
    nlohmann::ordered_json alone = eval::summarize(mine, {}, static_cast<int>(mine.size()), 0.0);
    const nlohmann::ordered_json& block = summary["families"][f];
    EXPECT_EQ(block["episodes"], mine.size());
    for (const char* key : {"success_rate", "oracle_unreachable", "metrics", "reasons"})
      EXPECT_EQ(block[key], alone[key]) << f << " " << key;
  }
  EXPECT_EQ(summary["families"]["divider"]["metrics"]["spl"]["mean"].is_number(), true);
}

TEST_F(EvalSuite, ShardsMergeAndResumeKnowsTheSuiteByItsFiles) {
  run_into("full");
  run_into("s1", {1, 2});
  run_into("s2", {2, 2});
  const auto groups = eval::load_runs({(dir_ / "s1").string(), (dir_ / "s2").string()});
  ASSERT_EQ(groups.size(), 1u);
  std::vector<std::string> merged, full;
  for (auto m : groups[0].episodes) merged.push_back((m.wall_time_s = 0, eval::metrics_to_json(m).dump()));
  for (const auto& m : episodes("full")) full.push_back(eval::metrics_to_json(m).dump());
  EXPECT_EQ(merged, full);
  // Resuming the finished run runs nothing and changes nothing.
  const std::string before = slurp(dir_ / "full" / "episodes.jsonl");
  run_into("full", {}, true);
  EXPECT_EQ(slurp(dir_ / "full" / "episodes.jsonl"), before);
  // The same suite with an edited scene is another run: resume refuses it.
  const fs::path t = copy_of_tiny();
  std::ofstream(t / "corridor" / "corridor-5.yaml", std::ios::app) << "# edited\n";
  spec_.scenes = eval::load_suite_set(t.string(), {}, spec_.config);
  EXPECT_EQ(error_of([&] { run_into("full", {}, true); }),
            "--resume " + (dir_ / "full").string() +
                ": suite differs from the run in the folder (run.json); resume with the same options");
  // Only some families: fewer episodes, another identity.
  spec_.scenes = eval::load_suite_set(kTiny.string(), {"corridor"}, spec_.config);
  spec_.episodes = static_cast<int>(spec_.scenes.suite.episodes.size());
  const auto corridor = run_into("corridor");
  EXPECT_EQ(corridor["episodes"], 2);
  EXPECT_EQ(corridor["run"]["suite"]["families"], nlohmann::json({"corridor"}));
}

TEST_F(Suites, CliRunsASuiteAndPrintsTheFamilyTables) {
  const fs::path out = dir_ / "out";
  const CliResult r = run("eval --suite " + kTiny.string() + " --max-steps 200 --jobs 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| aif | suite tiny | 5 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("By family (success rate / mean SPL):\n\n| run | divider | corridor |\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| divider | aif | 3 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| corridor | aif | 2 |"), std::string::npos) << r.out;
  const CliResult report = run("report " + out.string() + " --out ''");
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("| run | divider | corridor |"), std::string::npos) << report.out;
  // By name: build/aif finds the repository's suites/ from anywhere.
  const fs::path named = dir_ / "named";
  ASSERT_EQ(run("eval --quiet --suite v1 --families zigzag --max-steps 20 --out " + named.string()).status, 0);
  const nlohmann::json id = nlohmann::json::parse(slurp(named / "run.json"));
  EXPECT_EQ(id["suite"]["families"], nlohmann::json({"zigzag"}));
  EXPECT_EQ(id["episodes"], 100);
  // One family only: no family tables unless asked for.
  const fs::path single = dir_ / "single";
  ASSERT_EQ(run("eval --quiet --scenes random --family divider --episodes 2 --max-steps 20 --out " + single.string()).status, 0);
  EXPECT_EQ(run("report " + single.string() + " --out ''").out.find("By family"), std::string::npos);
  const CliResult by = run("report " + single.string() + " --by-family --out ''");
  EXPECT_NE(by.out.find("| run | divider |\n|---|--:|\n| aif | "), std::string::npos) << by.out;
  EXPECT_NE(slurp(single / "episodes.jsonl").find("\"family\":\"divider\",\"scene\":\"random\""), std::string::npos);
}

TEST_F(Suites, CliBadSuiteInputIsOneLineAndExitTwo) {
  const std::string tiny = kTiny.string(), out = (dir_ / "out").string();
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"eval --suite nowhere", "--suite nowhere: no suite of that name or folder with suite.yaml"},
      {"eval --suite " + tiny + " --scenes random", "runs the suite's own scenes; it takes no --scenes"},
      {"eval --suite " + tiny + " --episodes 3", "--episodes: the suite fixes the episodes"},
      {"eval --suite " + tiny + " --seed 3", "--seed: the suite fixes every episode's seed"},
      {"eval --suite " + tiny + " --family divider", "--family: shapes procedural rooms; it needs --scenes random "
                                                     "(got --suite " + tiny + ")"},
      {"eval --families divider", "--families divider: selects families of a suite; it needs --suite"},
      {"eval --suite " + tiny + " --families divider,house", "--families: house: not a family of suite tiny"},
  };
  for (const Case& c : cases) {
    const CliResult r = run(c.args + " --out " + out);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": wrote output despite bad input";
  }
}

}  // namespace
}  // namespace aif
