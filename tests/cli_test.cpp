// The command line end to end: bad input of every kind gives one line on stderr naming what is
// wrong, exit status 2, and no output folder; good runs write their files.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/version.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using aif::testing::CliResult;
using aif::testing::file_names;
using aif::testing::slurp;

class Cli : public aif::testing::CliFixture {
 protected:
  Cli() : CliFixture("aif_cli_") {}
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
};

TEST_F(Cli, BadInputTable) {
  const std::string good_scene =
      "room: {width: 6.0, height: 6.0}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\nobstacles: []\n";
  const fs::path home_in_box = write(
      "home_in_box.yaml",
      "room: {width: 6.0, height: 6.0}\nhome: [2.0, 2.0]\nobject: [4.8, 4.8]\n"
      "obstacles:\n  - {center: [2.0, 2.0], size: [1.0, 1.0], height: 0.6}\n");
  const fs::path malformed = write("malformed.yaml", "plant: {a_v: [1, 2\n");
  const fs::path unknown = write("unknown.yaml", "plant:\n  a_vv: 0.9\n");
  const fs::path wrong_type = write("wrong_type.yaml", "sensing:\n  rays: many\n");
  const fs::path nan_value = write("nan.yaml", "world:\n  dt: .nan\n");
  const fs::path zero_dt = write("zero_dt.yaml", "world:\n  dt: 0\n");
  const fs::path object_out = write("object_out.yaml",
                                    "room: {width: 6.0, height: 6.0}\nhome: [0.8, 0.8]\n"
                                    "object: [7.0, 4.8]\n");
  write("good_scene.yaml", good_scene);
  // A wall of furniture across the whole room between home and the object.
  const fs::path walled_off = write(
      "walled_off.yaml",
      "room: {width: 6.0, height: 6.0}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n"
      "obstacles:\n  - {center: [3.0, 3.0], size: [9.0, 0.4], height: 0.6, yaw_deg: -45}\n");
  const fs::path touch_file = write("touch.yaml", "sensing:\n  touch_range: 9.0\n");
  const std::string room_head = "home: [0.8, 0.8]\nobject: [4.8, 4.8]\n";
  const fs::path huge_room = write(
      "huge_room.yaml", "room: {width: 1e12, height: 1e12}\n" + room_head + "obstacles: []\n");
  const fs::path huge_box = write("huge_box.yaml",
                                  "room: {width: 6, height: 6}\n" + room_head +
                                      "obstacles:\n  - {center: [3, 3], size: [1e12, 0.2]}\n");
  const fs::path spun_box = write(
      "spun_box.yaml", "room: {width: 6, height: 6}\n" + room_head +
                           "obstacles:\n  - {center: [2, 3], size: [1, 1], yaw_deg: 1e300}\n");
  std::string boxes = "room: {width: 6, height: 6}\n" + room_head + "obstacles:\n";
  for (int i = 0; i < 1001; ++i) boxes += "  - {center: [3, 3], size: [0.5, 0.5]}\n";
  const fs::path many_boxes = write("many_boxes.yaml", boxes);
  const fs::path not_a_run = dir_ / "not_a_run", notes = dir_ / "notes";
  fs::create_directories(not_a_run / "topdown.png");
  write("not_a_run/steps.csv", "step\n");
  fs::create_directories(notes);
  write("notes/notes.txt", "mine\n");
  write("afile", "x");
  const std::string out = (dir_ / "run").string();
  const std::string max_seed = "18446744073709551615", over_seed = "18446744073709551616";
  const std::string some_dir = dir_.string();  // a folder that exists (not an output)
  // For aif eval, aif report and aif scene random.
  fs::create_directories(dir_ / "empty");
  fs::create_directories(dir_ / "scenes");
  write("scenes/a.yaml", "room: {width: 6, height: 6}\nhome: [9, 9]\nobject: [3, 3]\n");
  for (const char* d : {"badrun1", "badrun2", "badrun3"}) fs::create_directories(dir_ / d);
  write("badrun1/run.json", "{\"label\": \"x\", \"episodes\": 2, \"scenes\": 5}\n");
  write("badrun2/run.json", "[1, 2]\n");
  write("badrun3/run.json", "{\"label\": \"x\", \"episodes\": -4}\n");
#ifdef AIF_WITH_RENDER
  // aif render short and small: no calibration, 320x180 (the rows with --width give their own).
  const std::string render_fast = "render --seed 3 --no-calibrate ";
  const std::string render_small = render_fast + "--width 320 --height 180 ";
  const std::string render_sized = render_fast + "--height 180 ";
  const std::string mp4 = (dir_ / "v.mp4").string(), frames = (dir_ / "frames").string();
#endif

  // A run or eval row without its own --out writes to `out`; an eval row without --episodes
  // runs 2 (few, were the bad input missed).
  struct Case {
    std::string args;
    std::string expect;    // substring of the one error line
    std::string env = "";  // before the command, for the shell (e.g. "PATH=/nonexistent")
  };
  const Case cases[] = {
      {"run --config " + (dir_ / "missing.yaml").string(), "missing.yaml"},
      {"run --config " + malformed.string(), "malformed YAML"},
      {"run --config " + unknown.string(), "plant.a_vv"},
      {"run --config " + wrong_type.string(), "sensing.rays"},
      {"run --config " + nan_value.string(), "world.dt"},
      {"run --config " + zero_dt.string(), "world.dt"},
      {"run --set plant.a_v=abc", "plant.a_v"},
      {"run --set no.such.key=1", "no.such.key"},
      {"run --set sensing.fov_deg=400", "sensing.fov_deg"},
      {"run --set sensing.rays=0", "sensing.rays"},
      {"run --set map.cells=0", "map.cells"},
      {"run --set robot.radius=-1", "robot.radius"},
      {"run --set voices.goal.weight=-2", "voices.goal.weight"},
      {"run --set plant.collision=teleport", "plant.collision"},
      {"run --set planner.voices=[goal,foo]", "planner.voices: unknown voice \"foo\""},
      {"run --set planner.voices=[goal,goal]", "planner.voices: voice \"goal\" listed twice"},
      {"run --set plant.a_v", "plant.a_v"},
      {"run --scene " + home_in_box.string(), "home"},
      {"run --scene " + object_out.string(), "object"},
      {"run --scene " + walled_off.string(), "cannot be reached"},
      {"run --scene " + (dir_ / "nope.yaml").string(), "nope.yaml"},
      {"run --max-steps -5", "max-steps"},
      {"run --seed banana", "seed"},
      {"run --no-such-flag", "no-such-flag"},
      {"config --set task.max_steps=1.5", "task.max_steps"},
      {"scene check " + (dir_ / "nope.yaml").string(), "nope.yaml"},
      {"bench --episodes 0", "--episodes: expected an integer >= 1, got 0"},
      {"bench --batch 0", "--batch: expected an integer in [1, 65536], got 0"},
      {"bench --batch 2 --threads 0", "--threads: expected an integer in [1, 256], got 0"},
      {"bench --batch 2 --batch-rays fresh", "--batch-rays"},
      {"bench --threads 2", "--threads requires --batch"},
      {"bench --rounds 2", "--rounds requires --batch"},
      {"bench --batch 2 --rounds 0", "--rounds: expected an integer in [1, 1000], got 0"},
      // Seeds: a negative, one above 2^64 - 1, a sign or an exponent, on every command with one.
      {"run --seed -1", "--seed: expected a whole number in [0, " + max_seed + "], got -1"},
      {"run --seed " + over_seed, "--seed: expected a whole number in [0, " + max_seed + "], got " + over_seed},
      {"run --seed +3", "--seed: expected a whole number"},
      {"eval --seed -1 --out " + out, "--seed: expected a whole number"},
      {"eval --seed " + over_seed + " --out " + out, "--seed: expected a whole number"},
      {"bench --seed -1", "--seed: expected a whole number"},
      {"bench --seed 1e3", "--seed: expected a whole number"},
      {"soak --seed " + over_seed, "--seed: expected a whole number"},
      {"scene random --seed -1 --out " + out + "/room.yaml", "--seed: expected a whole number"},
      {"scene random --seed " + over_seed, "--seed: expected a whole number"},
      // --max-steps: the config's range (task.max_steps) in every command, run like eval.
      {"run --max-steps 0", "--max-steps: task.max_steps: expected an integer in [1, 10000000], got 0"},
      {"run --max-steps 1e7", "--max-steps: task.max_steps: expected an integer in [1, 10000000], got 1e7"},
      {"run --max-steps ''", "--max-steps: expected an integer, got nothing"},
      {"eval --max-steps 0 --out " + out, "--max-steps: task.max_steps: expected an integer in [1, 10000000], got 0"},
      // Floating options: NaN, infinities and values out of range.
      {"report --clutter-bin nan " + some_dir, "--clutter-bin: expected a finite number in [0.005, 1], got nan"},
      {"report --clutter-bin 0 " + some_dir, "--clutter-bin: expected a number in [0.005, 1], got 0"},
      {"soak --max-growth nan", "--max-growth: expected a finite number > 0, got nan"},
      {"soak --max-growth inf", "--max-growth: expected a finite number > 0, got inf"},
      {"soak --max-growth -5", "--max-growth: expected a number > 0, got -5"},
      {"soak --max-growth 5%", "--max-growth: expected a number > 0, got 5%"},
      // Readable ranges: integers as integers, the value as typed, the option or --set to blame.
      {"eval --jobs 0 --out " + out, "--jobs: expected an integer in [1, 256], got 0"},
      {"eval --jobs 99999999999 --out " + out, "--jobs: expected an integer in [1, 256], got 99999999999"},
      {"soak --steps 0", "--steps: expected an integer >= 1, got 0"},
      {"soak --steps 99999999999999999999", "--steps: expected an integer in [1, 9223372036854775807]"},
      {"run --set task.max_steps=1e7", "--set task.max_steps: expected an integer in [1, 10000000], got 1e7"},
      {"run --set plant.a_v=[1,2,3]", "--set plant.a_v: expected a number in [0, 1.5], got [1,2,3]"},
      {"run --set sensing.touch_range=9.00", "--set sensing.touch_range: expected less than sensing.range (4), got 9.00"},
      {"run --set sensing.range=0.10", "--set sensing.range: expected more than sensing.touch_range (0.24), got 0.10"},
      {"run --set map.logodds_hit=0.00015", "--set map.logodds_hit: expected a multiple of 0.0001, got 0.00015"},
      {"run --set model.min.a_v=0.990", "--set model.min.a_v: expected at most model.initial.a_v (0.82), got 0.990"},
      {"run --set model.initial.a_v=1.40", "--set model.initial.a_v: expected a value in [model.min.a_v, model.max.a_v]"},
      {"run --config " + touch_file.string(), "touch.yaml: sensing.touch_range: expected less than sensing.range (4), got 9"},
      // Nothing to run.
      {"eval --episodes 0 --out " + out, "--episodes: expected an integer >= 1, got 0"},
#ifdef AIF_WITH_RENDER
      // The same in render and view (checked before the window or the EGL context).
      {"render --seed -1 --out " + out + "/v.mp4", "--seed: expected a whole number"},
      {"render --hold nan --out " + out + "/v.mp4", "--hold: expected a finite number in [0, 60], got nan"},
      {"render --hold 61 --out " + out + "/v.mp4", "--hold: expected a number in [0, 60], got 61"},
      {"render --max-steps 0 --out " + out + "/v.mp4", "--max-steps: task.max_steps: expected an integer in [1, 10000000]"},
      {"render --samples 9 --out " + out + "/v.mp4", "--samples: expected an integer in [0, 8], got 9"},
      {"view --seed " + over_seed, "--seed: expected a whole number"},
      {"view --screenshot " + out + "/v.png --frames 0", "--frames: expected an integer >= 1, got 0"},
      {"view --width 100", "--width: expected an integer in [320, 7680], got 100"},
      // Output names are checked before any work: the format the file is written in, not a folder.
      {"render --out " + out + "/v.avi", "--out " + out + "/v.avi: expected a file name ending in .mp4"},
      {"render --out " + out + "/v", "expected a file name ending in .mp4"},
      {"render --out " + some_dir, "--out " + some_dir + ": is a folder, not a file"},
      {"view --screenshot " + out + "/v.jpg", "--screenshot " + out + "/v.jpg: expected a file name ending in .png"},
      {"view --screenshot " + some_dir, "--screenshot " + some_dir + ": is a folder, not a file"},
#endif
      // Scene sizes and coordinates beyond docs/scenes.md "Limits", and too many boxes.
      {"scene check " + huge_room.string(), "huge_room.yaml: room.width: expected a length from"},
      {"run --scene " + huge_room.string(), "huge_room.yaml: room.width"},
      {"run --scene " + huge_box.string(), "huge_box.yaml: obstacles[0].size"},
      {"run --scene " + spun_box.string(), "spun_box.yaml: obstacles[0].yaw_deg"},
      {"scene check " + many_boxes.string(), "many_boxes.yaml: obstacles: 1001 boxes"},
      // An output folder that is not a run's (its own --out): refused before the episode.
      {"run --out " + not_a_run.string(), "not_a_run: holds the folder topdown.png, which is not"},
      {"run --out " + notes.string(), "notes: holds notes.txt, which is not a file aif run writes"},
      {"run --out " + (dir_ / "afile").string(), "afile: exists and is not a folder"},
      {"eval --episodes 1 --out " + notes.string(), "notes: holds notes.txt, which is not a file aif eval"},
      // aif eval: shards, controllers, scenes, random rooms and their families.
      {"eval --shard 0/2", "--shard"},
      {"eval --shard 3/2", "--shard"},
      {"eval --shard x", "--shard"},
      {"eval --controller foo", "--controller"},
      {"eval --ablate epistemic,bogus", "bogus"},
      {"eval --scenes " + (dir_ / "nowhere").string(), "--scenes"},
      {"eval --scenes " + (dir_ / "empty").string(), "no *.yaml"},
      {"eval --scenes " + (dir_ / "scenes").string(), "home"},
      {"eval --scenes random --clutter abc", "--clutter"},
      {"eval --clutter 0.2", "--scenes random"},
      {"eval --scenes random --clutter 0.3:0.1", "--clutter"},
      {"eval --scenes random --clutter 0.9", "clutter"},
      {"eval --scenes random --narrow-gap 0.2", "narrow_gap"},
      {"eval --scenes random --room-width 2.2 --room-height 2.2 --obstacles 30 --clutter 0.5 "
       "--min-separation 0.5", "no valid room"},
      {"eval --set voices.goal.weight=-1", "voices.goal.weight"},
      {"eval --jobs 0", "jobs"},
      {"eval --jobs 100000", "--jobs: expected an integer in [1, 256], got 100000"},
      {"eval --scenes random --clutter 0.4 --obstacles 8 --min-gap 0.7 --episodes 20 --seed 1",
       "--scenes random: episode "},
      {"eval --out " + (dir_ / "afile" / "out").string(), "cannot create the output folder"},
      {"eval --out /proc/self", "--out /proc/self: holds "},  // not an aif eval folder
      {"eval --episodes -3", "episodes"},
      {"eval --family divider", "--family: shapes procedural rooms; it needs --scenes random"},
      {"eval --scenes random --family zigzag --obstacles 3", "random_scene.obstacles: the zigzag family"},
      {"scene random --clutter 2 --out " + out, "clutter"},
      {"scene random --dead-ends 9 --out " + out, "dead_ends"},
      {"scene random --family maze --out " + out, "--family: random_scene.family: expected one of furnished|divider|"},
      {"scene random --family house --room-width 10 --out " + out, "the house family draws its own room size"},
      // aif report: folders that hold no run, or a run.json that is not one.
      {"report " + (dir_ / "empty").string() + " --out " + out, "no aif eval run"},
      {"report " + (dir_ / "nowhere").string() + " --out " + out, "not a folder"},
      {"report " + (dir_ / "badrun1").string() + " --out " + out, "badrun1/run.json: not an aif eval run.json (scenes"},
      {"report " + (dir_ / "badrun2").string() + " --out " + out, "badrun2/run.json: not an aif eval run.json (not an object"},
      {"report " + (dir_ / "badrun3").string() + " --out " + out, "badrun3/run.json: not an aif eval run.json (episodes"},
#ifdef AIF_WITH_RENDER
      // aif render: frames, output places, camera, size, overlays, map, and no ffmpeg.
      {render_small + "--frames 0 --out " + mp4, "--frames: expected an integer >= 1, got 0"},
      {render_small + "--frames -3 --frames-dir " + frames, "--frames: expected an integer >= 1, got -3"},
      {render_small + "--out /proc/x/y.mp4", "--out /proc/x/y.mp4"},
      {render_small + "--frames-dir /proc/x/frames", "--frames-dir /proc/x/frames"},
      {render_small + "--frames-dir " + (dir_ / "afile").string(), "not a folder"},
      {render_small + "--out " + mp4 + " --camera side", "--camera side"},
      {render_sized + "--out " + mp4 + " --width 321", "even"},
      {render_sized + "--out " + mp4 + " --width 10", "--width: expected an integer in [64, 7680], got 10"},
      {render_small + "--out " + mp4 + " --overlays rays,lasers", "--overlays rays,lasers"},
      {render_small + "--out " + mp4 + " --overlays ''", "--overlays"},
      {render_small + "--out " + mp4 + " --map heat", "--map heat"},
      {render_small + "--out " + mp4, "ffmpeg", "PATH=/nonexistent"},
      {render_small + "--out " + dir_.string(), "is a folder"},
      {render_small, "--out"},
#endif
  };
  // What the scratch folder holds before the rows run; no row may add to it.
  std::vector<std::string> before = file_names(dir_);
  std::erase_if(before, [](const std::string& n) { return n == "stdout" || n == "stderr"; });
  for (const Case& c : cases) {
    std::string args = c.args;
    const bool is_eval = args.rfind("eval", 0) == 0;
    if ((args.rfind("run", 0) == 0 || is_eval) && args.find("--out") == std::string::npos) args += " --out " + out;
    if (is_eval && args.find("--episodes") == std::string::npos) args += " --episodes 2";
    const std::string shown = (c.env.empty() ? "" : c.env + " ") + args;
    const CliResult r = run(args, c.env);
    EXPECT_EQ(r.status, 2) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << shown << "\n" << r.err;
    // Exactly one line, "aif: <where>: <what>" (docs/outputs.md), short enough to read.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << shown << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("aif: ", 0), 0u) << shown << "\n" << r.err;
    EXPECT_LT(r.err.size(), 240u) << shown << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << shown << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << shown << ": wrote output despite bad input";
    std::vector<std::string> now = file_names(dir_);
    std::erase_if(now, [](const std::string& n) { return n == "stdout" || n == "stderr"; });
    EXPECT_EQ(now, before) << shown << ": output left in the scratch folder";
    // What a failed row left is removed, so that the rows after it are checked on their own.
    for (const std::string& name : now)
      if (!std::binary_search(before.begin(), before.end(), name)) fs::remove_all(dir_ / name);
  }
  EXPECT_FALSE(fs::exists(dir_ / "afile" / "out"));
  EXPECT_FALSE(fs::exists("/proc/self/run.json"));
  // The folders of the rows with their own --out are as they were, with nothing beside them.
  EXPECT_EQ(file_names(not_a_run), (std::vector<std::string>{"steps.csv", "topdown.png"}));
  EXPECT_EQ(file_names(notes), std::vector<std::string>{"notes.txt"});
  for (const std::string& name : file_names(dir_))
    EXPECT_EQ(name.find(".aif-tmp-"), std::string::npos) << name;
}

TEST_F(Cli, UnwritableOutputFolder) {
  const fs::path blocker = write("a_file", "x");
  const CliResult r = run("run --quiet --out " + (blocker / "sub").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST_F(Cli, RunWritesEveryOutput) {
  const fs::path out = dir_ / "run";
  const CliResult r = run("run --seed 2 --max-steps 40 --log-candidates --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("step_cap after 40 steps"), std::string::npos) << r.out;
  for (const char* f : {"steps.csv", "candidates.csv", "summary.json", "map.pgm", "map.yaml",
                        "uncertainty.pgm", "visits.pgm"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["reason"], "step_cap");
  EXPECT_EQ(j["steps"], 40);
  for (const char* k : {"success", "reason", "steps", "sim_time_s", "pickup_step", "home_step",
                        "path_length_m", "blocked_steps", "escapes", "grasp_attempts", "seed",
                        "wall_time_s", "steps_per_second", "plant", "model_initial",
                        "model_calibrated", "model_final", "map", "aif_version", "aif_commit"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["aif_version"], aif::version());
  EXPECT_EQ(j["aif_commit"], aif::source_commit());
  EXPECT_TRUE(j["map"].contains("precision"));
  EXPECT_TRUE(j["map"].contains("recall"));
  // 40 data rows and a header.
  const std::string steps = slurp(out / "steps.csv");
  EXPECT_EQ(std::count(steps.begin(), steps.end(), '\n'), 41);
  const std::string pgm = slurp(out / "map.pgm");
  EXPECT_EQ(pgm.rfind("P5\n72 72\n255\n", 0), 0u);
  EXPECT_EQ(pgm.size(), std::string("P5\n72 72\n255\n").size() + 72u * 72u);
}

// `aif --version` names the version and the commit the build was made from (40 hex digits,
// perhaps "-dirty"; "unknown" outside a git checkout), as summary.json and run.json do.
TEST_F(Cli, VersionNamesTheSourceCommit) {
  const CliResult r = run("--version");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, std::string("aif ") + aif::version() + " (commit " + aif::source_commit() + ")\n");
  const std::string commit = aif::source_commit();
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}(-dirty)?"))) << commit;
  EXPECT_FALSE(std::string(aif::version()).empty());
}

// A shard that holds none of the run's episodes (more shards than episodes) is not bad input:
// one line says so, nothing is written, exit 0; the other shards hold the whole run.
TEST_F(Cli, EmptyShardSaysSoAndWritesNothing) {
  const fs::path out = dir_ / "shard";
  const CliResult r = run("eval --episodes 3 --shard 5/8 --max-steps 1 --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "aif: warning: --shard 5/8: holds none of the run's 3 episodes; nothing to run or report\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  // Shard 3 of 8 holds episode 2.
  const CliResult last = run("eval --quiet --episodes 3 --shard 3/8 --max-steps 1 --no-calibrate --out " + out.string());
  EXPECT_EQ(last.status, 0) << last.err;
  const auto id = nlohmann::json::parse(slurp(out / "run.json"));
  EXPECT_EQ(id["aif_version"], aif::version());
  EXPECT_EQ(id["aif_commit"], aif::source_commit());
}

// aif soak with stderr in a file: plain progress lines at the start, every AIF_PROGRESS_SECONDS
// and at the end; the result on stdout; --quiet: the result alone.
TEST_F(Cli, SoakProgressInALogIsPlainLines) {
  // The memory check is not what this test is about: 300 steps are too few for a steady
  // resident size (under ASan it grows 9%), so its threshold is set out of the way.
  const std::string args =
      "soak --steps 300 --max-growth 1000 --set calibration.enabled=false --set task.max_steps=100 ";
  const CliResult r = run(args, "AIF_PROGRESS_SECONDS=0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(aif::testing::plain_progress(r.err, "aif soak", 100)) << "a line per step with the interval 0";
  EXPECT_NE(r.err.find("aif soak: steps 300/300 (100%) in "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("steps 300 in "), std::string::npos) << r.out;
  const CliResult q = run(args + "--quiet --json");
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(q.err, "");
  EXPECT_EQ(nlohmann::json::parse(q.out)["steps"], 300);
  // A bad interval is a warning (the first line), and the default interval is used.
  for (const std::string bad : {"abc", "-1", "nan", "1e9"}) {
    const CliResult w = run(args, "AIF_PROGRESS_SECONDS=" + bad);
    ASSERT_EQ(w.status, 0) << w.err;
    const std::string first = w.err.substr(0, w.err.find('\n') + 1);
    EXPECT_EQ(first, "aif: warning: AIF_PROGRESS_SECONDS=" + bad + ": expected a number of seconds in [0, 3600]; using 5\n");
    EXPECT_TRUE(aif::testing::plain_progress(w.err.substr(first.size()), "aif soak", 2)) << bad;
  }
}

// A run into the folder of an earlier one replaces it whole: no candidates.csv of the first run
// beside the second's summary, no temporary folder left beside it.
TEST_F(Cli, RunReplacesAnEarlierRunWhole) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run("run --quiet --seed 1 --max-steps 5 --log-candidates --out " + out.string()).status, 0);
  ASSERT_TRUE(fs::exists(out / "candidates.csv"));
  const CliResult again = run("run --quiet --seed 2 --max-steps 7 --out " + out.string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(file_names(out), (std::vector<std::string>{"config.yaml", "map.pgm", "map.yaml", "scene.yaml",
                                                       "steps.csv", "summary.json", "topdown.png", "topdown.svg",
                                                       "uncertainty.pgm", "visits.pgm"}));
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["seed"], 2);
  EXPECT_EQ(j["steps"], 7);
  for (const std::string& name : file_names(dir_))
    EXPECT_EQ(name.find(".aif-"), std::string::npos) << "left beside the output: " << name;
  // A missing parent is made, and a path through a symbolic link replaces the folder it names.
  fs::create_directory_symlink(out, dir_ / "link");
  ASSERT_EQ(run("run --quiet --max-steps 3 --log-candidates --out " + (dir_ / "link").string()).status, 0);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_TRUE(fs::exists(out / "candidates.csv"));
  ASSERT_EQ(run("run --quiet --max-steps 3 --out " + (dir_ / "a" / "b" / "run").string()).status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "b" / "run" / "summary.json"));
}

// A small tmpfs as a full disk (Linux, as root; skipped otherwise). A full disk is a failure of
// the system, not bad input: one line, exit status 1, and nothing of the run left behind (an
// earlier run in the folder stays as it was).
class FullDisk : public aif::testing::CliFixture {
 protected:
  FullDisk() : CliFixture("aif_full_disk_") {}
  void SetUp() override {
    // A test that died with its disk mounted left it behind: unmounted first.
    if (::geteuid() == 0) {
      const fs::path stale = aif::testing::scratch_dir("aif_full_disk_") / "disk";
      ::umount2(stale.c_str(), MNT_DETACH);
    }
    CliFixture::SetUp();
    disk_ = dir_ / "disk";
    fs::create_directories(disk_);
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
    // Room for a run's files (about 200 kB) and more, filled up by the tests.
    if (::mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=2m") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk_.c_str(), MNT_DETACH);
    CliFixture::TearDown();
  }
  // Fills the disk but for about `keep` bytes.
  void fill(size_t keep) {
    std::ofstream f(disk_ / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (f.write(block.data(), static_cast<std::streamsize>(block.size())) && f.flush()) {}
    f.close();
    fs::resize_file(disk_ / "filler", fs::file_size(disk_ / "filler") - keep);
  }
  void expect_failure(const CliResult& r, const std::string& args) {
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  fs::path disk_;
  bool mounted_ = false;
};

TEST_F(FullDisk, RunExitsOneAndLeavesNothing) {
  const fs::path out = disk_ / "run";
  const std::string args = "run --quiet --max-steps 40 --out " + out.string();
  ASSERT_EQ(run(args).status, 0);  // there is room for one run
  const std::string summary = slurp(out / "summary.json");
  fill(16 * 1024);  // not for a second one
  const CliResult r = run("run --quiet --seed 1 --max-steps 40 --out " + out.string());
  expect_failure(r, args);
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;  // the folder, not the temporary one
  EXPECT_EQ(slurp(out / "summary.json"), summary);                   // the earlier run, untouched
  EXPECT_EQ(file_names(disk_), (std::vector<std::string>{"filler", "run"}));
  const CliResult fresh = run("run --quiet --max-steps 40 --out " + (disk_ / "new").string());
  expect_failure(fresh, "run into a new folder");
  EXPECT_EQ(file_names(disk_), (std::vector<std::string>{"filler", "run"}));
}

TEST_F(FullDisk, EvalExitsOne) {
  fill(8 * 1024);  // run.json fits, config.yaml (18 kB) does not
  const fs::path out = disk_ / "eval";
  const CliResult r = run("eval --episodes 2 --max-steps 20 --quiet --out " + out.string());
  expect_failure(r, "eval");
  EXPECT_FALSE(fs::exists(out));  // a new run that wrote no episode takes its files away
}

TEST_F(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "run", "config", "scene", "bench"}) {
    const CliResult r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

// aif bench: steps and episodes per second, and the shares of a step, the planner's split into
// its rollouts and its voices (the navigator's goal voice holds its field's searches).
TEST_F(Cli, BenchSplitsThePlannerIntoRolloutsAndVoices) {
  const CliResult r = run("bench --preset navigator --episodes 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::ordered_json::parse(r.out);  // in the printed order
  EXPECT_EQ(j["episodes"], 2);
  // The steps over the time the steps took, and the 2 episodes over the same time.
  EXPECT_NEAR(j["episodes_per_second"].get<double>() * j["steps"].get<double>(),
              2.0 * j["steps_per_second"].get<double>(), 1e-9 * j["steps_per_second"].get<double>());
  std::vector<std::string> parts;
  double inside = 0.0;
  for (const auto& [name, share] : j["planner_shares"].items()) {
    parts.push_back(name);
    inside += share.get<double>();
  }
  EXPECT_EQ(parts, (std::vector<std::string>{"rollouts", "goal", "safety", "epistemic", "efficiency",
                                             "memory", "rest"}));
  // The planner's parts add up to the planner's share (rest is what is left, not below 0).
  EXPECT_NEAR(inside, j["shares"]["planner"].get<double>(), 1e-12);
  const CliResult text = run("bench --episodes 1");
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* row : {"episodes/s", "\n  planner ", "\n    rollouts ", "\n    goal ", "\n    rest "})
    EXPECT_NE(text.out.find(row), std::string::npos) << row << " in " << text.out;
}

// aif bench --batch: alternating rounds (one speed-up per round, the median reported) and the
// memory per slot in the JSON.
TEST_F(Cli, BatchBenchAlternatesRoundsAndReportsMemoryPerSlot) {
  const CliResult r = run("bench --batch 2 --threads 2 --batch-steps 15 --rounds 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rounds"], 3);
  ASSERT_EQ(j["speedups"].size(), 3u);
  std::vector<double> s = j["speedups"].get<std::vector<double>>();
  std::sort(s.begin(), s.end());
  EXPECT_EQ(j["speedup"].get<double>(), s[1]);  // the median round
  EXPECT_EQ(j["steps"], 30);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_TRUE(j["heap_bytes_per_slot"].is_null()) << "a sanitizer's allocator: glibc cannot tell";
#else
  EXPECT_GT(j["heap_bytes_per_slot"].get<double>(), 10000.0);  // an episode is far more than its buffers
#endif
  EXPECT_GT(j["buffer_bytes_per_slot"].get<double>(), 0.0);
  const CliResult text = run("bench --batch 2 --batch-steps 5 --rounds 2");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("rounds            2"), std::string::npos) << text.out;
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_NE(text.out.find("heap not measured"), std::string::npos) << text.out;
#else
  EXPECT_NE(text.out.find("KiB heap"), std::string::npos) << text.out;
#endif
}

TEST_F(Cli, ConfigAndSceneRoundTripThroughTheCli) {
  const CliResult c = run("config --set voices.goal.weight=1.5");
  ASSERT_EQ(c.status, 0) << c.err;
  const fs::path cfg = write("printed.yaml", c.out);
  const CliResult again = run("config --config " + cfg.string());
  EXPECT_EQ(again.out, c.out);
  EXPECT_NE(c.out.find("weight: 1.5"), std::string::npos);
  const CliResult s = run("scene default");
  ASSERT_EQ(s.status, 0);
  const fs::path scene = write("default.yaml", s.out);
  EXPECT_EQ(run("scene check " + scene.string()).status, 0);
}

}  // namespace
