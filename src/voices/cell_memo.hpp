// Per-planning-step memo of a per-cell quantity (a window mean). The nine rollouts start from
// the same state and overlap heavily, so most window means are asked for several times in one
// step; prepare() starts a new step, and values from an earlier step are never returned.
#pragma once

#include <cstdint>
#include <vector>

namespace aif {

class CellMemo {
 public:
  // Starts a new planning step over a grid of `cells` cells.
  void begin_step(size_t cells) {
    if (stamp_.size() != cells || now_ == UINT32_MAX) {
      stamp_.assign(cells, 0);
      value_.assign(cells, 0.0);
      now_ = 0;
    }
    ++now_;
  }

  template <typename Compute>
  double get(int cell, Compute&& compute) {
    const auto k = static_cast<size_t>(cell);
    if (k >= stamp_.size()) return compute();  // no begin_step() for this grid: no memo
    if (stamp_[k] != now_) {
      stamp_[k] = now_;
      value_[k] = compute();
    }
    return value_[k];
  }

 private:
  std::vector<uint32_t> stamp_;
  std::vector<double> value_;
  uint32_t now_ = 0;
};

}  // namespace aif
