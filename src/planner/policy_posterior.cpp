#include "planner/policy_posterior.hpp"

#include <cmath>
#include <limits>

namespace aif {

double policy_posterior(const std::vector<double>& total, double beta, std::vector<double>& log_q,
                        std::vector<double>& q) {
  const size_t n = total.size();
  log_q.assign(n, -std::numeric_limits<double>::infinity());
  q.assign(n, 0.0);
  if (n == 0) return 0.0;
  double lowest = std::numeric_limits<double>::infinity();
  for (double j : total)
    if (std::isfinite(j) && j < lowest) lowest = j;
  if (!std::isfinite(lowest)) {  // nothing to prefer
    const double uniform = 1.0 / static_cast<double>(n);
    for (size_t k = 0; k < n; ++k) {
      q[k] = uniform;
      log_q[k] = -std::log(static_cast<double>(n));
    }
    return std::log(static_cast<double>(n));
  }
  // q_k = exp(z_k) / S with z_k = -beta (J_k - J_min) <= 0, so S = sum exp(z_k) is in [1, n].
  double sum = 0.0;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(total[k])) continue;
    log_q[k] = -beta * (total[k] - lowest);  // z_k for now
    q[k] = std::exp(log_q[k]);
    sum += q[k];
  }
  const double log_sum = std::log(sum);
  double entropy = 0.0;
  for (size_t k = 0; k < n; ++k) {
    if (!std::isfinite(total[k])) continue;
    log_q[k] -= log_sum;
    q[k] /= sum;
    if (q[k] > 0.0) entropy -= q[k] * log_q[k];
  }
  return entropy;
}

int sample_policy(const std::vector<double>& q, double u) {
  double cumulative = 0.0;
  int last_possible = 0;
  for (size_t k = 0; k < q.size(); ++k) {
    if (q[k] <= 0.0) continue;
    last_possible = static_cast<int>(k);
    cumulative += q[k];
    if (cumulative > u) return last_possible;
  }
  return last_possible;
}

}  // namespace aif
