#include "aif/fit/separation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "fit/simplex.hpp"

namespace aif::fit {

namespace {

// Every comparison x_n(c) = J_n(c) - J_n(y_n), c != y_n, not all zero, with each voice's column
// divided by its largest |x| (so the programs see numbers of one size).
struct Comparisons {
  size_t k = 0;
  std::vector<double> x;      // count x k, scaled
  std::vector<double> scale;  // k: the divisor of each column (1 for a column of zeros)
  size_t ties = 0;
  size_t count() const { return k ? x.size() / k : 0; }
  const double* row(size_t i) const { return x.data() + i * k; }
  double dot(size_t i, const std::vector<double>& b) const {
    double s = 0.0;
    for (size_t m = 0; m < k; ++m) s += row(i)[m] * b[m];
    return s;
  }
};

Comparisons comparisons(const Decisions& d) {
  Comparisons out;
  out.k = d.voice_count();
  out.scale.assign(out.k, 0.0);
  for (size_t n = 0; n < d.size(); ++n) {
    const double* y = d.row(n, d.chosen(n));
    for (size_t c = 0; c < d.candidates(n); ++c) {
      if (c == d.chosen(n)) continue;
      bool zero = true;
      for (size_t m = 0; m < out.k; ++m) zero = zero && d.row(n, c)[m] == y[m];
      if (zero) {
        ++out.ties;
        continue;
      }
      for (size_t m = 0; m < out.k; ++m) {
        const double dx = d.row(n, c)[m] - y[m];
        out.x.push_back(dx);
        out.scale[m] = std::max(out.scale[m], std::fabs(dx));
      }
    }
  }
  for (double& s : out.scale) s = s > 0.0 ? s : 1.0;
  for (size_t i = 0; i < out.count(); ++i)
    for (size_t m = 0; m < out.k; ++m) out.x[i * out.k + m] /= out.scale[m];
  return out;
}

// A cutting-plane loop: `solve_over` solves the program over the working set of comparisons and
// returns its point; `violation` says how far a comparison is violated there (> 0: violated).
// The worst violated are added until none is, so the point is optimal over them all.
template <class Solve, class Violation>
std::vector<double> cutting_planes(const Comparisons& cs, std::vector<size_t> working, Solve solve_over,
                                   Violation violation) {
  std::vector<double> point;
  std::vector<char> in(cs.count(), 0);
  for (size_t i : working) in[i] = 1;
  for (int round = 0; round < 500; ++round) {
    point = solve_over(working);
    if (point.empty()) return point;
    std::vector<std::pair<double, size_t>> worst;
    for (size_t i = 0; i < cs.count(); ++i) {
      if (in[i]) continue;
      const double v = violation(i, point);
      if (v > 1e-10) worst.emplace_back(v, i);
    }
    if (worst.empty()) return point;
    const size_t take = std::min<size_t>(worst.size(), 40);
    std::partial_sort(worst.begin(), worst.begin() + static_cast<long>(take), worst.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t j = 0; j < take; ++j) {
      in[worst[j].second] = 1;
      working.push_back(worst[j].second);
    }
  }
  return point;
}

// The first comparisons to hold: `count` spread evenly over them all.
std::vector<size_t> spread(size_t total, size_t count) {
  std::vector<size_t> out;
  if (total == 0) return out;
  const size_t step = std::max<size_t>(1, total / count);
  for (size_t i = 0; i < total; i += step) out.push_back(i);
  return out;
}

}  // namespace

Separation find_separation(const Decisions& d) {
  const Comparisons cs = comparisons(d);
  Separation out;
  out.ties = cs.ties;
  out.comparisons = cs.count() + cs.ties;
  const size_t k = cs.k;
  if (cs.count() == 0 || k == 0) return out;
  // Variables u = b + 1 in [0, 2] (k of them) and s = t + big >= 0: every right-hand side is then
  // >= 0 and x = 0 is feasible. Rows: -x . u + s <= big - sum x; u_m <= 2; s <= 2 big.
  double big = 1.0;
  for (size_t i = 0; i < cs.count(); ++i) {
    double l1 = 0.0;
    for (size_t m = 0; m < k; ++m) l1 += std::fabs(cs.row(i)[m]);
    big = std::max(big, l1 + 1.0);
  }
  auto solve_over = [&](const std::vector<size_t>& working) {
    LinearProgram lp;
    lp.variables = k + 1;
    for (size_t i : working) {
      std::vector<double> r(k + 1);
      double sum = 0.0;
      for (size_t m = 0; m < k; ++m) {
        r[m] = -cs.row(i)[m];
        sum += cs.row(i)[m];
      }
      r[k] = 1.0;
      lp.rows.push_back(r);
      lp.rhs.push_back(big - sum);
    }
    for (size_t m = 0; m <= k; ++m) {
      std::vector<double> r(k + 1, 0.0);
      r[m] = 1.0;
      lp.rows.push_back(r);
      lp.rhs.push_back(m < k ? 2.0 : 2.0 * big);
    }
    lp.objective.assign(k + 1, 0.0);
    lp.objective[k] = 1.0;
    const LinearProgramSolution sol = solve(lp);
    std::vector<double> bt(k + 1);
    for (size_t m = 0; m < k; ++m) bt[m] = sol.x[m] - 1.0;
    bt[k] = sol.x[k] - big;
    return bt;
  };
  auto violation = [&](size_t i, const std::vector<double>& bt) {
    double s = 0.0;
    for (size_t m = 0; m < k; ++m) s += cs.row(i)[m] * bt[m];
    return bt[k] - s;
  };
  const std::vector<double> bt = cutting_planes(cs, spread(cs.count(), 64), solve_over, violation);
  out.margin = bt[k];
  out.separated = bt[k] > 1e-9;
  out.direction.resize(k);
  for (size_t m = 0; m < k; ++m) out.direction[m] = bt[m] / cs.scale[m];
  return out;
}

std::vector<RatioRange> consistent_ratios(const Decisions& d, size_t reference, const std::vector<double>& inside) {
  const Comparisons cs = comparisons(d);
  const size_t k = cs.k;
  std::vector<RatioRange> out(k);
  out[reference] = {1.0, 1.0, true, true};
  // In scaled units b'_m = b_m s_m, normalised so b'_ref = 1: the point p' inside.
  std::vector<double> p(k);
  for (size_t m = 0; m < k; ++m) p[m] = inside[m] * cs.scale[m];
  const double pr = p[reference];
  for (double& x : p) x /= pr;
  std::vector<size_t> free;  // the voices other than the reference
  for (size_t m = 0; m < k; ++m)
    if (m != reference) free.push_back(m);
  const size_t nf = free.size();
  // b'_j = p'_j + y+_j - y-_j with 0 <= y+-_j <= box: each comparison x . b' >= 0 reads
  // -sum_j x_j (y+_j - y-_j) <= x . p' (>= 0, as p' is inside).
  double box = 1.0;
  for (double x : p) box = std::max(box, std::fabs(x));
  box *= 1e6;
  for (size_t f = 0; f < nf; ++f) {
    for (int sense : {-1, +1}) {
      auto solve_over = [&](const std::vector<size_t>& working) {
        LinearProgram lp;
        lp.variables = 2 * nf;
        for (size_t i : working) {
          std::vector<double> r(2 * nf);
          for (size_t j = 0; j < nf; ++j) {
            r[j] = -cs.row(i)[free[j]];
            r[nf + j] = cs.row(i)[free[j]];
          }
          lp.rows.push_back(r);
          lp.rhs.push_back(std::max(0.0, cs.dot(i, p)));
        }
        for (size_t j = 0; j < 2 * nf; ++j) {
          std::vector<double> r(2 * nf, 0.0);
          r[j] = 1.0;
          lp.rows.push_back(r);
          lp.rhs.push_back(box);
        }
        lp.objective.assign(2 * nf, 0.0);
        lp.objective[f] = sense;
        lp.objective[nf + f] = -sense;
        const LinearProgramSolution sol = solve(lp);
        std::vector<double> b = p;
        for (size_t j = 0; j < nf; ++j) b[free[j]] += sol.x[j] - sol.x[nf + j];
        return b;
      };
      auto violation = [&](size_t i, const std::vector<double>& b) { return -cs.dot(i, b); };
      // Start from the comparisons nearest to binding at p'.
      std::vector<size_t> order(cs.count());
      std::iota(order.begin(), order.end(), 0);
      const size_t first = std::min<size_t>(order.size(), 64);
      std::partial_sort(order.begin(), order.begin() + static_cast<long>(first), order.end(),
                        [&](size_t a, size_t b) { return cs.dot(a, p) < cs.dot(b, p); });
      order.resize(first);
      const std::vector<double> b = cutting_planes(cs, order, solve_over, violation);
      const size_t m = free[f];
      const double ratio = b[m] / cs.scale[m] * cs.scale[reference];  // b_m / b_ref
      const bool at_box = std::fabs(b[m] - p[m]) >= 0.999 * box;
      if (sense > 0) {
        out[m].upper = ratio;
        out[m].upper_bounded = !at_box;
      } else {
        out[m].lower = ratio;
        out[m].lower_bounded = !at_box;
      }
    }
  }
  return out;
}

}  // namespace aif::fit
