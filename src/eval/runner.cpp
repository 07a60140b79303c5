// `aif eval`'s engine: scenes and seeds per episode, sharding, worker threads, the run folder.
#include "aif/eval/runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "aif/config_io.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/eval/summary.hpp"
#include "aif/files.hpp"
#include "aif/oracle.hpp"
#include "aif/outputs.hpp"
#include "aif/random_scene.hpp"
#include "aif/rng.hpp"
#include "aif/scene_io.hpp"
#include "aif/version.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

constexpr uint64_t kEpisodeStream = 0xE9150DE5EED00001ull;   // episode i's seed from the run seed
constexpr uint64_t kRoomSeedStream = 0x5CE4E5EED0000002ull;  // episode i's room seed from it

nlohmann::ordered_json random_params_json(const RandomSceneConfig& p) {
  nlohmann::ordered_json j;
  // Furnished rooms leave the family out, so the runs from before families keep their identity.
  if (p.family != RoomFamily::kFurnished) j["family"] = to_string(p.family);
  j["width"] = p.width;
  j["height"] = p.height;
  j["obstacles"] = p.obstacles;
  j["clutter"] = p.clutter;
  j["clutter_max"] = p.clutter_max > p.clutter ? p.clutter_max : p.clutter;
  j["min_gap"] = p.min_gap;
  j["narrow_gaps"] = p.narrow_gaps;
  j["narrow_gap"] = p.narrow_gap;
  j["dead_ends"] = p.dead_ends;
  j["flush_fraction"] = p.flush_fraction;
  j["min_separation"] = p.min_separation;
  j["clearance"] = p.clearance;
  return j;
}

// The files of a run folder (and the "<name>.tmp" of one being written).
bool is_eval_output(const fs::directory_entry& e) {
  std::error_code ec;
  if (!e.is_regular_file(ec) || e.is_symlink(ec)) return false;
  std::string name = e.path().filename().string();
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) name.resize(name.size() - 4);
  return name == "run.json" || name == "config.yaml" || name == "episodes.jsonl" || name == "summary.json";
}

void put_atomic(const fs::path& p, const std::string& text) {
  AtomicFile f(p.string());
  f.write(text);
  f.commit();
}

// The first key whose value differs between two run identities ("" when equal), the
// informational "paths" aside.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json x = comparable_identity(a), y = comparable_identity(b);
  for (auto it = x.begin(); it != x.end(); ++it)
    if (!y.contains(it.key()) || y[it.key()] != it.value()) return it.key();
  for (auto it = y.begin(); it != y.end(); ++it)
    if (!x.contains(it.key())) return it.key();
  return "";
}

// The folder's own name however it was typed ("rooms", "./rooms/", "/abs/rooms": "rooms").
std::string folder_name(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  if (ec) p = fs::path(path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// The complete lines of an episodes.jsonl and where the last one ends.
struct EpisodeLines {
  std::vector<EpisodeMetrics> episodes;
  size_t complete = 0;  // bytes up to and including the last newline
  size_t size = 0;
};

EpisodeLines parse_episode_lines(const std::string& text, const std::string& path) {
  EpisodeLines out;
  out.size = text.size();
  out.complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  size_t begin = 0;
  int line = 0;
  while (begin < out.complete) {
    const size_t end = text.find('\n', begin);
    ++line;
    const std::string_view row(text.data() + begin, end - begin);
    begin = end + 1;
    if (row.empty()) continue;
    const std::string where = path + ":" + std::to_string(line);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(row);
    } catch (const nlohmann::json::parse_error&) {
      throw InputError(where + ": not a JSON object (the file is corrupt)");
    } catch (const nlohmann::json::exception&) {  // a number past a double's range (1e999)
      throw InputError(where + ": a number out of range (the file is corrupt)");
    }
    out.episodes.push_back(metrics_from_json(j, where));
  }
  return out;
}

void cut_partial_line(const std::string& path, const EpisodeLines& lines) {
  if (lines.complete == lines.size) return;
  // A run killed in the middle of a line: drop the fragment so appending starts clean.
  if (::truncate(path.c_str(), static_cast<off_t>(lines.complete)) != 0) {
    const int err = errno;
    throw_file_error(path + ": cannot cut off the partial last line", err);
  }
}

void warn(const EvalOptions& options, const std::string& message) {
  if (options.warn) options.warn(message);
  else std::fprintf(stderr, "aif: warning: %s\n", printable(message).c_str());
}

}  // namespace

uint64_t derive_seed(uint64_t base, uint64_t index, uint64_t stream) {
  Rng a(base ^ stream);
  Rng b(a.next_u64() + index * 0xD1B54A32D192ED03ull);
  return b.next_u64() >> 11;
}

uint64_t episode_seed(uint64_t run_seed, int index) {
  return derive_seed(run_seed, static_cast<uint64_t>(index), kEpisodeStream);
}

uint64_t scene_seed(uint64_t run_seed, int index) {
  return derive_seed(run_seed, static_cast<uint64_t>(index), kRoomSeedStream);
}

SceneSet load_scene_set(const std::string& spec, const Config& config) {
  SceneSet set;
  set.spec = spec;
  if (spec == "default") {
    set.kind = SceneSet::Kind::kDefault;
    const Scene s = default_scene();
    validate_scene(s, config, "default scene");
    set.coverage = {floor_coverage(s)};
    return set;
  }
  if (spec == "random") {
    set.kind = SceneSet::Kind::kRandom;
    validate_random_scene_params(config);
    return set;
  }
  set.kind = SceneSet::Kind::kFiles;
  std::error_code ec;
  if (!fs::is_directory(spec, ec))
    throw InputError("--scenes " + spec + ": expected default, random or a folder of scene files");
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : list_folder(spec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file(ec) && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  if (files.empty()) throw InputError("--scenes " + spec + ": no *.yaml or *.yml scene files in the folder");
  for (const fs::path& f : files) {
    // Parsed from the bytes digested, so the run's identity is of exactly what runs.
    const std::string text = read_file(f.string());
    Scene s = parse_scene_yaml(text, f.string());
    validate_scene(s, config, f.string());
    set.names.push_back(f.filename().string());
    set.digests.push_back(fnv1a64_hex(text));
    set.coverage.push_back(floor_coverage(s));
    set.scenes.push_back(std::move(s));
  }
  return set;
}

SceneSet load_suite_set(const std::string& suite, const std::vector<std::string>& families,
                        const Config& config) {
  SceneSet set;
  set.kind = SceneSet::Kind::kSuite;
  set.spec = suite;
  set.suite = load_suite(suite, config, families);
  for (const SuiteScene& s : set.suite.scenes) set.coverage.push_back(floor_coverage(s.scene));
  return set;
}

std::string episode_family(const SceneSet& set, const Config& config, int index) {
  switch (set.kind) {
    case SceneSet::Kind::kDefault: return "default";
    case SceneSet::Kind::kRandom: return to_string(config.random_scene.family);
    case SceneSet::Kind::kFiles: return "files";
    case SceneSet::Kind::kSuite: {
      const SuiteEpisode& e = set.suite.episodes.at(static_cast<size_t>(index));
      return set.suite.scenes[static_cast<size_t>(e.scene)].family;
    }
  }
  return "files";
}

Shard parse_shard(const std::string& text) {
  const auto fail = [&] {
    throw InputError("--shard " + text + ": expected K/N with 1 <= K <= N, e.g. 2/8");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) fail();
  Shard s;
  try {
    size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) fail();
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) fail();
  } catch (const std::logic_error&) {
    fail();
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) fail();
  return s;
}

std::string config_digest(const Config& config) {
  // FNV-1a 64 of the complete effective config as printed by `aif config`.
  return fnv1a64_hex(config_to_yaml(config));
}

nlohmann::ordered_json run_identity(const EvalSpec& spec) {
  const SceneSet& set = spec.scenes;
  nlohmann::ordered_json j;
  j["format"] = 2;
  j["label"] = spec.label;
  // The build that made the run, for the reader (not compared, see comparable_identity).
  j["aif_version"] = version();
  j["aif_commit"] = source_commit();
  j["choices"] = spec.choices.is_null() ? nlohmann::ordered_json::object() : spec.choices;
  j["scenes"] = set.kind == SceneSet::Kind::kFiles   ? folder_name(set.spec)
                : set.kind == SceneSet::Kind::kSuite ? "suite " + set.suite.name
                                                     : set.spec;
  if (set.kind == SceneSet::Kind::kRandom) j["random_scene"] = random_params_json(spec.config.random_scene);
  if (set.kind == SceneSet::Kind::kSuite) {
    // The suite by its contents: the same files found another way are the same run.
    nlohmann::ordered_json families = nlohmann::ordered_json::array();
    for (const SuiteFamily& f : set.suite.families) families.push_back(f.name);
    j["suite"] = {{"name", set.suite.name},
                  {"families", families},
                  {"manifest_fnv1a64", set.suite.manifest_digest},
                  {"scenes_fnv1a64", set.suite.scenes_digest}};
  }
  if (set.kind == SceneSet::Kind::kFiles) {
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (size_t k = 0; k < set.names.size(); ++k)
      files.push_back({{"name", set.names[k]}, {"fnv1a64", k < set.digests.size() ? set.digests[k] : ""}});
    j["scene_files"] = files;
  }
  j["seed"] = spec.seed;
  j["episodes"] = spec.episodes;
  j["shard"] = std::to_string(spec.shard.index) + "/" + std::to_string(spec.shard.count);
  j["config_digest"] = config_digest(spec.config);
  // As typed, for the reader only: the same files reached another way are the same run.
  nlohmann::ordered_json paths = nlohmann::ordered_json::object();
  if (set.kind == SceneSet::Kind::kFiles) paths["scenes"] = set.spec;
  if (set.kind == SceneSet::Kind::kSuite) paths["suite"] = set.suite.folder;
  if (!spec.config_path.empty()) paths["config_file"] = spec.config_path;
  j["paths"] = paths;
  return j;
}

nlohmann::json comparable_identity(nlohmann::json identity) {
  if (identity.is_object())
    for (const char* informational : {"paths", "aif_version", "aif_commit"}) identity.erase(informational);
  return identity;
}

void validate_room_seeds(const EvalSpec& spec, const std::vector<int>& episodes) {
  if (spec.scenes.kind != SceneSet::Kind::kRandom) return;
  for (int i : episodes) {
    try {
      random_scene(spec.config, scene_seed(spec.seed, i));
    } catch (const InputError& e) {
      throw InputError("--scenes random: episode " + std::to_string(i) + ": " + e.what());
    }
  }
}

void lock_run_file(int fd, const std::string& path, const EvalOptions& options) {
  for (;;) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return;
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK)
      throw InputError("--out " + options.out + ": another aif eval is writing to this folder");
    warn(options, path + ": cannot lock (" + std::strerror(errno) +
                      "); make sure no other aif eval writes to this folder");
    return;
  }
}

std::vector<int> shard_episodes(const EvalSpec& spec) {
  std::vector<int> out;
  for (int i = spec.shard.index - 1; i < spec.episodes; i += spec.shard.count) out.push_back(i);
  return out;
}

Scene episode_scene(const EvalSpec& spec, int index, double* coverage) {
  const SceneSet& set = spec.scenes;
  switch (set.kind) {
    case SceneSet::Kind::kDefault:
      if (coverage) *coverage = set.coverage.at(0);
      return default_scene();
    case SceneSet::Kind::kRandom: {
      Scene s = random_scene(spec.config, scene_seed(spec.seed, index)).scene;
      if (coverage) *coverage = floor_coverage(s);
      return s;
    }
    case SceneSet::Kind::kFiles: {
      const size_t k = static_cast<size_t>(index) % set.scenes.size();
      if (coverage) *coverage = set.coverage[k];
      return set.scenes[k];
    }
    case SceneSet::Kind::kSuite: {
      const size_t k = static_cast<size_t>(set.suite.episodes.at(static_cast<size_t>(index)).scene);
      if (coverage) *coverage = set.coverage[k];
      return set.suite.scenes[k].scene;
    }
  }
  return default_scene();
}

namespace {

// The oracle's length of what the episode left undone (soft-SPL): from where it ended home, with
// the object; else to where the object started and from there home. -1 if no path.
double remaining_task(const Oracle& oracle, const EpisodeSummary& s, const OraclePath& round_trip) {
  if (s.success) return 0.0;
  if (!round_trip.reachable) return -1.0;
  if (s.ended_with_object) {
    const OraclePath home = oracle.shortest_path(s.final_position, s.home);
    return home.reachable ? home.length : -1.0;
  }
  const OraclePath to_object = oracle.shortest_path(s.final_position, s.object_start);
  return to_object.reachable ? to_object.length + 0.5 * round_trip.length : -1.0;
}

// Episode `index`'s seed: the suite's own, else derived from the run seed.
uint64_t seed_of(const EvalSpec& spec, int index) {
  if (spec.scenes.kind == SceneSet::Kind::kSuite)
    return spec.scenes.suite.episodes.at(static_cast<size_t>(index)).seed;
  return episode_seed(spec.seed, index);
}

}  // namespace

EpisodeMetrics run_episode(const EvalSpec& spec, int index) {
  const auto t0 = std::chrono::steady_clock::now();
  double coverage = 0.0;
  const Scene scene = episode_scene(spec, index, &coverage);
  Episode episode(spec.config, scene, seed_of(spec, index));
  episode.run();
  const EpisodeSummary s = episode.summary();
  const Oracle oracle(scene, spec.config.robot.radius);
  const OraclePath best = oracle.round_trip(s.home, s.object_start);
  EpisodeMetrics m = episode_metrics(s, best.reachable ? best.length : -1.0,
                                     remaining_task(oracle, s, best));
  m.index = index;
  const SceneSet& set = spec.scenes;
  m.family = episode_family(set, spec.config, index);
  switch (set.kind) {
    case SceneSet::Kind::kDefault: m.scene = "default"; break;
    case SceneSet::Kind::kRandom:
      m.scene = "random";
      m.scene_seed = scene_seed(spec.seed, index);
      break;
    case SceneSet::Kind::kFiles: m.scene = set.names[static_cast<size_t>(index) % set.names.size()]; break;
    case SceneSet::Kind::kSuite: {
      // Its file in the suite and the room seed it was made from, for replaying it by hand.
      const SuiteEpisode& e = set.suite.episodes[static_cast<size_t>(index)];
      const SuiteScene& file = set.suite.scenes[static_cast<size_t>(e.scene)];
      m.scene = file.file;
      m.scene_seed = file.seed;
      break;
    }
  }
  m.clutter = coverage;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

std::vector<EpisodeMetrics> read_episodes(const std::string& path, bool truncate_partial) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  EpisodeLines lines = parse_episode_lines(read_file(path, kEpisodesFileLimit), path);
  if (truncate_partial) cut_partial_line(path, lines);
  return std::move(lines.episodes);
}

nlohmann::ordered_json run_eval(const EvalSpec& spec, const EvalOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.jobs < 1 || options.jobs > kMaxJobs)
    throw InputError("--jobs " + std::to_string(options.jobs) + ": expected 1 to " +
                     std::to_string(kMaxJobs) + " worker threads");
  if (spec.episodes < 0) throw InputError("--episodes: expected a non-negative number");
  const fs::path dir(options.out);
  const fs::path run_path = dir / "run.json", episodes_path = dir / "episodes.jsonl";
  const std::string episodes_file = episodes_path.string();
  const nlohmann::ordered_json identity = run_identity(spec);

  // Everything that can be refused is checked before anything is written.
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out " + options.out + ": exists and is not a folder");

  // One writer per folder (a second `aif eval --resume` on it would run episodes twice). An
  // existing episodes.jsonl is locked before it is read, so that no other run can append
  // between the read and this run's first line. Opening it so writes nothing.
  int fd = -1;
  struct CloseOnExit {
    int& fd;
    ~CloseOnExit() {
      if (fd >= 0) ::close(fd);
    }
  } close_on_exit{fd};
  if (fs::exists(episodes_path, ec)) {
    fd = ::open(episodes_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) {
      const int err = errno;
      throw_file_error(episodes_file + ": cannot write", err);
    }
    lock_run_file(fd, episodes_file, options);
  }
  const EpisodeLines found = fd >= 0 ? parse_episode_lines(read_file(episodes_file, kEpisodesFileLimit), episodes_file)
                                     : EpisodeLines{};
  const bool has_episodes = found.size > 0;
  const bool has_run = fs::exists(run_path, ec);
  if (has_episodes && !options.resume) {
    throw InputError("--out " + options.out +
                     ": already holds episodes.jsonl; pass --resume to continue that run or choose another folder");
  }
  if (has_run && options.resume) {
    nlohmann::json before;
    try {
      before = nlohmann::json::parse(read_file(run_path.string()));
    } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's range
      throw InputError(run_path.string() + ": not JSON (the folder is not an aif eval run)");
    }
    if (!before.is_object()) throw InputError(run_path.string() + ": not an aif eval run.json (not an object)");
    const std::string key = first_difference(nlohmann::json(identity), before);
    if (!key.empty()) {
      throw InputError("--resume " + options.out + ": " + key +
                       " differs from the run in the folder (run.json); resume with the same options");
    }
  } else if (has_episodes) {
    throw InputError("--resume " + options.out + ": episodes.jsonl without run.json; not an aif eval run");
  }
  const std::vector<int> mine = shard_episodes(spec);
  std::vector<EpisodeMetrics> results = found.episodes;
  {
    std::set<int> seen;
    for (const EpisodeMetrics& m : results) {
      if (m.index >= spec.episodes || !spec.shard.contains(m.index))
        throw InputError(episodes_file + ": episode " + std::to_string(m.index) +
                         " does not belong to this run's shard");
      if (!seen.insert(m.index).second)
        throw InputError(episodes_file + ": episode " + std::to_string(m.index) + " appears twice");
    }
  }
  std::vector<int> todo;
  {
    std::set<int> done;
    for (const EpisodeMetrics& m : results) done.insert(m.index);
    for (int i : mine)
      if (!done.count(i)) todo.push_back(i);
  }
  // A knob combination that cannot give some episode's room fails here, not halfway through
  // the run (drawing a room costs a fraction of a millisecond).
  validate_room_seeds(spec, todo);
  // A new run goes into a new or empty folder, or one of an earlier run without episodes:
  // never beside other files (whose summary.json it would remove).
  const bool fresh = !has_episodes && !(has_run && options.resume);
  if (fresh && fs::is_directory(dir, ec)) {
    for (const fs::directory_entry& e : list_folder(dir.string())) {
      if (is_eval_output(e)) continue;
      throw InputError("--out " + options.out + ": holds " + e.path().filename().string() +
                       ", which is not a file aif eval writes; name a new or empty folder");
    }
  }

  // From here on files are written. A new run that fails before its first episode (a full
  // disk, no worker thread) takes them away again, and the folder if it made it; once an
  // episode is in episodes.jsonl the folder stays, for --resume.
  const bool made_dir = !fs::exists(dir, ec);
  bool wrote_episode = false;
  struct UndoFresh {
    const bool& wrote_episode;
    bool fresh, made_dir;
    fs::path dir;
    ~UndoFresh() {
      if (!fresh || wrote_episode || std::uncaught_exceptions() == 0) return;
      std::error_code ec;
      for (const char* name : {"episodes.jsonl", "run.json", "config.yaml", "summary.json"})
        fs::remove(dir / name, ec);
      if (made_dir) fs::remove(dir, ec);  // only if empty
    }
  } undo_fresh{wrote_episode, fresh, made_dir, dir};

  fs::create_directories(dir, ec);
  if (ec) throw_file_error("--out " + options.out + ": cannot create the output folder", ec.value());
  if (!fs::is_directory(dir)) throw InputError("--out " + options.out + ": cannot create the output folder");
  if (fd < 0) {
    fd = ::open(episodes_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int err = errno;
      throw_file_error(episodes_file + ": cannot write", err);
    }
    lock_run_file(fd, episodes_file, options);
    // Another run may have created it since the check above and finished.
    struct stat st {};
    if (::fstat(fd, &st) == 0 && st.st_size > 0)
      throw InputError("--out " + options.out + ": another aif eval wrote to this folder meanwhile");
  }
  cut_partial_line(episodes_file, found);
  if (!has_run || !options.resume) {
    put_atomic(run_path, identity.dump(2) + "\n");
    put_atomic(dir / "config.yaml", config_to_yaml(spec.config));
  }
  // A summary from before would not match the episodes once more are appended.
  fs::remove(dir / "summary.json", ec);

  Progress progress;
  progress.total = static_cast<int>(mine.size());
  progress.done = progress.resumed = static_cast<int>(results.size());
  for (const EpisodeMetrics& m : results) progress.successes += m.success ? 1 : 0;

  std::mutex mutex;
  std::condition_variable finished;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  int running = std::min<int>(options.jobs, static_cast<int>(todo.size()));
  auto worker = [&] {
    while (!stop) {
      const size_t k = next++;
      if (k >= todo.size()) break;
      try {
        const EpisodeMetrics m = run_episode(spec, todo[k]);
        const std::string line = metrics_to_json(m).dump() + "\n";
        std::lock_guard<std::mutex> lock(mutex);
        // Whole lines only, also when the disk fills (exit 1: a failure of the system).
        append_whole_line(fd, line, episodes_file);
        wrote_episode = true;
        results.push_back(m);
        ++progress.done;
        progress.successes += m.success ? 1 : 0;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    finished.notify_all();
  };
  if (options.progress) options.progress(progress);  // the start, before any worker
  std::vector<std::thread> threads;
  {
    // Fewer threads than asked (the system refuses more) still give the same results.
    const int wanted = running;
    std::string refused;
    for (int t = 0; t < wanted; ++t) {
      try {
        threads.emplace_back(worker);
      } catch (const std::system_error& e) {
        refused = e.what();
        break;
      }
    }
    const int started = static_cast<int>(threads.size());
    if (started < wanted) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        running -= wanted - started;
      }
      if (started == 0) throw std::runtime_error("cannot start a worker thread: " + refused);
      warn(options, "--jobs " + std::to_string(options.jobs) + ": started " + std::to_string(started) + " of " +
                        std::to_string(wanted) + " worker threads: " + refused);
    }
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      progress.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress.finished = running == 0;
      if (options.progress) options.progress(progress);
      if (running == 0) break;
      finished.wait_for(lock, std::chrono::milliseconds(200));
    }
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  std::sort(results.begin(), results.end(),
            [](const EpisodeMetrics& a, const EpisodeMetrics& b) { return a.index < b.index; });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json summary = summarize(results, identity, static_cast<int>(mine.size()), wall);
  put_atomic(dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace aif::eval
