// aif eval, aif report and aif scene random end to end: good runs write their files; the same
// sweep with --jobs 1 and 2 and as shards agrees. Their bad input: Cli.BadInputTable (cli_test.cpp).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using aif::testing::CliResult;
using aif::testing::slurp;

// Lines of an episodes.jsonl without wall_time_s, sorted. A trailing partial line (a run killed
// while writing it) is left out when `partial_ok`, and a test failure otherwise; so is a complete
// line that is not JSON.
std::vector<std::string> outcome_lines(const fs::path& p, bool partial_ok = false) {
  std::vector<std::string> out;
  const std::string text = slurp(p);
  const size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size() && !partial_ok)
    ADD_FAILURE() << p << " ends in a partial line: " << text.substr(complete);
  std::stringstream ss(text.substr(0, complete));
  for (std::string l; std::getline(ss, l);) {
    try {
      auto j = nlohmann::ordered_json::parse(l);
      j.erase("wall_time_s");
      out.push_back(j.dump());
    } catch (const nlohmann::json::exception& e) {
      ADD_FAILURE() << p << ": not a JSON line: " << l << " (" << e.what() << ")";
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

class EvalCli : public aif::testing::CliFixture {
 protected:
  EvalCli() : CliFixture("aif_evalcli_") {}
};

TEST_F(EvalCli, ReportRefusesToWriteIntoAnInputFolder) {
  const fs::path runs = dir_ / "runs", one = runs / "one";
  ASSERT_EQ(run("eval --quiet --episodes 2 --max-steps 200 --out " + one.string()).status, 0);
  const std::string summary = slurp(one / "summary.json");
  for (const std::string& args : {"report " + one.string() + " --out " + one.string(),
                                  "report " + one.string() + " --out " + one.string() + "/",
                                  "report " + runs.string() + " --out " + one.string(),
                                  "report " + runs.string() + " --out " + runs.string()}) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("is the input folder"), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(slurp(one / "summary.json"), summary) << args;
    EXPECT_FALSE(fs::exists(one / "report.md")) << args;
    EXPECT_FALSE(fs::exists(runs / "report.md")) << args;
  }
  EXPECT_EQ(run("report " + runs.string() + " --no-plots --out " + (runs / "report").string()).status, 0);
}

// Failures that are not bad input (the system refuses threads) end with one line and status 1,
// not an abort; fewer threads than asked still run every episode.
TEST_F(EvalCli, RuntimeFailuresEndWithOneLineAndStatusOne) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory does not fit the address-space limit used here";
#endif
  // Thread stacks as large as the stack limit (glibc's default), in a capped address space: a
  // few threads fit, or none.
  auto limited = [&](const std::string& stack_kib, const std::string& space_kib, const fs::path& out) {
    const std::string cmd = "ulimit -s " + stack_kib + " && ulimit -v " + space_kib + " && " +
                            AIF_CLI_PATH + " eval --quiet --episodes 256 --max-steps 1 --jobs 256 --out " +
                            out.string() + " >" + (dir_ / "o").string() + " 2>" + (dir_ / "e").string();
    const int raw = std::system(("sh -c '" + cmd + "'").c_str());
    return std::make_pair(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ / "e"));
  };
  const auto some = limited("1000000", "4500000", dir_ / "some");
  EXPECT_EQ(some.first, 0) << some.second;
  EXPECT_EQ(some.second.rfind("aif: warning: --jobs 256: started ", 0), 0u) << some.second;
  EXPECT_EQ(std::count(some.second.begin(), some.second.end(), '\n'), 1) << some.second;
  EXPECT_EQ(outcome_lines(dir_ / "some" / "episodes.jsonl").size(), 256u);
  const auto none = limited("4000000", "3000000", dir_ / "none");
  EXPECT_EQ(none.first, 1) << none.second;
  EXPECT_EQ(none.second.rfind("aif: cannot start a worker thread: ", 0), 0u) << none.second;
  EXPECT_EQ(std::count(none.second.begin(), none.second.end(), '\n'), 1) << none.second;
}

TEST_F(EvalCli, SceneRandomIsDeterministicAndValid) {
  const CliResult a = run("scene random --seed 5 --dead-ends 1 --narrow-gaps 1");
  const CliResult b = run("scene random --seed 5 --dead-ends 1 --narrow-gaps 1");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, run("scene random --seed 6").out);
  const fs::path file = dir_ / "room.yaml";
  ASSERT_EQ(run("scene random --seed 5 --dead-ends 1 --narrow-gaps 1 --out " + file.string()).status, 0);
  EXPECT_EQ(slurp(file), a.out);
  const CliResult check = run("scene check " + file.string());
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.out.find("9 obstacles"), std::string::npos) << check.out;  // 6 + one U of 3
  const CliResult ran = run("run --quiet --scene " + file.string() + " --out " + (dir_ / "r").string());
  EXPECT_EQ(ran.status, 0) << ran.err;
}

TEST_F(EvalCli, SceneRandomFamilyNamesItsKnobsAndRuns) {
  const CliResult a = run("scene random --family divider --seed 3");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out.rfind("# aif scene random --family divider --seed 3 --room-width 6 --room-height 6 "
                        "--min-gap 0.8 --min-separation 3\n",
                        0),
            0u)
      << a.out;
  // The same key through --set: the same room (below the two provenance lines).
  const auto room = [](const std::string& out) { return out.substr(out.find("\n", out.find("\n") + 1)); };
  EXPECT_EQ(room(a.out), room(run("scene random --seed 3 --set random_scene.family=divider").out));
  // A family with its own size names no room size.
  const CliResult h = run("scene random --family house --seed 3");
  EXPECT_EQ(h.out.rfind("# aif scene random --family house --seed 3 --min-gap 0.8 --min-separation 3\n", 0), 0u)
      << h.out;
  const fs::path file = dir_ / "house.yaml";
  ASSERT_EQ(run("scene random --family house --seed 3 --out " + file.string()).status, 0);
  EXPECT_EQ(slurp(file), h.out);
  EXPECT_EQ(run("scene check " + file.string()).status, 0);
  const CliResult ran = run("run --quiet --max-steps 50 --scene " + file.string() + " --out " + (dir_ / "r").string());
  EXPECT_EQ(ran.status, 0) << ran.err;
}

TEST_F(EvalCli, RoomOptionsAreShortcutsForConfigKeys) {
  // --obstacles and --clutter LO:HI set random_scene.*, like --set and a config file do; the
  // provenance comment (two lines) names the knobs either way.
  const auto room = [](const CliResult& r) { return r.out.substr(r.out.find("\n", r.out.find("\n") + 1)); };
  const CliResult a = run("scene random --seed 4 --obstacles 8 --clutter 0.1:0.2");
  const CliResult b = run("scene random --seed 4 --set random_scene.obstacles=8 --set random_scene.clutter=0.1 "
                          "--set random_scene.clutter_max=0.2");
  const fs::path config = dir_ / "room_knobs.yaml";
  std::ofstream(config) << "random_scene: {obstacles: 8, clutter: 0.1, clutter_max: 0.2}\n";
  const CliResult c = run("scene random --seed 4 --config " + config.string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(room(a), room(b));
  EXPECT_EQ(room(a), room(c));
  EXPECT_NE(room(a), room(run("scene random --seed 4")));
  EXPECT_EQ(a.out.rfind("# aif scene random --seed 4 --obstacles 8 --clutter 0.1:0.2 ", 0), 0u) << a.out;
  // --set comes after the shortcuts.
  EXPECT_EQ(room(run("scene random --seed 4 --obstacles 3 --clutter 0.1:0.2 --set random_scene.obstacles=8")),
            room(a));
  const CliResult bad = run("scene random --obstacles 300");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "aif: --obstacles: random_scene.obstacles: expected an integer in [0, 200], got 300\n");
}

// Not a terminal (stderr into a file, as in a Slurm log): plain progress lines, one at the start,
// then every AIF_PROGRESS_SECONDS (0 here: at every update) and one at the end; --quiet: no
// progress, and stdout still names the output files in one line.
TEST_F(EvalCli, ProgressInALogIsPlainLinesAndQuietStillNamesTheOutputs) {
  const std::string args = "eval --episodes 4 --jobs 2 --max-steps 40 --no-calibrate --out ";
  const CliResult r = run(args + (dir_ / "a").string(), "AIF_PROGRESS_SECONDS=0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(aif::testing::plain_progress(r.err, "aif eval", 2));
  EXPECT_NE(r.err.find("aif eval: 0/4 episodes (0%)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("aif eval: 4/4 episodes (100%)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.rfind("took"), std::string::npos) << r.err;
  // The default interval (5 s) in a short run: the first line and the last.
  const CliResult d = run(args + (dir_ / "d").string());
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_TRUE(aif::testing::plain_progress(d.err, "aif eval", 2));
  const CliResult q = run("eval --quiet --episodes 2 --max-steps 20 --no-calibrate --out " + (dir_ / "q").string());
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(q.err, "");
  const std::string where = (dir_ / "q").string();
  EXPECT_EQ(q.out, "episodes in " + where + "/episodes.jsonl, summary in " + where + "/summary.json\n");
}

TEST_F(EvalCli, EvalWritesItsFilesAndAgreesAcrossJobsAndShards) {
  const std::string sweep = "eval --quiet --episodes 6 --scenes random --seed 3 --max-steps 1500 ";
  ASSERT_EQ(run(sweep + "--jobs 1 --out " + (dir_ / "j1").string()).status, 0);
  const CliResult two = run("eval --episodes 6 --scenes random --seed 3 --max-steps 1500 --jobs 2 --out " +
                            (dir_ / "j2").string());
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_NE(two.out.find("| aif | random | 6 |"), std::string::npos) << two.out;
  for (const char* f : {"run.json", "config.yaml", "episodes.jsonl", "summary.json"})
    EXPECT_TRUE(fs::exists(dir_ / "j2" / f)) << f;
  EXPECT_EQ(outcome_lines(dir_ / "j1" / "episodes.jsonl"), outcome_lines(dir_ / "j2" / "episodes.jsonl"));
  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run(sweep + "--jobs 2 --shard " + std::to_string(k) + "/3 --out " +
                  (dir_ / "shards" / std::to_string(k)).string())
                  .status,
              0);
  // Without --resume a used folder is refused and left as it was.
  const std::string before = slurp(dir_ / "j1" / "episodes.jsonl");
  const CliResult again = run(sweep + "--out " + (dir_ / "j1").string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir_ / "j1" / "episodes.jsonl"), before);

  // The report merges the three shards into the run that j1 holds whole.
  const fs::path rep = dir_ / "report";
  const CliResult r = run("report " + (dir_ / "shards").string() + " --out " + rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| aif | random | 6 |"), std::string::npos) << r.out;
  EXPECT_EQ(outcome_lines(rep / "episodes" / "aif.jsonl"), outcome_lines(dir_ / "j1" / "episodes.jsonl"));
  for (const char* f : {"success_vs_clutter", "spl_vs_clutter", "spl_distribution"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = rep / (std::string(f) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 1000u) << p;
    }
  EXPECT_EQ(slurp(rep / "spl_distribution.png").substr(1, 3), "PNG");
  EXPECT_NE(slurp(rep / "spl_distribution.svg").find("<svg"), std::string::npos);
  EXPECT_NE(slurp(rep / "report.md").find("| run |"), std::string::npos);
  const auto summary = nlohmann::json::parse(slurp(rep / "summary.json"));
  EXPECT_EQ(summary["groups"][0]["episodes"], 6);
  EXPECT_TRUE(summary["groups"][0]["complete"].get<bool>());
}

TEST_F(EvalCli, ScenesFromAFolderRunOneEpisodePerFile) {
  fs::create_directories(dir_ / "rooms");
  ASSERT_EQ(run("scene default").status, 0);
  std::ofstream(dir_ / "rooms" / "a_default.yaml") << slurp(dir_ / "stdout");
  ASSERT_EQ(run("scene random --seed 4 --out " + (dir_ / "rooms" / "b_random.yml").string()).status, 0);
  std::ofstream(dir_ / "rooms" / "notes.txt") << "not a scene\n";
  const CliResult r = run("eval --quiet --max-steps 300 --scenes " + (dir_ / "rooms").string() + " --out " +
                          (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> scenes;
  std::stringstream ss(slurp(dir_ / "out" / "episodes.jsonl"));
  for (std::string l; std::getline(ss, l);) scenes.insert(nlohmann::json::parse(l)["scene"].get<std::string>());
  EXPECT_EQ(scenes, (std::set<std::string>{"a_default.yaml", "b_random.yml"}));
  const auto run_json = nlohmann::json::parse(slurp(dir_ / "out" / "run.json"));
  EXPECT_EQ(run_json["episodes"], 2);
  EXPECT_EQ(run_json["scenes"], "rooms");
  ASSERT_EQ(run_json["scene_files"].size(), 2u);
  EXPECT_EQ(run_json["scene_files"][0]["name"], "a_default.yaml");
  EXPECT_EQ(run_json["scene_files"][1]["name"], "b_random.yml");
  EXPECT_EQ(run_json["scene_files"][1]["fnv1a64"].get<std::string>().size(), 16u);
}

TEST_F(EvalCli, AblationsAndControllersAreLabelledAndRecorded) {
  const std::string common = "eval --quiet --episodes 2 --max-steps 200 --jobs 2 ";
  ASSERT_EQ(run(common + "--ablate epistemic,memory --no-adapt --out " + (dir_ / "a").string()).status, 0);
  ASSERT_EQ(run(common + "--controller reactive --no-calibrate --out " + (dir_ / "b").string()).status, 0);
  ASSERT_EQ(run(common + "--set voices.goal.weight=1.5 --label mine --out " + (dir_ / "c").string()).status, 0);
  const auto a = nlohmann::json::parse(slurp(dir_ / "a" / "run.json"));
  EXPECT_EQ(a["label"], "aif -epistemic -memory -adapt");
  EXPECT_EQ(a["choices"]["ablate"], nlohmann::json({"epistemic", "memory"}));
  EXPECT_NE(slurp(dir_ / "a" / "config.yaml").find("adapt: false"), std::string::npos);
  const auto b = nlohmann::json::parse(slurp(dir_ / "b" / "run.json"));
  EXPECT_EQ(b["label"], "reactive -calibrate");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "c" / "run.json"))["label"], "mine");
  const CliResult r = run("report " + dir_.string() + " --no-plots --out " + (dir_ / "rep").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* label : {"| aif -epistemic -memory -adapt |", "| reactive -calibrate |", "| mine |"})
    EXPECT_NE(r.out.find(label), std::string::npos) << r.out;
}

}  // namespace

namespace {

// aif eval killed with SIGKILL mid-run, then restarted with --resume, ends with exactly the
// episodes of an uninterrupted run: none lost, none duplicated, no truncated line.
TEST_F(EvalCli, SigkillThenResumeEqualsAnUninterruptedRun) {
  const std::string cli = AIF_CLI_PATH;
  // Enough episodes that the sweep cannot end between two looks at its output (120 default-room
  // episodes took 0.3 s once the agent got faster, and the kill sometimes came too late).
  constexpr std::size_t kEpisodes = 400;
  auto args = [&](const fs::path& out) {
    return std::vector<std::string>{cli,       "eval", "--quiet", "--episodes",
                                    std::to_string(kEpisodes), "--scenes", "default", "--seed",
                                    "8",       "--jobs", "2",       "--out",   out.string()};
  };
  auto spawn = [](std::vector<std::string> a) {
    std::vector<char*> argv;
    for (std::string& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : pid_t{-1};
  };
  auto wait_for = [](pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
  };
  const pid_t whole = spawn(args(dir_ / "whole"));
  ASSERT_GT(whole, 0);
  ASSERT_EQ(wait_for(whole), 0);

  const fs::path cut = dir_ / "cut", lines = cut / "episodes.jsonl";
  const pid_t victim = spawn(args(cut));
  ASSERT_GT(victim, 0);
  // Kill it once some, but not all, episodes are written.
  bool killed = false;
  for (int tries = 0; tries < 20000 && !killed; ++tries) {
    const std::string text = fs::exists(lines) ? slurp(lines) : std::string();
    if (std::count(text.begin(), text.end(), '\n') >= 5) killed = ::kill(victim, SIGKILL) == 0;
    else ::usleep(1000);
  }
  const int status = wait_for(victim);
  ASSERT_TRUE(killed && WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  EXPECT_LT(outcome_lines(lines, true).size(), kEpisodes);  // a kill may leave a partial line

  std::vector<std::string> resume = args(cut);
  resume.push_back("--resume");
  const pid_t again = spawn(resume);
  ASSERT_GT(again, 0);
  ASSERT_EQ(wait_for(again), 0);
  const std::vector<std::string> resumed = outcome_lines(lines);
  EXPECT_EQ(resumed.size(), kEpisodes);
  // No duplicates.
  EXPECT_EQ(std::set<std::string>(resumed.begin(), resumed.end()).size(), kEpisodes);
  EXPECT_EQ(resumed, outcome_lines(dir_ / "whole" / "episodes.jsonl"));
}

}  // namespace
