// Reading, overriding, validating and printing the Config (YAML via yaml-cpp), through the keys of
// the config table include/aif/config.def. Every error is an InputError with one line naming the
// source, the key and what was expected.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "aif/config.hpp"

namespace aif {

// Overrides the entries present in the YAML file `path` (a partial config is fine).
// Unknown keys, wrong types and out-of-range values throw InputError.
void load_config_file(const std::string& path, Config& config);

// The same for YAML text; `source` names it in error messages.
void parse_config_yaml(const std::string& text, const std::string& source, Config& config);

// Overrides one entry from "key.path=value" (value parsed as YAML, e.g. "1.5", "true", "[1,0]").
// Errors read "--set key.path: ...".
void apply_config_override(const std::string& assignment, Config& config);

// Overrides the entry `key` from the YAML text of its value; errors read "<source>: key: ...".
// Command-line shortcuts use it (`--obstacles 8` sets random_scene.obstacles).
void set_config_entry(const std::string& key, const std::string& yaml_value,
                      const std::string& source, Config& config);

// Every entry's range and type, then the checks between entries (for example logodds_min <
// logodds_max). Throws InputError "<source>: key: ...".
void validate_config(const Config& config, const std::string& source = "config");
// The same for a config the --set options `overrides` ("key=value", as typed) were applied to
// last: a check between entries blames the key a --set gave, "--set key: ...", with its value as
// typed (a file's keys are blamed on `source` as above).
void validate_config(const Config& config, const std::string& source, const std::vector<std::string>& overrides);

// The range and type checks of the entries under `section` only ("random_scene").
void validate_config_section(const Config& config, std::string_view section,
                             const std::string& source);

// The range check of a voice's weight, as `--set voices.<voice>.weight=` would apply it, for
// weights set outside a Config (from Python): a built-in voice's key and range; a voice added
// from Python has no key, and takes any finite weight >= 0. InputError "<source>:
// voices.<voice>.weight: expected ..., got ..." (without "<source>: " when `source` is empty).
void check_voice_weight(const std::string& voice, double weight, const std::string& source = "");

// The complete effective config as commented YAML (units and paper section per entry).
std::string config_to_yaml(const Config& config);

// All keys, in print order (for docs and tests).
std::vector<std::string> config_keys();

// One entry's value as the library types it; a choice (plant.collision) as its word, a list of
// names as strings, a number that may be unset (planner.precision) as an optional. Unknown
// keys throw InputError "key: unknown key ...".
using ConfigValue = std::variant<bool, int, double, std::string, std::array<double, 2>,
                                 std::vector<std::string>, std::optional<double>>;
ConfigValue config_value(const Config& config, std::string_view key);
// The same value as `aif config` prints it ("0.12", "[1.0, 0.0]", "sweep").
std::string config_value_yaml(const Config& config, std::string_view key);

}  // namespace aif
