#include "common.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/outputs.hpp"
#include "aif/presets.hpp"
#include "aif/run_log.hpp"
#include "aif/scene_io.hpp"

namespace aif::cli {

void add_config_options(CLI::App& cmd, CommonOptions& o) {
  std::string names;
  for (const std::string& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
  cmd.add_option("--preset", o.preset,
                 "start from a shipped preset (" + names + "); --config and --set apply on top")
      // An empty name is no preset either (not the default config): apply_preset says so for
      // the others.
      ->check(CLI::Validator(
          [names](std::string& t) { return t.empty() ? "unknown preset \"\" (expected one of " + names + ")" : ""; },
          ""));
  cmd.add_option("--config", o.config_path, "YAML file overriding part of the default config");
  cmd.add_option("--set", o.overrides, "override one entry, e.g. --set voices.goal.weight=1.5")
      ->type_name("KEY=VALUE");
}

void add_scene_options(CLI::App& cmd, CommonOptions& o) {
  cmd.add_option("--scene", o.scene_path, "scene YAML file (default: the built-in room)");
  add_seed_option(cmd, o.seed, "episode seed (jitter of home/object, start heading)");
}

namespace {

// A bound as people write it: integers in digits ("10000000", not "1e+07").
std::string bound_text(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  return format_double(x);
}

// "in [lo, hi]", "in (lo, hi]", or ">= lo" when hi is no bound.
std::string range_text(const std::string& lo, const std::string& hi, bool lo_open, bool unbounded) {
  if (unbounded) return (lo_open ? "> " : ">= ") + lo;
  return (lo_open ? "in (" : "in [") + lo + ", " + hi + "]";
}

}  // namespace

CLI::Validator integer_in(long long lo, long long hi) {
  const bool unbounded = hi == std::numeric_limits<long long>::max() || hi == std::numeric_limits<int>::max();
  const std::string range = range_text(std::to_string(lo), std::to_string(hi), false, unbounded);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        std::string_view s = text;
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        long long x = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
        const bool integer = !s.empty() && end == s.data() + s.size() && ec != std::errc::invalid_argument;
        if (!integer || (ec == std::errc() && x < lo)) return "expected an integer " + range + ", got " + text;
        // Above the type's maximum: the bound is said after all.
        if (ec == std::errc::result_out_of_range || x > hi)
          return "expected an integer " + range_text(std::to_string(lo), std::to_string(hi), false, false) +
                 ", got " + text;
        return "";
      },
      range, "INTEGER");
}

CLI::Validator seed_value() {
  const std::string range = "in [0, " + std::to_string(std::numeric_limits<uint64_t>::max()) + "]";
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        uint64_t x = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        // from_chars takes no sign for an unsigned type: "-1" and "+1" end at the first character.
        if (text.empty() || ec != std::errc() || end != text.data() + text.size())
          return "expected a whole number " + range + ", got " + text;
        return "";
      },
      "", "SEED");
}

CLI::Validator number_in(double lo, double hi, bool lo_open) {
  const std::string range = range_text(bound_text(lo), bound_text(hi), lo_open, std::isinf(hi));
  return CLI::Validator(
      [lo, hi, lo_open, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) ||
            end != text.c_str() + text.size())
          return "expected a number " + range + ", got " + text;
        if (!std::isfinite(x)) return "expected a finite number " + range + ", got " + text;
        if ((lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi))
          return "expected a number " + range + ", got " + text;
        return "";
      },
      range, "NUMBER");
}

void add_max_steps_option(CLI::App& cmd, std::string& max_steps) {
  cmd.add_option("--max-steps", max_steps, "step cap (sets task.max_steps, before --set)")
      ->type_name("INT")
      ->check(CLI::Validator([](std::string& t) { return t.empty() ? "expected an integer, got nothing" : ""; }, ""));
}

void apply_max_steps(const std::string& max_steps, Config& config) {
  if (!max_steps.empty()) set_config_entry("task.max_steps", max_steps, "--max-steps", config);
}

CLI::Option* add_seed_option(CLI::App& cmd, uint64_t& seed, const std::string& help) {
  return cmd.add_option("--seed", seed, help)->check(seed_value());
}

void ensure_parent_folder(const std::string& file, const std::string& what) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  ensure_output_dir(parent.empty() ? "." : parent.string(), what + " " + file + ": folder");
}

void check_output_name(const std::string& file, const std::string& option, const std::string& extension,
                       const std::string& format) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(option + " " + file + ": is a folder, not a file");
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != extension || std::filesystem::path(file).stem().empty())
    throw InputError(option + " " + file + ": expected a file name ending in " + extension + " (it is written as " +
                     format + ")");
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

long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace aif::cli
