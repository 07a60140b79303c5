#include "aif/planner.hpp"

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "aif/error.hpp"
#include "planner/policy_posterior.hpp"

namespace aif {

Planner::Planner(const Config& config, std::vector<Primitive> primitives,
                 const VoiceRegistry& registry)
    : primitives_(std::move(primitives)),
      voices_(registry.make_listed(config)),
      precision_(config.planner.precision),
      horizon_(config.planner.horizon),
      dt_(config.world.dt),
      drag_floor_(config.plant.drag_floor) {
  // Rollouts imagine exactly the command the plant will receive.
  for (Primitive& p : primitives_)
    p.command = clip_command(p.command, config.plant.v_cmd_max, config.plant.omega_cmd_max);
  rollouts_.resize(primitives_.size());
  for (size_t k = 0; k < primitives_.size(); ++k) rollouts_[k].primitive = static_cast<int>(k);
  // Turn rates equal to the bit (a -0 turns apart from a +0 in the last bit of a zero).
  const auto bits = [](double x) { return std::bit_cast<uint64_t>(x); };
  for (const Primitive& p : primitives_) {
    size_t g = 0;
    while (g < turn_rates_.size() && bits(turn_rates_[g]) != bits(p.command.omega)) ++g;
    if (g == turn_rates_.size()) turn_rates_.push_back(p.command.omega);
    path_of_.push_back(g);
  }
  heading_paths_.resize(turn_rates_.size());
  // validate_config says the same to a config file; this guards a Config built in code.
  if (config.planner.selection == Selection::kSoftmax && !precision_)
    throw InputError("config: planner.selection: softmax selection needs planner.precision (beta > 0)");
}

void Planner::add_voice(std::unique_ptr<Voice> voice) {
  // Moving a vector keeps its buffer, so whoever views the old scores still reads live memory.
  retired_.push_back(std::move(evaluation_));
  evaluation_ = Evaluation{};
  voices_.push_back(std::move(voice));
}

Voice* Planner::find_voice(const std::string& name) {
  for (auto& v : voices_)
    if (v->name() == name) return v.get();
  return nullptr;
}

namespace {

std::string overflow_message(const Voice& v, double raw, const std::string& primitive) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "score %g for primitive \"%s\", times its weight %g, overflows", raw,
                primitive.c_str(), v.weight());
  return "voice \"" + v.name() + "\": " + buf +
         " the total J to inf; scores must stay far below 1e300 in magnitude";
}

}  // namespace

const Evaluation& Planner::evaluate(const PlanningContext& ctx, const MotionParams& model) {
  const size_t nk = primitives_.size(), nm = voices_.size();
  Evaluation& e = evaluation_;
  e.resize(nk, nm);
  // With a profile, one clock read at each boundary: the end of one part is the start of the next.
  StepProfile::Clock::time_point mark{};
  if (profile_) mark = StepProfile::Clock::now();
  const auto lap = [&] {
    const auto t = StepProfile::Clock::now();
    const double seconds = std::chrono::duration<double>(t - mark).count();
    mark = t;
    return seconds;
  };
  active_.clear();
  for (size_t m = 0; m < nm; ++m)
    if (voices_[m]->enabled()) {
      voices_[m]->prepare(ctx);
      if (profile_) profile_->add_voice(active_.size(), voices_[m]->name(), lap());
      active_.push_back({m, voices_[m]->weight()});
    }
  const PlanarState& start = ctx.belief.mu;
  const double cos_start = std::cos(start.theta), sin_start = std::sin(start.theta);
  for (size_t g = 0; g < turn_rates_.size(); ++g)
    trace_headings(heading_paths_[g], model, start, turn_rates_[g], horizon_, dt_, cos_start,
                   sin_start);
  for (size_t k = 0; k < nk; ++k) {
    Rollout& r = rollouts_[k];
    roll_out_along(r, heading_paths_[path_of_[k]], model, start, primitives_[k].command, dt_,
                   drag_floor_);
    locate_cells(r, ctx.belief.grid);
  }
  if (profile_) profile_->rollout_seconds += lap();
  // Voice by voice, each over every candidate: each candidate's total still sums its voices in
  // the listed order (the same sum, bit for bit, as candidate by candidate), and a profile can
  // time each voice whole. So a voice scores all candidates before the next voice scores any,
  // and of several errors the first voice's (at its first failing candidate) is the one thrown.
  for (size_t slot = 0; slot < active_.size(); ++slot) {
    const ActiveVoice& a = active_[slot];
    const size_t m = a.index;
    const Voice& v = *voices_[m];
    for (size_t k = 0; k < nk; ++k) {
      const double raw = v.score(rollouts_[k], ctx);
      const double before = e.total[k];
      e.raw_scores[k * nm + m] = raw;
      e.weighted_scores[k * nm + m] = a.weight * raw;
      e.total[k] += a.weight * raw;
      // A finite score too large for the sum would make every total inf and the choice
      // arbitrary, without a word: an error naming the voice (a NaN or inf score is not one,
      // see below).
      if (std::isfinite(raw) && std::isfinite(before) && !std::isfinite(e.total[k]))
        throw std::overflow_error(overflow_message(v, raw, primitives_[k].name));
      if (v.vetoes(raw)) e.vetoed[k] = 1;
    }
    if (profile_) profile_->add_voice(slot, v.name(), lap());
  }
  // A NaN compares false with everything, so it would win the argmin at k = 0 and never be
  // displaced by commitment; -inf would always win. Such a candidate is simply not chosen.
  for (size_t k = 0; k < nk; ++k)
    if (!std::isfinite(e.total[k])) e.total[k] = std::numeric_limits<double>::infinity();
  e.best = 0;
  for (size_t k = 1; k < nk; ++k)
    if (e.total[k] < e.total[static_cast<size_t>(e.best)]) e.best = static_cast<int>(k);
  if (precision_) e.entropy = policy_posterior(e.total, *precision_, e.log_q, e.q);
  return e;
}

}  // namespace aif
