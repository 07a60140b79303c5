// The data a behaviour fit is made of: a list of decisions, each the candidates the agent
// compared (their raw voice scores J_k(c), one row per candidate, one column per voice), the
// index of the candidate it chose, and the episode it came from (cross-validation holds out
// whole episodes). Stored flat, candidates after candidates, so 60,000 decisions of nine
// candidates are one block the likelihood walks in order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace aif::fit {

class Decisions {
 public:
  Decisions() = default;
  explicit Decisions(std::vector<std::string> voices) : voices_(std::move(voices)) {}

  const std::vector<std::string>& voices() const { return voices_; }
  size_t voice_count() const { return voices_.size(); }
  size_t size() const { return chosen_.size(); }
  bool empty() const { return chosen_.empty(); }

  // One decision: `candidates` rows of voice_count() scores each, row-major; `chosen` in
  // [0, candidates). Throws std::invalid_argument on a bad index or fewer than two candidates.
  void add(const double* scores, size_t candidates, size_t chosen, int episode);

  // Every decision of `other`, which has the same voices.
  void append(const Decisions& other);

  size_t candidates(size_t n) const { return start_[n + 1] - start_[n]; }
  size_t chosen(size_t n) const { return chosen_[n]; }
  int episode(size_t n) const { return episode_[n]; }
  // Decision n's candidate c's row of voice_count() scores.
  const double* row(size_t n, size_t c) const { return scores_.data() + (start_[n] + c) * voices_.size(); }
  size_t total_candidates() const { return start_.back(); }

  // The same decisions over some of the voices (indices into voices(), in the order given).
  Decisions with_voices(const std::vector<size_t>& keep) const;
  // The decisions whose episode `take` says to keep.
  template <class Pred>
  Decisions where(Pred take) const {
    Decisions out(voices_);
    for (size_t n = 0; n < size(); ++n)
      if (take(episode_[n])) out.add(row(n, 0), candidates(n), chosen_[n], episode_[n]);
    return out;
  }
  // The distinct episodes, ascending.
  std::vector<int> episodes() const;

  // Whether voice k takes more than one value among the candidates of some decision: a voice
  // that never does adds the same amount to every candidate of every decision, so no weight
  // of it changes any choice's probability (it is not identifiable).
  bool varies(size_t k) const;

 private:
  std::vector<std::string> voices_;
  std::vector<double> scores_;
  std::vector<size_t> start_{0};  // decision n's candidates are rows start_[n] .. start_[n+1)
  std::vector<size_t> chosen_;
  std::vector<int> episode_;
};

}  // namespace aif::fit
