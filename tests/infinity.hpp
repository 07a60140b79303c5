// One infinity for the tests that feed the planner and the fields non-finite values: a unity
// build puts several test files in one translation unit, where each defining its own would clash.
#pragma once

#include <limits>

namespace aif::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace aif::testing
