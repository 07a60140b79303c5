// Small dense symmetric positive definite systems (the Hessians of a fit: one row and column per
// voice), by Cholesky's factorisation. Row-major n x n matrices.
#pragma once

#include <cstddef>
#include <vector>

namespace aif::fit {

// The lower factor L of a = L L^T; false when `a` is not positive definite to working precision
// (a pivot <= `relative_floor` times the largest diagonal entry).
bool cholesky(const std::vector<double>& a, size_t n, std::vector<double>& l, double relative_floor = 1e-13);
// x with L L^T x = rhs.
std::vector<double> cholesky_solve(const std::vector<double>& l, size_t n, const std::vector<double>& rhs);
// (L L^T)^-1.
std::vector<double> cholesky_inverse(const std::vector<double>& l, size_t n);

}  // namespace aif::fit
