// Reading, overriding, validating and printing the Config (YAML via yaml-cpp), through the keys of
// the config table include/aif/config.def. Every error is an InputError with one line naming the
// source, the key and what was expected.
#pragma once

#include <string>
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

// Every entry's range and type, then the checks between entries (for example logodds_min <
// logodds_max). Throws InputError "<source>: key: ...".
void validate_config(const Config& config, const std::string& source = "config");

// The complete effective config as commented YAML (units and paper section per entry).
std::string config_to_yaml(const Config& config);

// All keys, in print order (for docs and tests).
std::vector<std::string> config_keys();

}  // namespace aif
