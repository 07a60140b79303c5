#include "fit/choices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aif/error.hpp"
#include "aif/outputs.hpp"

namespace aif::fit {

namespace {

// The candidates' raw scores of the planner's last evaluation, over `voices`, row-major.
void candidate_scores(const Episode& episode, int step, const std::vector<std::string>& voices, const std::string& where,
                      std::vector<double>& rows) {
  const Planner& planner = episode.planner();
  const Evaluation& e = planner.last_evaluation();
  std::vector<size_t> index;
  for (const std::string& v : voices) {
    size_t m = 0;
    while (m < planner.voices().size() && planner.voices()[m]->name() != v) ++m;
    if (m == planner.voices().size()) throw InputError(where + ": the planner has no voice " + v);
    index.push_back(m);
  }
  rows.clear();
  rows.reserve(e.candidates * voices.size());
  for (size_t c = 0; c < e.candidates; ++c)
    for (size_t j = 0; j < index.size(); ++j) {
      const double x = e.raw(c, index[j]);
      if (!std::isfinite(x))
        throw InputError(where + ": step " + std::to_string(step) + ": voice " + voices[j] + " scored " +
                         format_double(x) + " for candidate " + std::to_string(c) + ", not a finite number");
      rows.push_back(x);
    }
}

}  // namespace

void ChoiceAssignment::add_nearest(double v_error, double omega_error) {
  const double n = static_cast<double>(++nearest);
  mean_v_error += (v_error - mean_v_error) / n;
  mean_omega_error += (omega_error - mean_omega_error) / n;
  max_v_error = std::max(max_v_error, v_error);
  max_omega_error = std::max(max_omega_error, omega_error);
}

void ChoiceAssignment::append(const ChoiceAssignment& o) {
  const double total = static_cast<double>(nearest + o.nearest);
  if (total > 0) {
    const double a = static_cast<double>(nearest) / total, b = static_cast<double>(o.nearest) / total;
    mean_v_error = a * mean_v_error + b * o.mean_v_error;
    mean_omega_error = a * mean_omega_error + b * o.mean_omega_error;
  }
  nearest += o.nearest;
  primitives += o.primitives;
  max_v_error = std::max(max_v_error, o.max_v_error);
  max_omega_error = std::max(max_omega_error, o.max_omega_error);
}

NearestPrimitive nearest_primitive(const std::vector<Primitive>& primitives, Command u, double v_scale,
                                   double omega_scale) {
  NearestPrimitive best;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < primitives.size(); ++k) {
    const double dv = std::abs(u.v - primitives[k].command.v), dw = std::abs(u.omega - primitives[k].command.omega);
    const double d = (dv / v_scale) * (dv / v_scale) + (dw / omega_scale) * (dw / omega_scale);
    if (d < best_d) {
      best_d = d;
      best = {k, dv, dw};
    }
  }
  return best;
}

void take_choice(const Episode& episode, const StepRecord& r, const std::vector<std::string>& voices, int episode_id,
                 const std::string& where, std::string_view logged_commitment, FolderDecisions& out) {
  if (r.routine) {
    ++out.routine_steps;
    return;
  }
  if (r.planned) {
    add_fresh_decision(episode, r, voices, episode_id, where, out.decisions);
    return;
  }
  if (!r.observed) return;
  if (!logged_commitment.empty() && logged_commitment != "new") return;  // the planner's, not fresh
  std::vector<double> rows;
  candidate_scores(episode, r.step, voices, where, rows);
  const size_t candidates = episode.planner().last_evaluation().candidates;
  size_t chosen = 0;
  if (r.primitive >= 0) {
    chosen = static_cast<size_t>(r.primitive);
    out.assignment.add_exact();
  } else {
    const PlantConfig& plant = episode.config().plant;
    const NearestPrimitive n =
        nearest_primitive(episode.planner().primitives(), r.command, plant.v_cmd_max, plant.omega_cmd_max);
    chosen = n.index;
    if (n.v_error == 0.0 && n.omega_error == 0.0)
      out.assignment.add_exact();
    else
      out.assignment.add_nearest(n.v_error, n.omega_error);
  }
  out.decisions.add(rows.data(), candidates, chosen, episode_id);
}

void add_fresh_decision(const Episode& episode, const StepRecord& r, const std::vector<std::string>& voices,
                        int episode_id, const std::string& where, Decisions& out) {
  if (!r.planned || r.routine || r.commitment != CommitmentReason::kNew) return;
  std::vector<double> rows;
  candidate_scores(episode, r.step, voices, where, rows);
  out.add(rows.data(), episode.planner().last_evaluation().candidates, static_cast<size_t>(r.primitive), episode_id);
}

}  // namespace aif::fit
