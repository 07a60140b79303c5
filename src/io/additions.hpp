// Every addition of ours beyond the paper, as the config key that switches it and the value
// that switches it off (the paper's behaviour). The preset `paper` sets each to that value
// (tests/presets_test.cpp checks it) and docs/presets.md describes each; a new addition is one
// line here, one line in presets/paper.yaml and a paragraph there.
#pragma once

#include <vector>

namespace aif {

struct Addition {
  const char* key;          // the config key
  const char* paper_value;  // its value in the paper's agent (YAML text)
  const char* what;         // one line: what it adds
};

const std::vector<Addition>& additions();

}  // namespace aif
