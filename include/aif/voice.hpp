// A "voice" of the polyphonic objective (sec 9), shaped like a Nav2 DWB trajectory critic:
// prepare() once per planning step for shared work, score() per candidate rollout (the raw
// term J_m; lower is better), a weight w_m read from config, and vetoes(), which lets a voice
// declare a candidate unacceptable (the commitment rule of sec 10 then drops it). The planner
// only sums w_m * J_m and asks for vetoes; adding a voice needs no change to it.
#pragma once

#include <string>
#include <utility>

#include "aif/belief.hpp"
#include "aif/math.hpp"
#include "aif/observation.hpp"
#include "aif/rollout.hpp"

namespace aif {

class DistanceField;  // only pointed at here; the voices that read it include its header
struct ObjectBelief;
struct DetectionConfig;

// What every voice may read at one planning step.
struct PlanningContext {
  const Belief& belief;
  const Observation& observation;
  Vec2 goal;
  // +1 / -1 when the plant blocked the last step while driving forward / backward, else 0.
  int blocked_direction = 0;
  // The cost-to-go over the belief map, toward `goal`, when voices.goal.distance is field.
  const DistanceField* field = nullptr;
  // The object search (task.object_known false) while the object is sought and not yet seen:
  // the belief over its place and the detector's model (the epistemic voice's information-gain
  // term, docs/object-search.md). Null in the paper's task, and once the object is tracked.
  const ObjectBelief* object_belief = nullptr;
  const DetectionConfig* detection = nullptr;
};

// The interface the planner sees. The weight and the on/off switch are read and written
// through it, but kept by the implementation, in one place: a built-in voice keeps them in its
// own config block (voices.<name>.weight, .enabled), see ParamVoice below.
class Voice {
 public:
  explicit Voice(std::string name) : name_(std::move(name)) {}
  virtual ~Voice() = default;

  const std::string& name() const { return name_; }
  virtual double weight() const = 0;
  virtual bool enabled() const = 0;
  virtual void set_weight(double w) = 0;
  virtual void set_enabled(bool e) = 0;

  // Once per planning step, before any score(), for work shared by all candidates.
  virtual void prepare(const PlanningContext&) {}
  // The raw term J_m of one candidate; lower is better.
  virtual double score(const Rollout& rollout, const PlanningContext& context) const = 0;
  // True when this raw score (from score()) makes the candidate unacceptable however good its
  // total: a committed primitive that a voice vetoes is dropped (sec 10, "clearly unsafe").
  virtual bool vetoes(double /*raw_score*/) const { return false; }

 private:
  std::string name_;
};

// The parameter block of a voice with no parameters of its own (a Python voice, a test voice).
struct VoiceParams {
  bool enabled = true;
  double weight = 1.0;
};

// A voice whose parameters are one block `Params` with the fields `enabled` and `weight` (every
// voices.<name> config block has them): the block is the only copy of the weight and the
// switch, so a set_weight() is what the next score sum uses.
template <class Params>
class ParamVoice : public Voice {
 public:
  ParamVoice(std::string name, const Params& params) : Voice(std::move(name)), params_(params) {}

  double weight() const final { return params_.weight; }
  bool enabled() const final { return params_.enabled; }
  void set_weight(double w) final { params_.weight = w; }
  void set_enabled(bool e) final { params_.enabled = e; }

 protected:
  Params params_;
};

}  // namespace aif
