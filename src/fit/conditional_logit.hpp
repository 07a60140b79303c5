// The conditional logit over the candidates the agent compared at each decision (McFadden 1974):
//
//   P_n(c) = exp(-b . J_n(c)) / sum_c' exp(-b . J_n(c')),   b_k = beta * w_k,
//
// over the raw voice scores J_n(c) (lower is better, as the planner's J = sum_k w_k J_k). With
// x_n(c) = J_n(c) - J_n(y_n), the differences from the chosen candidate y_n (x_n(y_n) = 0),
// decision n adds to the log-likelihood
//
//   l_n(b)       = -log sum_c exp(-b . x_n(c)),
//   d l_n / db   =  sum_c p_c x_n(c)                          = E_p[x],
//   d2 l_n / db2 = -(sum_c p_c x_n(c) x_n(c)^T - E_p[x] E_p[x]^T) = -Cov_p[x],
//
// with p = P_n. The Hessian is minus a sum of covariance matrices, so l is concave and Newton's
// method finds its maximum when there is one. Differences from the chosen candidate, not the
// raw scores, keep the sums well conditioned (the chosen one's term is exactly 0).
#pragma once

#include <cstddef>
#include <vector>

#include "aif/fit/decisions.hpp"

namespace aif::fit {

struct LogLikelihood {
  double value = 0.0;
  std::vector<double> gradient;  // K
  std::vector<double> hessian;   // K x K, row-major
};

// l(b) alone, or with its gradient and Hessian.
double log_likelihood(const Decisions& d, const std::vector<double>& b);
LogLikelihood log_likelihood_derivatives(const Decisions& d, const std::vector<double>& b);
// The null model's l: every candidate equally likely, -sum_n log C_n.
double null_log_likelihood(const Decisions& d);
// P_n(c) for decision n, all candidates.
std::vector<double> choice_probabilities(const Decisions& d, size_t n, const std::vector<double>& b);
// The candidate b makes the strict minimum of b . J (the first of equal minima, as the planner's
// argmin).
size_t predicted_choice(const Decisions& d, size_t n, const std::vector<double>& b);

// The coefficients restricted to an affine subspace, b = offset + basis z (basis: columns of
// length K). Profile likelihoods fix one parameter by such a linear constraint.
struct Subspace {
  std::vector<double> offset;              // K
  std::vector<std::vector<double>> basis;  // dim columns of K
  static Subspace whole(size_t k);         // offset 0, the unit vectors
  std::vector<double> point(const std::vector<double>& z) const;
  size_t dim() const { return basis.size(); }
};

struct NewtonOptions {
  int max_iterations = 200;
  // Converged when half the Newton decrement, g^T (-H)^-1 g / 2 (the gain the quadratic model
  // still promises), is below this; that last Newton step is then taken too (convergence is
  // quadratic: it leaves b exact to about the square of its error) and the information is
  // evaluated where it lands.
  double tolerance = 1e-10;
  // Take that last step (and evaluate the information there); a profile point, which needs the
  // maximum's value only, does without.
  bool polish = true;
};

struct Maximum {
  enum class Status {
    kFinite,      // a finite maximum: the gradient is 0 there
    kUnbounded,   // the likelihood keeps rising along a direction (separation): no finite maximum
    kSingular,    // the Hessian is singular: some combination of voices changes no probability
    kNoProgress,  // the iteration limit
  };
  Status status = Status::kNoProgress;
  std::vector<double> z, b;
  double log_likelihood = 0.0;
  std::vector<double> information;  // -H in z, dim x dim (the observed information)
  std::vector<double> rising;       // kUnbounded: the direction in b the likelihood rises along
  int iterations = 0;
};

// Maximises l over the subspace from z0 (empty: the subspace's offset, z = 0), by Newton's
// method with a backtracking (Armijo) line search.
Maximum maximize(const Decisions& d, const Subspace& s, std::vector<double> z0 = {}, NewtonOptions o = {});

}  // namespace aif::fit
