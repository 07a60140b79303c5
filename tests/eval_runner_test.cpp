// aif eval's engine: results do not depend on --jobs; shards 1/N..N/N together are the
// unsharded run; --resume keeps finished episodes (and a killed run's partial line is cut off);
// folders of another run are refused; report merges shards back into the run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/eval/report.hpp"
#include "aif/eval/runner.hpp"
#include "aif/files.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene_io.hpp"
#include "cli_fixture.hpp"

namespace aif::eval {
namespace {

namespace fs = std::filesystem;

using aif::testing::error_of;
using aif::testing::slurp;

// Episode lines without wall time, sorted by index.
std::vector<std::string> outcomes(std::vector<EpisodeMetrics> eps) {
  std::sort(eps.begin(), eps.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  std::vector<std::string> out;
  for (EpisodeMetrics m : eps) {
    m.wall_time_s = 0.0;
    out.push_back(metrics_to_json(m).dump());
  }
  return out;
}

nlohmann::ordered_json without_timing(nlohmann::ordered_json s) {
  s.erase("timing");
  s["run"].erase("shard");
  return s;
}

class EvalRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aif_eval_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    spec_.config.task.max_steps = 1500;
    spec_.scenes = load_scene_set("random", spec_.config);
    spec_.episodes = 9;
    spec_.seed = 42;
    spec_.label = "test";
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::ordered_json run(const std::string& name, int jobs, Shard shard = {}, bool resume = false) {
    EvalSpec s = spec_;
    s.shard = shard;
    EvalOptions o;
    o.out = (dir_ / name).string();
    o.jobs = jobs;
    o.resume = resume;
    return run_eval(s, o);
  }
  std::vector<EpisodeMetrics> episodes(const std::string& name) {
    return read_episodes((dir_ / name / "episodes.jsonl").string());
  }

  fs::path dir_;
  EvalSpec spec_;
};

TEST_F(EvalRunner, SeedsComeFromTheRunSeedAndTheIndexAlone) {
  // Resumed runs and shards rely on these never changing: the values every build has given.
  EXPECT_EQ(episode_seed(42, 0), 1091674724617541ull);
  EXPECT_EQ(episode_seed(42, 3), 7108008020616546ull);
  EXPECT_EQ(scene_seed(42, 3), 3197358627795450ull);
  EXPECT_NE(episode_seed(42, 3), episode_seed(42, 4));
  EXPECT_NE(episode_seed(42, 3), episode_seed(43, 3));
  EXPECT_NE(episode_seed(42, 3), scene_seed(42, 3));
  EXPECT_LT(episode_seed(~0ull, 1000000), 1ull << 53);
  EXPECT_EQ(parse_shard("2/8").index, 2);
  EXPECT_EQ(parse_shard("2/8").count, 8);
  for (const char* bad : {"0/2", "3/2", "2", "a/b", "1/0", "1/2x", "/2", "-1/2"})
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
}

TEST_F(EvalRunner, ResultsDoNotDependOnJobsOrSharding) {
  const auto one = run("jobs1", 1);
  const auto two = run("jobs2", 2);
  EXPECT_EQ(outcomes(episodes("jobs1")), outcomes(episodes("jobs2")));
  EXPECT_EQ(without_timing(one).dump(), without_timing(two).dump());
  EXPECT_EQ(one["episodes"].get<int>(), 9);

  std::vector<EpisodeMetrics> merged;
  std::set<int> seen;
  for (int k = 1; k <= 4; ++k) {
    const std::string name = "shard" + std::to_string(k);
    run(name, 2, Shard{k, 4});
    for (const EpisodeMetrics& m : episodes(name)) {
      EXPECT_EQ(m.index % 4, k - 1);
      EXPECT_TRUE(seen.insert(m.index).second);
      merged.push_back(m);
    }
  }
  EXPECT_EQ(outcomes(merged), outcomes(episodes("jobs1")));

  // aif report merges the four shard folders back into one run equal to the unsharded one.
  const auto groups = load_runs({(dir_ / "shard1").string(), (dir_ / "shard2").string(),
                                 (dir_ / "shard3").string(), (dir_ / "shard4").string()});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].folders.size(), 4u);
  EXPECT_EQ(outcomes(groups[0].episodes), outcomes(episodes("jobs1")));
  auto merged_summary = group_summary(groups[0]);
  EXPECT_EQ(without_timing(merged_summary).dump(), without_timing(one).dump());
  // Found below one folder, the unsharded runs and the shards are all pieces of one run: the
  // copies agree, so they merge without conflict.
  const auto all = load_runs({dir_.string()});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].folders.size(), 6u);
  EXPECT_EQ(all[0].duplicates, 18);
  EXPECT_TRUE(all[0].conflicts.empty());
  EXPECT_EQ(outcomes(all[0].episodes), outcomes(episodes("jobs1")));
}

TEST_F(EvalRunner, ResumeSkipsFinishedEpisodesAndCutsAPartialLine) {
  run("full", 2);
  const std::string full = slurp(dir_ / "full" / "episodes.jsonl");
  // A run killed after three episodes, in the middle of writing the fourth line.
  fs::create_directories(dir_ / "killed");
  fs::copy_file(dir_ / "full" / "run.json", dir_ / "killed" / "run.json");
  std::vector<std::string> lines;
  std::stringstream ss(full);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 9u);
  std::string partial = lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n" + lines[3].substr(0, 40);
  std::ofstream(dir_ / "killed" / "episodes.jsonl", std::ios::binary) << partial;
  // Without --resume the folder is refused, untouched.
  EXPECT_THROW(run("killed", 2), InputError);
  EXPECT_EQ(slurp(dir_ / "killed" / "episodes.jsonl"), partial);

  const auto s = run("killed", 2, {}, true);
  const std::string after = slurp(dir_ / "killed" / "episodes.jsonl");
  // The three finished lines are kept byte for byte (their wall times too: not rerun) ...
  EXPECT_EQ(after.substr(0, lines[0].size() + lines[1].size() + lines[2].size() + 3),
            lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n");
  // ... the fragment is gone, and the rest ran: the same episodes as the uninterrupted run.
  EXPECT_EQ(outcomes(episodes("killed")), outcomes(episodes("full")));
  EXPECT_EQ(s["episodes"].get<int>(), 9);
  // Resuming a finished run runs nothing and changes no line.
  run("killed", 2, {}, true);
  EXPECT_EQ(slurp(dir_ / "killed" / "episodes.jsonl"), after);
}

TEST_F(EvalRunner, ResumeRefusesAnotherRun) {
  run("a", 2);
  const std::string before = slurp(dir_ / "a" / "episodes.jsonl");
  spec_.seed = 43;
  EXPECT_THROW(run("a", 2, {}, true), InputError);
  spec_.seed = 42;
  EXPECT_THROW(run("a", 2, Shard{1, 2}, true), InputError);
  spec_.config.voices.memory.enabled = false;
  EXPECT_THROW(run("a", 2, {}, true), InputError);
  EXPECT_EQ(slurp(dir_ / "a" / "episodes.jsonl"), before);
}

TEST_F(EvalRunner, OneWriterPerFolder) {
  run("a", 2);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "summary.json"));
  // Another process appending to the folder holds its lock: a second run must not join it.
  const int fd = ::open((dir_ / "a" / "episodes.jsonl").c_str(), O_WRONLY | O_APPEND);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  EXPECT_THROW(run("a", 2, {}, true), InputError);
  ::close(fd);
  run("a", 2, {}, true);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "summary.json"));
}

TEST_F(EvalRunner, EveryRoomOfTheShardIsDrawnBeforeAnythingIsWritten) {
  // Knobs under which the first rooms can be drawn but a later one cannot.
  spec_.config.random_scene.clutter = 0.4;
  spec_.config.random_scene.obstacles = 8;
  spec_.config.random_scene.min_gap = 0.7;
  spec_.episodes = 20;
  spec_.seed = 1;
  EXPECT_NO_THROW(validate_room_seeds(spec_, {0}));
  for (int jobs : {1, 2}) {
    const std::string message = error_of([&] { run("bad", jobs); });
    EXPECT_EQ(message.rfind("--scenes random: episode ", 0), 0u) << message;
    EXPECT_NE(message.find(": random scene: seed "), std::string::npos) << message;
    EXPECT_NE(message.find("no valid room"), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << "wrote output before refusing (jobs " << jobs << ")";
  }
  // A shard without the bad episode runs.
  const std::string message = error_of([&] { validate_room_seeds(spec_, shard_episodes(spec_)); });
  const int bad = std::stoi(message.substr(std::string("--scenes random: episode ").size()));
  EXPECT_GT(bad, 0);
  spec_.episodes = bad;
  EXPECT_NO_THROW(validate_room_seeds(spec_, shard_episodes(spec_)));
}

TEST_F(EvalRunner, ResumeTakesTheLockBeforeReadingTheEpisodes) {
  run("a", 2);
  // A corrupt line appended by a run still holding the lock: the lock is what is reported; the
  // content is read only once this run holds the lock itself.
  std::ofstream(dir_ / "a" / "episodes.jsonl", std::ios::app) << "{corrupt\n";
  const int fd = ::open((dir_ / "a" / "episodes.jsonl").c_str(), O_WRONLY | O_APPEND);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string message = error_of([&] { run("a", 2, {}, true); });
  EXPECT_NE(message.find("another aif eval is writing"), std::string::npos) << message;
  ::close(fd);
  EXPECT_THROW(run("a", 2, {}, true), InputError);  // now the corrupt line
}

TEST_F(EvalRunner, ALockThatCannotBeTakenIsAWarningNotSilence) {
  std::vector<std::string> warnings;
  EvalOptions o;
  o.out = "x";
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  EXPECT_NO_THROW(lock_run_file(-1, "x/episodes.jsonl", o));  // flock fails (EBADF)
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("x/episodes.jsonl: cannot lock (", 0), 0u) << warnings[0];
  EXPECT_EQ(warnings[0].find('\n'), std::string::npos);
}

TEST_F(EvalRunner, JobsAreCapped) {
  EXPECT_THROW(run("j", 0), InputError);
  EXPECT_THROW(run("j", 257), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "j"));
}

TEST_F(EvalRunner, SceneFilesAreKnownByTheirContentsNotTheirPath) {
  const fs::path rooms = dir_ / "rooms";
  fs::create_directories(rooms);
  Scene two = default_scene();
  two.obstacles.pop_back();
  std::ofstream(rooms / "a.yaml") << scene_to_yaml(default_scene());
  std::ofstream(rooms / "b.yaml") << scene_to_yaml(two);
  spec_.episodes = 2;
  spec_.config.task.max_steps = 200;
  auto with_scenes = [&](const std::string& path) {
    spec_.scenes = load_scene_set(path, spec_.config);
  };
  with_scenes(rooms.string());
  run("abs", 2);
  const auto id = nlohmann::json::parse(slurp(dir_ / "abs" / "run.json"));
  EXPECT_EQ(id["scenes"], "rooms");
  EXPECT_EQ(id["paths"]["scenes"], rooms.string());
  ASSERT_EQ(id["scene_files"].size(), 2u);
  EXPECT_EQ(id["scene_files"][0]["name"], "a.yaml");
  EXPECT_EQ(id["scene_files"][0]["fnv1a64"], fnv1a64_hex(slurp(rooms / "a.yaml")));
  // The same files by another path: the same run (resumes, merges).
  with_scenes(rooms.string() + "/");
  EXPECT_NO_THROW(run("abs", 2, {}, true));
  with_scenes(fs::relative(rooms).string());
  run("rel", 2);
  const auto groups = load_runs({(dir_ / "abs").string(), (dir_ / "rel").string()});
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_TRUE(groups[0].conflicts.empty());
  // An edited file: another run, refused by --resume and kept apart by the report.
  Scene edited = default_scene();
  edited.obstacles[0].center[0] += 0.1;
  std::ofstream(rooms / "a.yaml") << scene_to_yaml(edited);
  with_scenes(rooms.string());
  const std::string message = error_of([&] { run("abs", 2, {}, true); });
  EXPECT_NE(message.find("scene_files differs"), std::string::npos) << message;
  run("edited", 2);
  EXPECT_EQ(load_runs({(dir_ / "abs").string(), (dir_ / "edited").string()}).size(), 2u);
}

TEST_F(EvalRunner, EpisodesReproduceFromTheirRecordedSeeds) {
  // The line's scene_seed and seed are all it takes to run the episode again by hand.
  const EpisodeMetrics m = run_episode(spec_, 5);
  EXPECT_EQ(m.scene_seed, scene_seed(42, 5));
  EXPECT_EQ(m.seed, episode_seed(42, 5));
  const Scene s = random_scene(spec_.config, m.scene_seed).scene;
  Episode e(spec_.config, s, m.seed);
  e.run();
  EXPECT_EQ(e.summary().steps, m.steps);
  EXPECT_EQ(e.summary().path_length_m, m.path_length_m);
  EXPECT_GT(m.oracle_length_m, 0.0);
  EXPECT_GT(m.clutter, 0.05);
}

}  // namespace
}  // namespace aif::eval
