// Named configurations shipped with aif: presets/<name>.yaml, compiled into the library so an
// installed binary has them. A preset is a partial config applied to the defaults; --config and
// --set apply on top of it.
//   paper      the paper's agent as written (every addition of ours off)
//   default    aif's own agent: the built-in defaults
//   navigator  the default agent navigating on its own map
#pragma once

#include <string>
#include <vector>

#include "aif/config.hpp"

namespace aif {

// The preset names, in the order above.
const std::vector<std::string>& preset_names();

// The preset file's text; InputError "--preset NAME: unknown preset (expected paper, ...)".
const std::string& preset_text(const std::string& name);

// Applies the preset to `config` (through the config reader: its keys and ranges are checked
// like a --config file's, named "preset NAME").
void apply_preset(const std::string& name, Config& config);

}  // namespace aif
