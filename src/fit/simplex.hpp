// A small dense linear program, maximise c^T x subject to A x <= r, x >= 0, with r >= 0 (so
// x = 0 is feasible and the slacks are the first basis), by the simplex method with Bland's
// rule (no cycling). Sized for the fits' programs: a few voices' variables and the few hundred
// constraints a cutting-plane loop (separation.cpp) hands it.
#pragma once

#include <cstddef>
#include <vector>

namespace aif::fit {

struct LinearProgram {
  size_t variables = 0;
  std::vector<std::vector<double>> rows;  // each `variables` long
  std::vector<double> rhs;                // >= 0, one per row
  std::vector<double> objective;          // `variables` long
};

struct LinearProgramSolution {
  bool bounded = true;  // false: the objective rises without end
  std::vector<double> x;
  double value = 0.0;
};

LinearProgramSolution solve(const LinearProgram& lp);

}  // namespace aif::fit
