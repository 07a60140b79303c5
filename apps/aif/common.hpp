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

// The checks of every number on the command line, run by CLI11 on the text as typed (before
// it is converted), so that a bad value reads "--jobs: expected an integer >= 1, got 0" (main
// puts "aif: " before it) and nothing out of range, negative or not a number gets through.
// An integer: decimal digits with an optional sign, in [lo, hi] (hi at the type's maximum:
// the message says ">= lo").
CLI::Validator integer_in(long long lo, long long hi);
// A seed: decimal digits, no sign, 0 to 2^64 - 1.
CLI::Validator seed_value();
// A finite number in [lo, hi], or (lo, hi] with lo_open.
CLI::Validator number_in(double lo, double hi, bool lo_open = false);
// --max-steps N, a shortcut for --set task.max_steps=N applied before the --set options
// (apply_max_steps; "" when not given): the config's range checks it.
void add_max_steps_option(CLI::App& cmd, std::string& max_steps);
void apply_max_steps(const std::string& max_steps, Config& config);
// --seed on `cmd`, into `seed`, checked by seed_value().
CLI::Option* add_seed_option(CLI::App& cmd, uint64_t& seed, const std::string& help);

// The folder an output file `file` goes into (given as `what`, e.g. "--out") exists, made if
// missing, and is writable; else InputError. aif::ensure_output_dir does the checking.
void ensure_parent_folder(const std::string& file, const std::string& what);

// An output file named by `option` (e.g. "--out"), checked before any work: not a folder, and
// its name ends in `extension` (".mp4", any case), the format it is written in (`format`, e.g.
// "MP4 video"). Throws InputError "--out x.avi: ...".
void check_output_name(const std::string& file, const std::string& option, const std::string& extension,
                       const std::string& format);

// Defaults <- --config file <- `shortcuts` (options that set config keys, such as --obstacles)
// <- each --set, then cross-checks. Throws InputError.
Config resolve_config(const CommonOptions& o, const std::function<void(Config&)>& shortcuts = {});
// default_scene() or --scene file, validated against the config. Throws InputError.
Scene resolve_scene(const CommonOptions& o, const Config& config);

// VmRSS of this process in KiB (Linux /proc); 0 when unavailable (aif soak, aif bench --batch).
long resident_kib();

// How messages name the config and the scene: the file, or "config" / "default scene".
std::string config_source(const CommonOptions& o);
// The items of a comma-separated option ("a,b,,c": a, b, c), empty items dropped.
std::vector<std::string> split_list(const std::string& text);
std::string scene_source(const CommonOptions& o);

}  // namespace aif::cli
