#include "aif/fit/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fit/conditional_logit.hpp"
#include "aif/fit/separation.hpp"

namespace aif::fit {

HeldOut cross_validate(const Decisions& d, int folds, const std::vector<double>& start) {
  HeldOut out;
  const std::vector<int> episodes = d.episodes();
  if (episodes.size() < 2 || folds < 2) return out;
  out.folds = std::min<int>(folds, static_cast<int>(episodes.size()));
  std::map<int, int> fold_of;
  for (size_t i = 0; i < episodes.size(); ++i) fold_of[episodes[i]] = static_cast<int>(i) % out.folds;
  size_t agreed = 0;
  double log_likelihood = 0.0;
  for (int f = 0; f < out.folds; ++f) {
    const Decisions train = d.where([&](int e) { return fold_of[e] != f; });
    const Decisions test = d.where([&](int e) { return fold_of[e] == f; });
    // A finite maximum where there is one; else, when the fold's choices separate, the b that
    // makes them strict by the widest margin (the likelihood of a direction is not defined).
    const Maximum m = maximize(train, Subspace::whole(train.voice_count()), start);
    std::vector<double> b = m.b;
    if (m.status != Maximum::Status::kFinite) {
      out.log_likelihood_defined = false;
      const Separation sep = find_separation(train);
      if (sep.separated) b = sep.direction;
    }
    for (size_t n = 0; n < test.size(); ++n)
      if (predicted_choice(test, n, b) == test.chosen(n)) ++agreed;
    if (out.log_likelihood_defined) log_likelihood += fit::log_likelihood(test, b);
    out.decisions += test.size();
  }
  out.agreement = out.decisions ? static_cast<double>(agreed) / static_cast<double>(out.decisions) : 0.0;
  out.mean_log_likelihood = out.log_likelihood_defined && out.decisions ? log_likelihood / static_cast<double>(out.decisions) : 0.0;
  return out;
}

}  // namespace aif::fit
