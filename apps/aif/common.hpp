// Options every subcommand shares (--config, --scene, --set, --seed) and how they become the
// validated Config and Scene.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif::cli {

struct CommonOptions {
  std::string preset;  // --preset NAME: applied before --config and --set
  std::string config_path;
  std::string scene_path;
  std::vector<std::string> overrides;
  uint64_t seed = 0;
};

void add_config_options(CLI::App& cmd, CommonOptions& o);  // --config, --set
void add_scene_options(CLI::App& cmd, CommonOptions& o);   // --scene, --seed

// The folder an output file `file` goes into (given as `what`, e.g. "--out") exists, made if
// missing, and is writable; else InputError. aif::ensure_output_dir does the checking.
void ensure_parent_folder(const std::string& file, const std::string& what);

// Defaults <- --config file <- `shortcuts` (options that set config keys, such as --obstacles)
// <- each --set, then cross-checks. Throws InputError.
Config resolve_config(const CommonOptions& o, const std::function<void(Config&)>& shortcuts = {});
// default_scene() or --scene file, validated against the config. Throws InputError.
Scene resolve_scene(const CommonOptions& o, const Config& config);

// How messages name the config and the scene: the file, or "config" / "default scene".
std::string config_source(const CommonOptions& o);
std::string scene_source(const CommonOptions& o);

}  // namespace aif::cli
