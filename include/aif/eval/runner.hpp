// Running many episodes (`aif eval`): which scene and seed episode i gets, sharding, parallel
// workers, and the run folder (run.json, config.yaml, episodes.jsonl, summary.json).
//
// Determinism: episode i's seed, and for random scenes its room, are derived from the run seed
// and i alone, and every aggregate is computed over the episodes sorted by index, so results do
// not depend on --jobs, on sharding or on resuming (only wall_time_s and "timing" do).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config.hpp"
#include "aif/eval/metrics.hpp"
#include "aif/scene.hpp"
#include "aif/suite.hpp"

namespace aif::eval {

// A 53-bit seed (exact in a double, so JSON tools keep it) from a run seed, an index and a
// stream; different streams give unrelated seeds for one index.
uint64_t derive_seed(uint64_t base, uint64_t index, uint64_t stream);
uint64_t episode_seed(uint64_t run_seed, int index);
uint64_t scene_seed(uint64_t run_seed, int index);

struct SceneSet {
  enum class Kind { kDefault, kRandom, kFiles, kSuite };
  Kind kind = Kind::kDefault;
  std::string spec = "default";    // "default", "random", the folder or the suite as given
  std::vector<std::string> names;  // kFiles: file names, sorted
  std::vector<std::string> digests;  // kFiles: FNV-1a 64 of each file's bytes (hex)
  std::vector<Scene> scenes;       // kFiles: loaded and validated; episode i runs i mod size
  std::vector<double> coverage;    // kFiles / kDefault / kSuite: floor_coverage per scene
  Suite suite;                     // kSuite: its scenes, and episode i is suite.episodes[i]
};

// "default" | "random" | a folder of *.yaml / *.yml scene files. Every file is validated
// against the config first; random rooms take their knobs from config.random_scene. Throws
// InputError.
SceneSet load_scene_set(const std::string& spec, const Config& config);
// A frozen suite (include/aif/suite.hpp), only `families` of it when not empty.
SceneSet load_suite_set(const std::string& suite, const std::vector<std::string>& families,
                        const Config& config);

// The family an episode of the set belongs to, as episodes.jsonl names it: the suite's family,
// random_scene.family for random rooms, "default" for the default room, "files" for a folder.
std::string episode_family(const SceneSet& set, const Config& config, int index);

// Worker threads at most (--jobs).
inline constexpr int kMaxJobs = 256;

// Episode i belongs to shard (i mod count) + 1.
struct Shard {
  int index = 1;
  int count = 1;
  bool contains(int episode) const { return episode % count == index - 1; }
};
Shard parse_shard(const std::string& text);  // "K/N", 1 <= K <= N; throws InputError

struct EvalSpec {
  Config config;       // controller, ablations and --set already applied, validated
  SceneSet scenes;
  int episodes = 100;
  uint64_t seed = 0;
  Shard shard;
  std::string label;               // how tables name the run ("aif", "aif -epistemic", ...)
  nlohmann::ordered_json choices;  // the command-line choices, recorded in run.json
  std::string config_path;         // --config as typed ("" without), for run.json's "paths"
};

// What run.json holds: label, the build (aif_version, aif_commit), choices, scenes ("default",
// "random", the folder's own name or "suite <name>"; for a folder also every file's name and
// FNV-1a 64 digest of its bytes, for random rooms the generator's knobs, for a suite its name,
// families and the digests of its manifest and scene files), seed, episodes, shard and a digest
// of the whole effective config. Last, "paths": the scene folder and config file as typed. The
// build and the paths are for the reader only (see comparable_identity): a run resumed or
// sharded across builds is one run. Two folders with equal identities but for the shard are
// shards of one run; edited scene files make another run, the same files reached by another
// path do not.
nlohmann::ordered_json run_identity(const EvalSpec& spec);
// The identity as compared (for --resume and by aif report): without "paths" and the build.
nlohmann::json comparable_identity(nlohmann::json identity);
std::string config_digest(const Config& config);

// Draws the room of each of these episodes (random scenes; nothing to do otherwise). Throws
// InputError "--scenes random: episode I: random scene: seed S: no valid room ..." for the first
// episode whose knobs give no room, so a run fails before it writes anything.
void validate_room_seeds(const EvalSpec& spec, const std::vector<int>& episodes);

// Episodes of the spec's shard, ascending.
std::vector<int> shard_episodes(const EvalSpec& spec);

// Scene, seed and metrics of episode `index` (wall time included).
EpisodeMetrics run_episode(const EvalSpec& spec, int index);
// The scene episode `index` runs in (and its floor coverage).
Scene episode_scene(const EvalSpec& spec, int index, double* coverage = nullptr);

struct Progress {
  int total = 0;      // episodes of this shard
  int done = 0;       // finished, including those found on --resume
  int resumed = 0;    // found on --resume
  int successes = 0;
  double elapsed_s = 0.0;  // since this invocation started
  bool finished = false;   // the last call: every worker has stopped
};

struct EvalOptions {
  std::string out;
  int jobs = 1;  // 1 to 256 worker threads
  bool resume = false;
  std::function<void(const Progress&)> progress;  // called at the start, ~5 times a second and at the end
  // One-line warnings (the folder cannot be locked, fewer threads than asked); default: stderr.
  std::function<void(const std::string&)> warn;
};

// Takes the folder's writer lock on the open episodes.jsonl `fd`: InputError when another aif
// eval holds it; a warning through options.warn, and on without the lock, when the lock itself
// fails (a filesystem without flock).
void lock_run_file(int fd, const std::string& path, const EvalOptions& options);

// Runs the spec's shard into options.out and returns its summary (also in summary.json).
// episodes.jsonl gets one line per episode as it finishes, each written whole and flushed, so
// a killed run leaves complete lines only; --resume keeps them (cutting off a trailing partial
// line) and runs the rest. Throws InputError on bad input (an episode's room that cannot be
// drawn included), before writing anything.
nlohmann::ordered_json run_eval(const EvalSpec& spec, const EvalOptions& options);

// The complete lines of an episodes.jsonl (a missing file has none); `truncate_partial` also
// cuts a trailing partial line off the file. Throws InputError on a malformed complete line.
std::vector<EpisodeMetrics> read_episodes(const std::string& path, bool truncate_partial = false);

}  // namespace aif::eval
