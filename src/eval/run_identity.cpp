// A run's identity (run.json): what makes two folders one run, resumed or sharded.
#include "aif/eval/runner.hpp"

#include <filesystem>
#include <system_error>

#include "aif/config_io.hpp"
#include "aif/files.hpp"
#include "aif/version.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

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

// The folder's own name however it was typed ("rooms", "./rooms/", "/abs/rooms": "rooms").
std::string folder_name(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  if (ec) p = fs::path(path).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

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

}  // namespace aif::eval
