#include "fit/intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/cholesky.hpp"

namespace aif::fit {

size_t precision_index(const Decisions& d) { return d.voice_count(); }

double parameter_value(const std::vector<double>& b, size_t p, const Reference& ref) {
  if (p == b.size()) return b[ref.voice] / ref.weight;
  if (p == ref.voice) return ref.weight;
  return ref.weight * b[p] / b[ref.voice];
}

std::vector<double> parameter_gradient(const std::vector<double>& b, size_t p, const Reference& ref) {
  std::vector<double> g(b.size(), 0.0);
  const size_t r = ref.voice;
  if (p == b.size()) {
    g[r] = 1.0 / ref.weight;
  } else if (p != r) {
    g[p] = ref.weight / b[r];
    g[r] = -ref.weight * b[p] / (b[r] * b[r]);
  }
  return g;
}

Subspace fixing(size_t k, size_t p, double v, const Reference& ref) {
  Subspace s;
  s.offset.assign(k, 0.0);
  const size_t r = ref.voice;
  for (size_t j = 0; j < k; ++j) {
    if (j == r || j == p) continue;
    s.basis.emplace_back(k, 0.0);
    s.basis.back()[j] = 1.0;
  }
  if (p == k) {
    s.offset[r] = v * ref.weight;  // b_r = beta w_r
  } else {
    std::vector<double> e(k, 0.0);  // b_p = (v / w_r) b_r, b_r free
    e[r] = 1.0;
    e[p] = v / ref.weight;
    s.basis.push_back(e);
  }
  return s;
}

std::vector<double> coordinates_near(const std::vector<double>& b, size_t p, const Reference& ref) {
  std::vector<double> z;
  const size_t k = b.size(), r = ref.voice;
  for (size_t j = 0; j < k; ++j)
    if (j != r && j != p) z.push_back(b[j]);
  if (p != k) z.push_back(b[r]);
  return z;
}

double standard_error(const std::vector<double>& b, const std::vector<double>& information, size_t p,
                      const Reference& ref) {
  const size_t k = b.size();
  std::vector<double> l;
  if (!cholesky(information, k, l)) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> g = parameter_gradient(b, p, ref);
  const std::vector<double> x = cholesky_solve(l, k, g);
  double var = 0.0;
  for (size_t i = 0; i < k; ++i) var += g[i] * x[i];
  return std::sqrt(std::max(0.0, var));
}

namespace {

// The profile's deviance at v, warm-started (and updated) from z.
double deviance_at(const Decisions& d, const Maximum& best, size_t p, const Reference& ref, double v,
                   std::vector<double>& z) {
  // The deviance is wanted to about 1e-6 (the interval's end to 1e-4 of its root): a looser
  // tolerance than the maximum's, and no polishing step.
  NewtonOptions o;
  o.tolerance = 1e-7;
  o.polish = false;
  const Maximum m = maximize(d, fixing(d.voice_count(), p, v, ref), z, o);
  if (m.status == Maximum::Status::kFinite || m.status == Maximum::Status::kNoProgress) z = m.z;
  return std::max(0.0, 2.0 * (best.log_likelihood - m.log_likelihood));
}

}  // namespace

ProfileInterval profile_interval(const Decisions& d, const Maximum& best, size_t p, const Reference& ref, double se) {
  ProfileInterval out;
  const double theta = parameter_value(best.b, p, ref);
  out.curve.push_back({theta, 0.0});
  const double target = std::sqrt(kChiSquare95);  // the signed root sqrt(D) is near linear in v
  const double h0 = std::isfinite(se) && se > 0.0 ? se : std::max(1e-3, 0.1 * std::fabs(theta));
  // Each search starts where the quadratic model puts the profile's maximum: b + Sigma g (v -
  // theta) / (g^T Sigma g), with Sigma the inverse information and g theta's gradient. The
  // constraint is linear in b, so that point is right to second order, and Newton needs a step
  // or two from it instead of several.
  const size_t k = best.b.size();
  std::vector<double> shift(k, 0.0), l;
  if (best.information.size() == k * k && cholesky(best.information, k, l)) {
    const std::vector<double> g = parameter_gradient(best.b, p, ref);
    shift = cholesky_solve(l, k, g);
    double variance = 0.0;
    for (size_t i = 0; i < k; ++i) variance += g[i] * shift[i];
    for (double& x : shift) x = variance > 0.0 ? x / variance : 0.0;
  }
  const auto start_for = [&](double v) {
    std::vector<double> b = best.b;
    for (size_t i = 0; i < k; ++i) b[i] += shift[i] * (v - theta);
    return coordinates_near(b, p, ref);
  };
  for (int side : {-1, +1}) {
    double v = theta + side * kZ95 * h0;
    std::vector<double> z = start_for(v);
    // Secant steps on sqrt(D) from (theta, 0), kept inside a bracket once one is found.
    double v_in = theta, r_in = 0.0;  // the farthest point known inside (D < 3.84)
    double v_out = std::numeric_limits<double>::quiet_NaN(), r_out = 0.0;  // the nearest known outside
    bool found = false;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double dev = deviance_at(d, best, p, ref, v, z);
      const double r = std::sqrt(dev);
      out.curve.push_back({v, dev});
      if (std::fabs(r - target) < 1e-4) {
        found = true;
        break;
      }
      if (r < target) {
        v_in = v;
        r_in = r;
      } else {
        v_out = v;
        r_out = r;
      }
      double next;
      if (std::isnan(v_out)) {
        // Not yet past the threshold: extrapolate along the secant, at least doubling the step.
        const double slope = (r - 0.0) / (v - theta);
        next = slope * side > 0.0 ? theta + (target / slope) : v + (v - theta);
        if ((next - theta) * side < 2.0 * (v - theta) * side && r < 0.5 * target) next = theta + 2.0 * (v - theta);
        if (std::fabs(next - theta) > 1e6 * h0) break;  // never reaches it: unbounded this side
      } else {
        next = v_in + (target - r_in) * (v_out - v_in) / (r_out - r_in);
        // Keep strictly inside the bracket (bisect when the secant lands on its ends).
        const double lo = std::min(v_in, v_out), hi = std::max(v_in, v_out), w = hi - lo;
        if (!(next > lo + 0.01 * w && next < hi - 0.01 * w)) next = 0.5 * (v_in + v_out);
        if (w < 1e-10 * (1.0 + std::fabs(theta))) {
          v = next;
          found = true;
          break;
        }
      }
      v = next;
    }
    if (side < 0) {
      out.lower = v;
      out.lower_bounded = found;
    } else {
      out.upper = v;
      out.upper_bounded = found;
    }
  }
  // A few more points for the curve a figure draws: 1 and 3 standard errors each side.
  for (double z : {-3.0, -1.0, 1.0, 3.0}) {
    const double v = theta + z * h0;
    std::vector<double> start = start_for(v);
    out.curve.push_back({v, deviance_at(d, best, p, ref, v, start)});
  }
  std::sort(out.curve.begin(), out.curve.end(), [](const ProfilePoint& a, const ProfilePoint& b) { return a.value < b.value; });
  return out;
}

}  // namespace aif::fit
