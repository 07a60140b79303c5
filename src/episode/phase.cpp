#include "aif/phase.hpp"

#include <cstring>

namespace aif {

Phase parse_phase(const char* name) {
  if (!name) return Phase::kSeek;
  for (size_t k = 0; k < kPhaseCount; ++k)
    if (std::strcmp(name, kPhaseNames[k]) == 0) return static_cast<Phase>(k);
  return Phase::kSeek;
}

const char* to_string(Phase p) {
  const auto k = static_cast<size_t>(p);
  return k < kPhaseCount ? kPhaseNames[k] : kPhaseNames[0];
}

}  // namespace aif
