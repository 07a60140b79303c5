// The policy posterior of active inference over the candidates one planning step compared:
//   q(pi_k) = exp(-beta J_k) / sum_j exp(-beta J_j),
// with J_k the candidate's total score (sec 9) and beta the policy precision (planner.precision,
// in 1/J units). The paper's argmin is its limit beta -> inf. planner.selection: softmax draws
// the proposed candidate from q (docs/voices.md#policy-posterior).
#pragma once

#include <vector>

namespace aif {

// Fills log_q and q (resized to total.size()) and returns the entropy -sum_k q_k ln q_k in
// nats. The exponents are taken relative to the lowest total, so the largest is exactly 0 and
// no finite beta > 0 overflows. A candidate whose total is not finite (the planner's +inf for a
// NaN or overflowing score) gets q = 0 and log q = -inf; when no total is finite, q is uniform.
double policy_posterior(const std::vector<double>& total, double beta, std::vector<double>& log_q,
                        std::vector<double>& q);

// The candidate a uniform draw u in [0, 1) picks from q by the inverse of its cumulative sum in
// candidate order: the first k with q_0 + ... + q_k > u. Where rounding leaves the whole sum at
// or below u, the last candidate with q > 0.
int sample_policy(const std::vector<double>& q, double u);

}  // namespace aif
