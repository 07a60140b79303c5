#include "fit/conditional_logit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/cholesky.hpp"

namespace aif::fit {

namespace {

// One decision's l_n, and with kDerivatives its gradient and Hessian added into g and h. The
// exponents are shifted by their largest (log-sum-exp), so no term overflows. K is the voice
// count when known at compile time (0: d.voice_count()): the loops over voices then unroll and
// the Hessian's sums stay in registers, the same sums in the same order either way. The
// pointers never alias (__restrict), which lets the compiler keep them there.
template <bool kDerivatives, size_t K>
double add_decision(const Decisions& d, size_t n, const double* __restrict b, double* __restrict g,
                    double* __restrict h, double* __restrict scratch) {
  const size_t k = K ? K : d.voice_count(), cn = d.candidates(n), y = d.chosen(n);
  const double* chosen = d.row(n, y);
  double* u = scratch;             // -b . x(c)
  double* x = scratch + cn;        // cn x k differences
  double top = -std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < cn; ++c) {
    const double* r = d.row(n, c);
    double s = 0.0;
    for (size_t m = 0; m < k; ++m) {
      const double dx = r[m] - chosen[m];
      x[c * k + m] = dx;
      s -= b[m] * dx;
    }
    u[c] = s;
    top = std::max(top, s);
  }
  double total = 0.0;
  for (size_t c = 0; c < cn; ++c) total += (u[c] = std::exp(u[c] - top));
  const double value = -(top + std::log(total));
  if constexpr (kDerivatives) {
    double* mean = x + cn * k;  // k
    std::fill(mean, mean + k, 0.0);
    const double inv = 1.0 / total;
    for (size_t c = 0; c < cn; ++c) {
      const double p = u[c] * inv;
      const double* xc = x + c * k;
      for (size_t i = 0; i < k; ++i) {
        mean[i] += p * xc[i];
        const double pxi = p * xc[i];
        for (size_t j = 0; j <= i; ++j) h[i * k + j] -= pxi * xc[j];
      }
    }
    for (size_t i = 0; i < k; ++i) {
      g[i] += mean[i];
      for (size_t j = 0; j <= i; ++j) h[i * k + j] += mean[i] * mean[j];
    }
  }
  return value;
}

// Sum over every decision of add_decision<kDerivatives, K>, K fixed for the common voice counts.
template <bool kDerivatives, size_t K>
double sum_decisions(const Decisions& d, const double* b, double* g, double* h, double* scratch) {
  double sum = 0.0;
  for (size_t n = 0; n < d.size(); ++n) sum += add_decision<kDerivatives, K>(d, n, b, g, h, scratch);
  return sum;
}

template <bool kDerivatives>
double sum_decisions(const Decisions& d, const double* b, double* g, double* h, double* scratch) {
  switch (d.voice_count()) {
    case 2: return sum_decisions<kDerivatives, 2>(d, b, g, h, scratch);
    case 3: return sum_decisions<kDerivatives, 3>(d, b, g, h, scratch);
    case 4: return sum_decisions<kDerivatives, 4>(d, b, g, h, scratch);
    case 5: return sum_decisions<kDerivatives, 5>(d, b, g, h, scratch);
    case 6: return sum_decisions<kDerivatives, 6>(d, b, g, h, scratch);
    default: return sum_decisions<kDerivatives, 0>(d, b, g, h, scratch);
  }
}

size_t largest_decision(const Decisions& d) {
  size_t most = 0;
  for (size_t n = 0; n < d.size(); ++n) most = std::max(most, d.candidates(n));
  return most;
}

}  // namespace

double log_likelihood(const Decisions& d, const std::vector<double>& b) {
  std::vector<double> scratch(largest_decision(d) * (d.voice_count() + 1) + d.voice_count());
  return sum_decisions<false>(d, b.data(), nullptr, nullptr, scratch.data());
}

LogLikelihood log_likelihood_derivatives(const Decisions& d, const std::vector<double>& b) {
  const size_t k = d.voice_count();
  LogLikelihood out;
  out.gradient.assign(k, 0.0);
  out.hessian.assign(k * k, 0.0);
  std::vector<double> scratch(largest_decision(d) * (k + 1) + k);
  out.value = sum_decisions<true>(d, b.data(), out.gradient.data(), out.hessian.data(), scratch.data());
  for (size_t i = 0; i < k; ++i)  // the lower triangle was summed: mirror it
    for (size_t j = i + 1; j < k; ++j) out.hessian[i * k + j] = out.hessian[j * k + i];
  return out;
}

double null_log_likelihood(const Decisions& d) {
  double sum = 0.0;
  for (size_t n = 0; n < d.size(); ++n) sum -= std::log(static_cast<double>(d.candidates(n)));
  return sum;
}

std::vector<double> choice_probabilities(const Decisions& d, size_t n, const std::vector<double>& b) {
  const size_t k = d.voice_count(), cn = d.candidates(n);
  std::vector<double> u(cn);
  double top = -std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < cn; ++c) {
    double s = 0.0;
    for (size_t m = 0; m < k; ++m) s -= b[m] * (d.row(n, c)[m] - d.row(n, d.chosen(n))[m]);
    top = std::max(top, u[c] = s);
  }
  double total = 0.0;
  for (double& x : u) total += (x = std::exp(x - top));
  for (double& x : u) x /= total;
  return u;
}

size_t predicted_choice(const Decisions& d, size_t n, const std::vector<double>& b) {
  size_t best = 0;
  double best_score = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < d.candidates(n); ++c) {
    double s = 0.0;
    for (size_t m = 0; m < d.voice_count(); ++m) s += b[m] * d.row(n, c)[m];
    if (s < best_score) {
      best_score = s;
      best = c;
    }
  }
  return best;
}

Subspace Subspace::whole(size_t k) {
  Subspace s;
  s.offset.assign(k, 0.0);
  for (size_t i = 0; i < k; ++i) {
    s.basis.emplace_back(k, 0.0);
    s.basis.back()[i] = 1.0;
  }
  return s;
}

std::vector<double> Subspace::point(const std::vector<double>& z) const {
  std::vector<double> b = offset;
  for (size_t j = 0; j < basis.size(); ++j)
    for (size_t i = 0; i < b.size(); ++i) b[i] += basis[j][i] * z[j];
  return b;
}

Maximum maximize(const Decisions& d, const Subspace& s, std::vector<double> z0, NewtonOptions o) {
  const size_t k = d.voice_count(), dim = s.dim();
  Maximum m;
  m.z = z0.empty() ? std::vector<double>(dim, 0.0) : std::move(z0);
  std::vector<double> l, g(dim), a(dim * dim);
  std::vector<std::vector<double>> path;  // the iterates in b, to tell a rise without end
  // The information in z, -N^T H N, from the Hessian in b.
  const auto information_in_z = [&](const LogLikelihood& at, std::vector<double>& out) {
    out.assign(dim * dim, 0.0);
    for (size_t i = 0; i < dim; ++i)
      for (size_t j = 0; j < dim; ++j) {
        double x = 0.0;
        for (size_t r = 0; r < k; ++r)
          for (size_t c = 0; c < k; ++c) x -= s.basis[i][r] * at.hessian[r * k + c] * s.basis[j][c];
        out[i * dim + j] = x;
      }
  };
  // The value and derivatives at the current z: each accepted step's are those of its trial
  // point, so every iteration evaluates the likelihood once.
  m.b = s.point(m.z);
  LogLikelihood f = log_likelihood_derivatives(d, m.b);
  for (m.iterations = 0; m.iterations < o.max_iterations; ++m.iterations) {
    path.push_back(m.b);
    m.log_likelihood = f.value;
    // The gradient and the information in z: N^T g and -N^T H N.
    for (size_t i = 0; i < dim; ++i) {
      g[i] = 0.0;
      for (size_t r = 0; r < k; ++r) g[i] += s.basis[i][r] * f.gradient[r];
    }
    information_in_z(f, a);
    m.information = a;
    if (dim == 0) {
      m.status = Maximum::Status::kFinite;
      return m;
    }
    if (!cholesky(a, dim, l)) {
      // No curvature in some direction. With a gradient along it, the likelihood rises without
      // end (the probabilities are already 0 or 1 there); without, the direction is flat.
      double gg = 0.0;
      for (double x : g) gg += x * x;
      m.status = Maximum::Status::kSingular;
      if (path.size() > 3 || gg > 0.0) break;  // judged below from the path
      return m;
    }
    const std::vector<double> step = cholesky_solve(l, dim, g);
    double decrement = 0.0;
    for (size_t i = 0; i < dim; ++i) decrement += g[i] * step[i];
    if (!(decrement * 0.5 > o.tolerance)) {
      m.status = Maximum::Status::kFinite;
      if (!o.polish) break;
      std::vector<double> last(dim);
      for (size_t i = 0; i < dim; ++i) last[i] = m.z[i] + step[i];
      const std::vector<double> b_last = s.point(last);
      const LogLikelihood there = log_likelihood_derivatives(d, b_last);
      if (there.value >= f.value - 1e-12 * (1.0 + std::fabs(f.value))) {
        m.z = last;
        m.b = b_last;
        m.log_likelihood = there.value;
        information_in_z(there, m.information);
      }
      break;
    }
    double t = 1.0;
    std::vector<double> trial(dim);
    bool moved = false;
    for (int halvings = 0; halvings < 60; ++halvings, t *= 0.5) {
      for (size_t i = 0; i < dim; ++i) trial[i] = m.z[i] + t * step[i];
      // The full step is taken nearly always: its derivatives are computed with its value, for
      // the next iteration. A shortened step is judged on its value alone.
      const std::vector<double> b_trial = s.point(trial);
      if (halvings == 0) {
        LogLikelihood at = log_likelihood_derivatives(d, b_trial);
        if (at.value >= f.value + 1e-4 * t * decrement) {
          f = std::move(at);
          moved = true;
        }
      } else if (log_likelihood(d, b_trial) >= f.value + 1e-4 * t * decrement) {
        f = log_likelihood_derivatives(d, b_trial);
        moved = true;
      }
      if (moved) break;
    }
    if (!moved) {
      m.status = Maximum::Status::kFinite;  // no step gains: at the maximum to rounding
      break;
    }
    m.z = trial;
    m.b = s.point(m.z);
    m.log_likelihood = f.value;
  }
  // A finite maximum is reached quadratically: the last steps are tiny. Along a separating
  // direction Newton's steps stay of one size while the gain shrinks geometrically, so it may
  // stop on the tolerance far out. The last three steps' direction tells them apart: the
  // likelihood still rises along it, far beyond the point, only when there is no maximum.
  if (path.size() >= 4) {
    const std::vector<double>& before = path[path.size() - 4];
    std::vector<double> r(k);
    double rn = 0.0, bn = 0.0;
    for (size_t i = 0; i < k; ++i) {
      r[i] = m.b[i] - before[i];
      rn += r[i] * r[i];
      bn += m.b[i] * m.b[i];
    }
    rn = std::sqrt(rn);
    bn = std::sqrt(bn);
    if (rn > 1e-4 * (1.0 + bn)) {
      std::vector<double> far(k);
      for (size_t i = 0; i < k; ++i) far[i] = m.b[i] + (10.0 * bn / rn) * r[i];
      if (log_likelihood(d, far) >= m.log_likelihood - 1e-9 * (1.0 + std::fabs(m.log_likelihood))) {
        m.status = Maximum::Status::kUnbounded;
        for (double& x : r) x /= rn;
        m.rising = r;
        return m;
      }
    }
  }
  return m;
}

}  // namespace aif::fit
