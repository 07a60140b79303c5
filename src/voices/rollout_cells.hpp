// The cells a rollout has already passed through, for the "new to the rollout" rules of the
// epistemic (sec 9.3) and memory (sec 9.5) voices. Horizons are short, so a linear scan over a
// small inline buffer beats any set and keeps the per-candidate path free of allocations.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

namespace aif {

class RolloutCells {
 public:
  // True the first time `cell` is offered.
  bool first_visit(int cell) {
    const auto end = inline_.begin() + count_;
    if (std::find(inline_.begin(), end, cell) != end) return false;
    if (std::find(overflow_.begin(), overflow_.end(), cell) != overflow_.end()) return false;
    if (count_ < static_cast<int>(inline_.size())) inline_[static_cast<size_t>(count_++)] = cell;
    else overflow_.push_back(cell);  // only for horizons longer than the inline buffer
    return true;
  }

 private:
  std::array<int, 32> inline_;  // only the first count_ entries are meaningful
  int count_ = 0;
  std::vector<int> overflow_;
};

}  // namespace aif
