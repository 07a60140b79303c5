// `aif eval`'s engine: scenes and seeds per episode, sharding, worker threads, the run folder.
#include "aif/eval/runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "aif/config_io.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/eval/summary.hpp"
#include "aif/oracle.hpp"
#include "aif/outputs.hpp"
#include "aif/rng.hpp"
#include "aif/scene_io.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

constexpr uint64_t kEpisodeStream = 0xE9150DE5EED00001ull;
constexpr uint64_t kSceneStream = 0x5CE4E5EED0000002ull;

nlohmann::ordered_json random_params_json(const RandomSceneParams& p) {
  nlohmann::ordered_json j;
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

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void put_atomic(const fs::path& p, const std::string& text) {
  AtomicFile f(p.string());
  f.write(text);
  f.commit();
}

// The first key whose value differs between two run identities ("" when equal).
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key()) || b[it.key()] != it.value()) return it.key();
  for (auto it = b.begin(); it != b.end(); ++it)
    if (!a.contains(it.key())) return it.key();
  return "";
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
  return derive_seed(run_seed, static_cast<uint64_t>(index), kSceneStream);
}

SceneSet load_scene_set(const std::string& spec, const RandomSceneParams& random, const Config& config) {
  SceneSet set;
  set.spec = spec;
  set.random = random;
  if (spec == "default") {
    set.kind = SceneSet::Kind::kDefault;
    const Scene s = default_scene();
    validate_scene(s, config, "default scene");
    set.coverage = {floor_coverage(s)};
    return set;
  }
  if (spec == "random") {
    set.kind = SceneSet::Kind::kRandom;
    validate_random_scene_params(random, config);
    return set;
  }
  set.kind = SceneSet::Kind::kFiles;
  std::error_code ec;
  if (!fs::is_directory(spec, ec))
    throw InputError("--scenes " + spec + ": expected default, random or a folder of scene files");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(spec, ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml")) files.push_back(entry.path());
  }
  if (ec) throw InputError("--scenes " + spec + ": cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("--scenes " + spec + ": no *.yaml or *.yml scene files in the folder");
  for (const fs::path& f : files) {
    Scene s = load_scene_file(f.string());
    validate_scene(s, config, f.string());
    set.names.push_back(f.filename().string());
    set.coverage.push_back(floor_coverage(s));
    set.scenes.push_back(std::move(s));
  }
  return set;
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
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : config_to_yaml(config)) h = (h ^ c) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::ordered_json run_identity(const EvalSpec& spec) {
  nlohmann::ordered_json j;
  j["format"] = 1;
  j["label"] = spec.label;
  j["choices"] = spec.choices.is_null() ? nlohmann::ordered_json::object() : spec.choices;
  j["scenes"] = spec.scenes.spec;
  if (spec.scenes.kind == SceneSet::Kind::kRandom) j["random_scene"] = random_params_json(spec.scenes.random);
  if (spec.scenes.kind == SceneSet::Kind::kFiles) j["scene_files"] = spec.scenes.names;
  j["seed"] = spec.seed;
  j["episodes"] = spec.episodes;
  j["shard"] = std::to_string(spec.shard.index) + "/" + std::to_string(spec.shard.count);
  j["config_digest"] = config_digest(spec.config);
  return j;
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
      Scene s = random_scene(set.random, spec.config, scene_seed(spec.seed, index)).scene;
      if (coverage) *coverage = floor_coverage(s);
      return s;
    }
    case SceneSet::Kind::kFiles: {
      const size_t k = static_cast<size_t>(index) % set.scenes.size();
      if (coverage) *coverage = set.coverage[k];
      return set.scenes[k];
    }
  }
  return default_scene();
}

EpisodeMetrics run_episode(const EvalSpec& spec, int index) {
  const auto t0 = std::chrono::steady_clock::now();
  double coverage = 0.0;
  const Scene scene = episode_scene(spec, index, &coverage);
  Episode episode(spec.config, scene, episode_seed(spec.seed, index));
  episode.run();
  const EpisodeSummary s = episode.summary();
  const Oracle oracle(scene, spec.config.robot.radius);
  const OraclePath best = oracle.round_trip(s.home, s.object_start);
  EpisodeMetrics m = episode_metrics(s, best.reachable ? best.length : -1.0);
  m.index = index;
  const SceneSet& set = spec.scenes;
  m.scene = set.kind == SceneSet::Kind::kDefault  ? "default"
            : set.kind == SceneSet::Kind::kRandom ? "random"
                                                   : set.names[static_cast<size_t>(index) % set.names.size()];
  m.scene_seed = set.kind == SceneSet::Kind::kRandom ? scene_seed(spec.seed, index) : 0;
  m.clutter = coverage;
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

std::vector<EpisodeMetrics> read_episodes(const std::string& path, bool truncate_partial) {
  std::vector<EpisodeMetrics> out;
  std::error_code ec;
  if (!fs::exists(path, ec)) return out;
  const std::string text = slurp(path);
  const size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  size_t begin = 0;
  int line = 0;
  while (begin < complete) {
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
    }
    out.push_back(metrics_from_json(j, where));
  }
  if (truncate_partial && complete < text.size()) {
    // A run killed in the middle of a line: drop the fragment so appending starts clean.
    if (::truncate(path.c_str(), static_cast<off_t>(complete)) != 0)
      throw InputError(path + ": cannot cut off the partial last line: " + std::strerror(errno));
  }
  return out;
}

nlohmann::ordered_json run_eval(const EvalSpec& spec, const EvalOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.jobs < 1) throw InputError("--jobs: expected at least 1");
  if (spec.episodes < 0) throw InputError("--episodes: expected a non-negative number");
  const fs::path dir(options.out);
  const fs::path run_path = dir / "run.json", episodes_path = dir / "episodes.jsonl";
  const nlohmann::ordered_json identity = run_identity(spec);

  // Everything that can be refused is checked before anything is written.
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out " + options.out + ": exists and is not a folder");
  const bool has_episodes = fs::exists(episodes_path, ec) && fs::file_size(episodes_path, ec) > 0;
  const bool has_run = fs::exists(run_path, ec);
  if (has_episodes && !options.resume) {
    throw InputError("--out " + options.out +
                     ": already holds episodes.jsonl; pass --resume to continue that run or choose another folder");
  }
  if (has_run && options.resume) {
    nlohmann::json before;
    try {
      before = nlohmann::json::parse(slurp(run_path));
    } catch (const nlohmann::json::parse_error&) {
      throw InputError(run_path.string() + ": not JSON (the folder is not an aif eval run)");
    }
    const std::string key = first_difference(nlohmann::json(identity), before);
    if (!key.empty()) {
      throw InputError("--resume " + options.out + ": " + key +
                       " differs from the run in the folder (run.json); resume with the same options");
    }
  } else if (has_episodes) {
    throw InputError("--resume " + options.out + ": episodes.jsonl without run.json; not an aif eval run");
  }
  const std::vector<int> mine = shard_episodes(spec);
  std::vector<EpisodeMetrics> results;
  if (has_episodes) {
    results = read_episodes(episodes_path.string(), false);
    std::set<int> seen;
    for (const EpisodeMetrics& m : results) {
      if (m.index >= spec.episodes || !spec.shard.contains(m.index))
        throw InputError(episodes_path.string() + ": episode " + std::to_string(m.index) +
                         " does not belong to this run's shard");
      if (!seen.insert(m.index).second)
        throw InputError(episodes_path.string() + ": episode " + std::to_string(m.index) + " appears twice");
    }
  }
  std::vector<int> todo;
  {
    std::set<int> done;
    for (const EpisodeMetrics& m : results) done.insert(m.index);
    for (int i : mine)
      if (!done.count(i)) todo.push_back(i);
  }
  // A knob combination that cannot give a room fails here, not halfway through the run.
  if (!todo.empty() && spec.scenes.kind == SceneSet::Kind::kRandom)
    random_scene(spec.scenes.random, spec.config, scene_seed(spec.seed, todo.front()));

  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("--out " + options.out + ": cannot create the output folder" +
                     (ec ? ": " + ec.message() : std::string()));
  const int fd = ::open(episodes_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(episodes_path.string() + ": cannot write: " + std::strerror(errno));
  struct CloseOnExit {
    int fd;
    ~CloseOnExit() { ::close(fd); }
  } close_on_exit{fd};
  // One writer per folder (a second `aif eval --resume` on it would run episodes twice).
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    throw InputError("--out " + options.out + ": another aif eval is writing to this folder");
  }
  if (has_episodes) read_episodes(episodes_path.string(), true);  // cut a partial last line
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
        // One write() per line on an O_APPEND descriptor: a kill leaves whole lines only.
        size_t written = 0;
        while (written < line.size()) {
          const ssize_t w = ::write(fd, line.data() + written, line.size() - written);
          if (w < 0 && errno == EINTR) continue;
          if (w <= 0) throw InputError(episodes_path.string() + ": write failed: " + std::strerror(errno));
          written += static_cast<size_t>(w);
        }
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
  std::vector<std::thread> threads;
  for (int t = 0; t < running; ++t) threads.emplace_back(worker);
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
