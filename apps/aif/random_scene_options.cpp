#include "random_scene_options.hpp"

#include <cmath>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/outputs.hpp"

namespace aif::cli {

namespace {

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw InputError("--clutter " + what + ": expected a floor fraction X or a range LO:HI, e.g. 0.12 or 0.05:0.25");
  return x;
}

// --clutter X (one clutter for every room) or LO:HI (drawn per room).
void apply_clutter(const std::string& text, Config& config) {
  const std::string source = "--clutter " + text;
  const size_t colon = text.find(':');
  double lo = 0.0, hi = -1.0;  // clutter_max -1: one fixed clutter
  if (colon == std::string::npos) {
    lo = parse_number(text, text);
  } else {
    lo = parse_number(text.substr(0, colon), text);
    hi = parse_number(text.substr(colon + 1), text);
    if (hi < lo) throw InputError(source + ": expected LO <= HI");
  }
  set_config_entry("random_scene.clutter", format_double(lo), source, config);
  set_config_entry("random_scene.clutter_max", format_double(hi), source, config);
}

}  // namespace

void add_random_scene_options(CLI::App& cmd, RandomSceneOptions& o) {
  const Config defaults;
  for (std::size_t i = 0; i < kRandomSceneShortcuts.size(); ++i) {
    const RandomSceneShortcut& s = kRandomSceneShortcuts[i];
    const ConfigValue d = config_value(defaults, s.key);
    const bool clutter = std::string_view(s.option) == "--clutter";
    const char* type = clutter                                   ? "X|LO:HI"
                       : std::holds_alternative<std::string>(d) ? "NAME"
                       : std::holds_alternative<int>(d)         ? "INT"
                                                                : "FLOAT";
    const std::string value = std::holds_alternative<std::string>(d) ? std::get<std::string>(d)
                              : std::holds_alternative<int>(d)       ? std::to_string(std::get<int>(d))
                                                                     : format_double(std::get<double>(d));
    cmd.add_option(s.option, o.values[i],
                   std::string(s.help) + " (" + s.key + (clutter ? ", random_scene.clutter_max)" : ")"))
        ->type_name(type)
        ->default_str(value)
        ->group("random scenes");
  }
}

std::string given_random_scene_option(const CLI::App& cmd) {
  for (const RandomSceneShortcut& s : kRandomSceneShortcuts)
    if (cmd.count(s.option) > 0) return s.option;
  return "";
}

void apply_random_scene_options(const CLI::App& cmd, const RandomSceneOptions& o, Config& config) {
  for (std::size_t i = 0; i < kRandomSceneShortcuts.size(); ++i) {
    const RandomSceneShortcut& s = kRandomSceneShortcuts[i];
    if (cmd.count(s.option) == 0) continue;
    if (std::string_view(s.option) == "--clutter") {
      apply_clutter(o.values[i], config);
    } else {
      set_config_entry(s.key, o.values[i], s.option, config);
    }
  }
}

}  // namespace aif::cli
