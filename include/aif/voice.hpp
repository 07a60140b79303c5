// A "voice" of the polyphonic objective (sec 9), shaped like a Nav2 DWB trajectory critic:
// prepare() once per planning step for shared work, score() per candidate rollout (the raw
// term J_m; lower is better), and a weight w_m read from config. The planner only sums
// w_m * J_m; adding a voice needs no change to it.
#pragma once

#include <string>

#include "aif/belief.hpp"
#include "aif/math.hpp"
#include "aif/observation.hpp"
#include "aif/rollout.hpp"

namespace aif {

// What every voice may read at one planning step.
struct PlanningContext {
  const Belief& belief;
  const Observation& observation;
  Vec2 goal;
  // +1 / -1 when the plant blocked the last step while driving forward / backward, else 0.
  int blocked_direction = 0;
};

class Voice {
 public:
  Voice(std::string name, double weight, bool enabled)
      : name_(std::move(name)), weight_(weight), enabled_(enabled) {}
  virtual ~Voice() = default;

  const std::string& name() const { return name_; }
  double weight() const { return weight_; }
  bool enabled() const { return enabled_; }
  void set_weight(double w) { weight_ = w; }
  void set_enabled(bool e) { enabled_ = e; }

  virtual void prepare(const PlanningContext&) {}
  virtual double score(const Rollout& rollout, const PlanningContext& context) const = 0;

 private:
  std::string name_;
  double weight_;
  bool enabled_;
};

}  // namespace aif
