// One planning step's evaluation as the commitment and selection tests need it: the candidates'
// totals, which of them some voice vetoes (1), and best = the argmin of the totals.
#pragma once

#include <cstdint>
#include <vector>

#include "aif/planner.hpp"

namespace aif::testing {

inline Evaluation eval_with(std::vector<double> totals, std::vector<uint8_t> vetoed) {
  Evaluation e;
  e.resize(totals.size(), 1);
  e.total = totals;
  e.vetoed = vetoed;
  for (size_t k = 0; k < totals.size(); ++k)
    if (totals[k] < totals[static_cast<size_t>(e.best)]) e.best = static_cast<int>(k);
  return e;
}

}  // namespace aif::testing
