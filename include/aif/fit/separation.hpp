// Perfect separation: when some coefficients b make every observed choice the strict minimum of
// b . J (the data of an argmin agent, whatever its weights), the likelihood rises towards 1 as b
// grows along them and has no finite maximum: the precision is unbounded. What the choices do
// pin down then is the region of coefficients consistent with every one of them,
//
//   C = { b : b . (J_n(c) - J_n(y_n)) >= 0 for every decision n and candidate c },
//
// a convex cone; the weight ratios are bounded by linear programs over it.
#pragma once

#include <cstddef>
#include <vector>

#include "aif/fit/decisions.hpp"

namespace aif::fit {

struct Separation {
  // Some b makes every observed choice the strict minimum (except ties, below).
  bool separated = false;
  // max over b with |b_k| s_k <= 1 of min_n,c b . x_n(c) (s_k: voice k's largest |x|): > 0 when
  // separated, the worst choice's margin at the best b.
  double margin = 0.0;
  std::vector<double> direction;  // that b (in the voices' own units)
  // Candidates equal to the chosen one in every voice: no b makes the choice strict over them,
  // and no b changes their odds, so they are left out of the check.
  size_t ties = 0;
  size_t comparisons = 0;  // the (decision, other candidate) pairs checked
};

// The linear program max t s.t. b . x_n(c) >= t, |b_k| s_k <= 1, solved by adding the most
// violated comparisons to a small working set until none is violated.
Separation find_separation(const Decisions& d);

// The bounds of b_k / b_reference over C with b_reference > 0, for each voice k (the reference's
// own entry is 1). `inside` is a point strictly inside C with a positive reference coefficient
// (find_separation's direction). A bound C does not limit has `*_bounded` false.
struct RatioRange {
  double lower = 0.0, upper = 0.0;
  bool lower_bounded = true, upper_bounded = true;
};
std::vector<RatioRange> consistent_ratios(const Decisions& d, size_t reference, const std::vector<double>& inside);

}  // namespace aif::fit
