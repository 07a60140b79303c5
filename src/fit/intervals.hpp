// The reported parameters and their 95% intervals. The coefficients b_k = beta w_k are fitted;
// beta and the weights are told apart by fixing one voice's weight, the reference r, at its
// configured value w_r (the goal voice's, by default):
//
//   precision beta = b_r / w_r,   w_k = w_r b_k / b_r   (k != r; w_r itself is fixed).
//
// Standard errors come from the observed information I = -H at the maximum by the delta
// method: Var(theta) = grad(theta)^T I^-1 grad(theta), with
//   d beta / d b_r = 1 / w_r;   d w_k / d b_k = w_r / b_r,   d w_k / d b_r = -w_r b_k / b_r^2.
// Wald's interval is theta +- 1.959964 se. The profile-likelihood interval is the set of values
// v with 2 (l_max - max { l(b) : theta(b) = v }) <= 3.841459 (the chi-square(1) 95% point); each
// constraint theta(b) = v is linear in b (b_r = v w_r; b_k = (v / w_r) b_r), so every profile
// point is a concave fit over a subspace.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "aif/fit/voice_fit.hpp"
#include "fit/conditional_logit.hpp"

namespace aif::fit {

struct Reference {
  size_t voice = 0;     // r, an index into the decisions' voices
  double weight = 1.0;  // w_r, its configured weight (> 0)
};

// What parameter `p` is: a voice's weight (p < K; the reference's is fixed) or, p == K, the
// precision.
size_t precision_index(const Decisions& d);
double parameter_value(const std::vector<double>& b, size_t p, const Reference& ref);
// Its gradient with respect to b.
std::vector<double> parameter_gradient(const std::vector<double>& b, size_t p, const Reference& ref);
// The subspace of b where parameter p equals v.
Subspace fixing(size_t k, size_t p, double v, const Reference& ref);
// A point of that subspace near b (the warm start of a profile fit).
std::vector<double> coordinates_near(const std::vector<double>& b, size_t p, const Reference& ref);

// Delta-method standard error from the information matrix (K x K) at b; NaN when singular.
double standard_error(const std::vector<double>& b, const std::vector<double>& information, size_t p,
                      const Reference& ref);

// The profile-likelihood interval of parameter p around the maximum `best` (b and l there),
// searched from `se` (the Wald standard error, its first guess of the half-width).
ProfileInterval profile_interval(const Decisions& d, const Maximum& best, size_t p, const Reference& ref, double se);

}  // namespace aif::fit
