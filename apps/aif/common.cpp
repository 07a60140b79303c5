#include "common.hpp"

#include <filesystem>

#include "aif/config_io.hpp"
#include "aif/presets.hpp"
#include "aif/run_log.hpp"
#include "aif/scene_io.hpp"

namespace aif::cli {

void add_config_options(CLI::App& cmd, CommonOptions& o) {
  std::string names;
  for (const std::string& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
  cmd.add_option("--preset", o.preset,
                 "start from a shipped preset (" + names + "); --config and --set apply on top");
  cmd.add_option("--config", o.config_path, "YAML file overriding part of the default config");
  cmd.add_option("--set", o.overrides, "override one entry, e.g. --set voices.goal.weight=1.5")
      ->type_name("KEY=VALUE");
}

void add_scene_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--scene", o.scene_path, "scene YAML file (default: the built-in room)");
  cmd.add_option("--seed", o.seed, "episode seed (jitter of home/object, start heading)");
}

void ensure_parent_folder(const std::string& file, const std::string& what) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  ensure_output_dir(parent.empty() ? "." : parent.string(), what + " " + file + ": folder");
}

Config resolve_config(const CommonOptions& o, const std::function<void(Config&)>& shortcuts) {
  Config c;
  if (!o.preset.empty()) apply_preset(o.preset, c);
  if (!o.config_path.empty()) load_config_file(o.config_path, c);
  if (shortcuts) shortcuts(c);
  for (const std::string& a : o.overrides) apply_config_override(a, c);
  validate_config(c, config_source(o), o.overrides);
  return c;
}

std::string config_source(const CommonOptions& o) {
  return o.config_path.empty() ? "config" : o.config_path;
}

std::string scene_source(const CommonOptions& o) {
  return o.scene_path.empty() ? "default scene" : o.scene_path;
}

Scene resolve_scene(const CommonOptions& o, const Config& config) {
  if (o.scene_path.empty()) {
    Scene s = default_scene();
    validate_scene(s, config, scene_source(o));
    return s;
  }
  Scene s = load_scene_file(o.scene_path);
  validate_scene(s, config, o.scene_path);
  return s;
}

}  // namespace aif::cli
