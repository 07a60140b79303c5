// Which scene and seed each episode of `aif eval` gets, and which shard runs it: scene sets
// (default, random, a folder, a frozen suite), seeds derived from the run seed, shards.
#include "aif/eval/runner.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/oracle.hpp"
#include "aif/random_scene.hpp"
#include "aif/rng.hpp"
#include "aif/scene_io.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

constexpr uint64_t kEpisodeStream = 0xE9150DE5EED00001ull;   // episode i's seed from the run seed
constexpr uint64_t kRoomSeedStream = 0x5CE4E5EED0000002ull;  // episode i's room seed from it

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

}  // namespace aif::eval
