#include "fit/simplex.hpp"

#include <cmath>
#include <limits>

namespace aif::fit {

LinearProgramSolution solve(const LinearProgram& lp) {
  const size_t m = lp.rows.size(), n = lp.variables, width = n + m + 1;
  // Tableau rows 0..m-1: [A | I | r]; row m: the reduced costs [-c | 0 | value].
  std::vector<double> t((m + 1) * width, 0.0);
  std::vector<size_t> basis(m);
  for (size_t i = 0; i < m; ++i) {
    for (size_t j = 0; j < n; ++j) t[i * width + j] = lp.rows[i][j];
    t[i * width + n + i] = 1.0;
    t[i * width + width - 1] = lp.rhs[i];
    basis[i] = n + i;
  }
  for (size_t j = 0; j < n; ++j) t[m * width + j] = -lp.objective[j];
  double scale = 1.0;
  for (double x : t) scale = std::fmax(scale, std::fabs(x));
  const double eps = 1e-12 * scale;
  LinearProgramSolution out;
  for (size_t iteration = 0; iteration < 50 * (m + n) + 100; ++iteration) {
    // Bland: the first column with a negative reduced cost enters ...
    size_t enter = width;
    for (size_t j = 0; j + 1 < width; ++j)
      if (t[m * width + j] < -eps) {
        enter = j;
        break;
      }
    if (enter == width) break;
    // ... and of the rows with the least ratio, the one whose basic variable is first leaves.
    size_t leave = m;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < m; ++i) {
      const double a = t[i * width + enter];
      if (a <= eps) continue;
      const double ratio = t[i * width + width - 1] / a;
      if (ratio < best - eps || (ratio <= best + eps && leave < m && basis[i] < basis[leave])) {
        best = ratio;
        leave = i;
      }
    }
    if (leave == m) {
      out.bounded = false;
      return out;
    }
    const double pivot = t[leave * width + enter];
    for (size_t j = 0; j < width; ++j) t[leave * width + j] /= pivot;
    for (size_t i = 0; i <= m; ++i) {
      if (i == leave) continue;
      const double f = t[i * width + enter];
      if (f == 0.0) continue;
      for (size_t j = 0; j < width; ++j) t[i * width + j] -= f * t[leave * width + j];
    }
    basis[leave] = enter;
  }
  out.x.assign(n, 0.0);
  for (size_t i = 0; i < m; ++i)
    if (basis[i] < n) out.x[basis[i]] = t[i * width + width - 1];
  out.value = 0.0;
  for (size_t j = 0; j < n; ++j) out.value += lp.objective[j] * out.x[j];
  return out;
}

}  // namespace aif::fit
