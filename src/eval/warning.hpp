// `aif eval`'s one-line warnings: through EvalOptions::warn, else on stderr.
#pragma once

#include <cstdio>
#include <string>

#include "aif/eval/runner.hpp"

namespace aif::eval {

inline void warn(const EvalOptions& options, const std::string& message) {
  if (options.warn) options.warn(message);
  else std::fprintf(stderr, "aif: warning: %s\n", message.c_str());
}

}  // namespace aif::eval
