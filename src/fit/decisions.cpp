#include "aif/fit/decisions.hpp"

#include <algorithm>
#include <stdexcept>

namespace aif::fit {

void Decisions::add(const double* scores, size_t candidates, size_t chosen, int episode) {
  if (candidates < 2) throw std::invalid_argument("a decision needs at least two candidates");
  if (chosen >= candidates) throw std::invalid_argument("the chosen candidate is not among the candidates");
  scores_.insert(scores_.end(), scores, scores + candidates * voices_.size());
  start_.push_back(start_.back() + candidates);
  chosen_.push_back(chosen);
  episode_.push_back(episode);
}

void Decisions::append(const Decisions& other) {
  if (other.voices_ != voices_) throw std::invalid_argument("decisions over other voices");
  for (size_t n = 0; n < other.size(); ++n) add(other.row(n, 0), other.candidates(n), other.chosen(n), other.episode(n));
}

Decisions Decisions::with_voices(const std::vector<size_t>& keep) const {
  std::vector<std::string> names;
  for (size_t k : keep) names.push_back(voices_.at(k));
  Decisions out(names);
  std::vector<double> rows;
  for (size_t n = 0; n < size(); ++n) {
    rows.clear();
    for (size_t c = 0; c < candidates(n); ++c)
      for (size_t k : keep) rows.push_back(row(n, c)[k]);
    out.add(rows.data(), candidates(n), chosen_[n], episode_[n]);
  }
  return out;
}

std::vector<int> Decisions::episodes() const {
  std::vector<int> out = episode_;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool Decisions::varies(size_t k) const {
  for (size_t n = 0; n < size(); ++n)
    for (size_t c = 1; c < candidates(n); ++c)
      if (row(n, c)[k] != row(n, 0)[k]) return true;
  return false;
}

}  // namespace aif::fit
