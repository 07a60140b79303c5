// Held-out agreement: k-fold cross-validation by episode. The episodes (sorted) go to folds in
// turn (the i-th to fold i mod k), so decisions of one episode, which share a room and a path,
// are never split between the fit and its test. Each fold is fitted on the others and scored on
// its own decisions: top-1 agreement (the candidate the fitted b makes the argmin is the one the
// agent chose) and the mean log-likelihood per decision.
#pragma once

#include <cstddef>
#include <vector>

#include "aif/fit/decisions.hpp"

namespace aif::fit {

struct HeldOut {
  int folds = 0;          // 0: fewer than two episodes, nothing held out
  size_t decisions = 0;   // scored, over all folds
  double agreement = 0.0; // fraction of held-out decisions predicted
  // Mean held-out log-likelihood per decision; not defined (false) when a fold's training data
  // are separated (its b has no finite size, only a direction: the agreement is that b's).
  double mean_log_likelihood = 0.0;
  bool log_likelihood_defined = true;
};

// `start`: where each fold's Newton iteration starts (the whole data's maximum is near every
// fold's; empty: b = 0).
HeldOut cross_validate(const Decisions& d, int folds = 5, const std::vector<double>& start = {});

}  // namespace aif::fit
