// `aif eval`'s one-line warnings: through EvalOptions::warn, else on stderr.
#pragma once

#include <cstdio>
#include <string>

#include "aif/eval/runner.hpp"
#include "aif/printable.hpp"

namespace aif::eval {

inline void warn(const EvalOptions& options, const std::string& message) {
  if (options.warn) options.warn(message);
  else std::fprintf(stderr, "aif: warning: %s\n", printable(message).c_str());
}

}  // namespace aif::eval
