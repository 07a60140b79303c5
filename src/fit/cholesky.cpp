#include "fit/cholesky.hpp"

#include <cmath>

namespace aif::fit {

bool cholesky(const std::vector<double>& a, size_t n, std::vector<double>& l, double relative_floor) {
  l.assign(n * n, 0.0);
  double largest = 0.0;
  for (size_t i = 0; i < n; ++i) largest = std::fmax(largest, std::fabs(a[i * n + i]));
  if (!(largest > 0.0) || !std::isfinite(largest)) return n == 0;
  for (size_t j = 0; j < n; ++j) {
    double d = a[j * n + j];
    for (size_t k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k];
    if (!(d > relative_floor * largest)) return false;
    const double root = std::sqrt(d);
    l[j * n + j] = root;
    for (size_t i = j + 1; i < n; ++i) {
      double s = a[i * n + j];
      for (size_t k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / root;
    }
  }
  return true;
}

std::vector<double> cholesky_solve(const std::vector<double>& l, size_t n, const std::vector<double>& rhs) {
  std::vector<double> y(rhs);
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < i; ++k) y[i] -= l[i * n + k] * y[k];
    y[i] /= l[i * n + i];
  }
  for (size_t i = n; i-- > 0;) {
    for (size_t k = i + 1; k < n; ++k) y[i] -= l[k * n + i] * y[k];
    y[i] /= l[i * n + i];
  }
  return y;
}

std::vector<double> cholesky_inverse(const std::vector<double>& l, size_t n) {
  std::vector<double> inv(n * n, 0.0), e(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    e.assign(n, 0.0);
    e[j] = 1.0;
    const std::vector<double> col = cholesky_solve(l, n, e);
    for (size_t i = 0; i < n; ++i) inv[i * n + j] = col[i];
  }
  return inv;
}

}  // namespace aif::fit
