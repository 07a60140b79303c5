// aif fit: which voice weights and policy precision explain an agent's choices, and how sure we
// are (docs/fitting.md). Reads run folders (aif run --log-candidates) and eval folders (each
// episode run again), fits the conditional logit of the fresh decisions, and writes
// OUT/fit.json with a figure of the estimates and the profile likelihoods.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/eval/plots.hpp"
#include "aif/files.hpp"
#include "aif/fit/decision_sources.hpp"
#include "aif/fit/voice_fit.hpp"
#include "aif/outputs.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

namespace fs = std::filesystem;
using fit::ParameterEstimate;
using fit::VoiceFit;

struct FitCliOptions {
  std::vector<std::string> folders;
  std::string out = "out/fit";
  std::string voices;  // --voices a,b,c ("" all the planner's)
  std::string reference = "goal";
  int folds = 5;
  bool compare = false;
  bool truth = false;
  bool quiet = false;
};

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) (s += s.empty() ? "" : ", ") += n;
  return s;
}

bool is_fit_output(const fs::directory_entry& entry) {
  return is_output_named(entry, {"fit.json", "fit_estimates.png", "fit_estimates.svg", "fit_profiles.png",
                                 "fit_profiles.svg"});
}
const StagedFolder::Contents kFitFolder{is_fit_output, "a file aif fit writes"};

// A number for JSON, or null where it is not a finite number (an unbounded side).
nlohmann::ordered_json finite_or_null(double x, bool defined = true) {
  return defined && std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

// The true values where the config gives them (--truth): the weights, and the precision of a
// softmax selection (an argmin agent's is infinite: null).
std::vector<double> true_values(const Config& config, const VoiceFit& f) {
  std::vector<double> out;
  for (const std::string& v : f.voices) out.push_back(fit::configured_weight(config, v));
  double precision = std::numeric_limits<double>::quiet_NaN();
  if (config.planner.selection == Selection::kSoftmax && config.planner.precision) precision = *config.planner.precision;
  out.push_back(precision);
  return out;
}

std::string outcome_note(const VoiceFit& f) {
  switch (f.outcome) {
    case VoiceFit::Outcome::kEstimated: return "a finite maximum of the likelihood";
    case VoiceFit::Outcome::kSeparated:
      return "perfect separation: some weights make every observed choice the strict minimum, so the precision "
             "has no finite estimate (it is unbounded, as for an argmin agent); the weights are given as the "
             "region consistent with every choice";
    case VoiceFit::Outcome::kUnbounded:
      return "no finite maximum: the likelihood keeps rising along a direction (quasi-separation); no estimate "
             "is reported";
    case VoiceFit::Outcome::kSingular:
      return "the fitted voices are collinear over these decisions: no unique estimate (fit fewer voices)";
  }
  return "";
}

nlohmann::ordered_json parameter_json(const VoiceFit& f, const ParameterEstimate& e, double truth, bool with_truth) {
  nlohmann::ordered_json j;
  j["name"] = e.name;
  j["fixed"] = e.fixed;
  const bool estimated = f.outcome == VoiceFit::Outcome::kEstimated;
  j["estimate"] = e.fixed || estimated ? finite_or_null(e.estimate) : nullptr;
  j["se"] = estimated && !e.fixed ? finite_or_null(e.se) : nullptr;
  j["lower"] = estimated && e.has_profile ? finite_or_null(e.profile.lower, e.profile.lower_bounded) : nullptr;
  j["upper"] = estimated && e.has_profile ? finite_or_null(e.profile.upper, e.profile.upper_bounded) : nullptr;
  j["wald_lower"] = estimated && !e.fixed ? finite_or_null(e.wald_lower) : nullptr;
  j["wald_upper"] = estimated && !e.fixed ? finite_or_null(e.wald_upper) : nullptr;
  if (f.outcome == VoiceFit::Outcome::kSeparated && !e.fixed)
    j["consistent_region"] = {{"lower", finite_or_null(e.region.lower, e.region.lower_bounded)},
                              {"upper", finite_or_null(e.region.upper, e.region.upper_bounded)}};
  if (with_truth) j["truth"] = finite_or_null(truth);
  return j;
}

// The logit's own coefficients b_k = beta w_k, per unit of each voice's raw score: defined
// also where beta is near zero or negative and the weights (ratios to beta) are not.
nlohmann::ordered_json coefficients_json(const VoiceFit& f) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (f.outcome != VoiceFit::Outcome::kEstimated) return out;
  for (size_t k = 0; k < f.coefficients.size() && k < f.voices.size(); ++k)
    out.push_back({{"voice", f.voices[k]},
                   {"b", f.coefficients[k]},
                   {"se", k < f.coefficient_se.size() ? finite_or_null(f.coefficient_se[k]) : nullptr}});
  return out;
}

nlohmann::ordered_json statistics_json(const VoiceFit& f) {
  const bool finite_ll = f.outcome == VoiceFit::Outcome::kEstimated || f.outcome == VoiceFit::Outcome::kSeparated;
  nlohmann::ordered_json j;
  j["decisions"] = f.decisions;
  j["episodes"] = f.episodes;
  j["parameters"] = f.parameter_count;
  // Separated: the supremum of the log-likelihood, approached as the precision grows.
  j["log_likelihood"] = finite_ll ? finite_or_null(f.log_likelihood) : nullptr;
  j["log_likelihood_is_supremum"] = f.outcome == VoiceFit::Outcome::kSeparated;
  j["null_log_likelihood"] = f.null_log_likelihood;
  j["mcfadden_r2"] = finite_ll ? finite_or_null(f.mcfadden_r2) : nullptr;
  j["aic"] = finite_ll ? finite_or_null(f.aic) : nullptr;
  j["bic"] = finite_ll ? finite_or_null(f.bic) : nullptr;
  j["held_out"] = {{"folds", f.held_out.folds},
                   {"decisions", f.held_out.decisions},
                   {"agreement", f.held_out.folds ? nlohmann::ordered_json(f.held_out.agreement) : nullptr},
                   {"mean_log_likelihood", f.held_out.folds && f.held_out.log_likelihood_defined
                                               ? nlohmann::ordered_json(f.held_out.mean_log_likelihood)
                                               : nullptr}};
  return j;
}

std::string number_text(double x, bool defined = true) {
  if (!defined || !std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// Where a folder's decisions came from, and how another controller's choices were matched.
nlohmann::ordered_json source_json(const std::string& folder, const fit::FolderDecisions& d) {
  const fit::ChoiceAssignment& a = d.assignment;
  nlohmann::ordered_json j{{"folder", folder},
                           {"source", d.source},
                           {"controller", d.controller},
                           {"episodes", d.episodes},
                           {"decisions", d.decisions.size()}};
  if (d.source != "candidates") {
    j["steps"] = d.steps;
    j["routine_steps"] = d.routine_steps;
  }
  if (a.primitives + a.nearest > 0)
    j["assignment"] = {{"primitives", a.primitives},
                       {"nearest", a.nearest},
                       {"mean_v_error", a.mean_v_error},
                       {"max_v_error", a.max_v_error},
                       {"mean_omega_error", a.mean_omega_error},
                       {"max_omega_error", a.max_omega_error}};
  return j;
}

void print_assignment(const fit::ChoiceAssignment& a) {
  if (a.nearest == 0) return;
  std::printf("choices assigned to the nearest primitive: %lld of %lld; command error |dv| mean %s (max %s), "
              "|domega| mean %s (max %s)\n",
              a.nearest, a.nearest + a.primitives, number_text(a.mean_v_error).c_str(),
              number_text(a.max_v_error).c_str(), number_text(a.mean_omega_error).c_str(),
              number_text(a.max_omega_error).c_str());
}

void print_fit(const VoiceFit& f, const std::vector<double>& truth, bool with_truth) {
  std::printf("%zu decisions from %zu episodes; voices %s", f.decisions, f.episodes, joined(f.voices).c_str());
  if (!f.not_identifiable.empty())
    std::printf("; not identifiable (never vary across the candidates): %s", joined(f.not_identifiable).c_str());
  std::printf("\nweights relative to %s = %s (fixed); outcome: %s\n", f.reference.c_str(),
              number_text(f.reference_weight).c_str(), outcome_note(f).c_str());
  if (f.outcome == VoiceFit::Outcome::kSeparated) {
    std::printf("  %-12s %-28s%s\n", "parameter", "consistent with every choice", with_truth ? "  truth" : "");
    for (size_t p = 0; p < f.parameters.size(); ++p) {
      const ParameterEstimate& e = f.parameters[p];
      std::string range = e.fixed ? "(reference)"
                                  : "[" + (e.region.lower_bounded ? number_text(e.region.lower) : std::string("-inf")) +
                                        ", " + (e.region.upper_bounded ? number_text(e.region.upper) : std::string("inf")) + "]";
      if (e.name == "precision") range = "unbounded (no finite estimate)";
      std::printf("  %-12s %-28s%s\n", e.name.c_str(), range.c_str(),
                  with_truth ? ("  " + number_text(truth[p])).c_str() : "");
    }
  } else {
    std::printf("  %-12s %10s %10s  %-23s %-23s%s\n", "parameter", "estimate", "se", "95% Wald", "95% profile",
                with_truth ? "  truth" : "");
    const bool estimated = f.outcome == VoiceFit::Outcome::kEstimated;
    for (size_t p = 0; p < f.parameters.size(); ++p) {
      const ParameterEstimate& e = f.parameters[p];
      const std::string wald = estimated && !e.fixed ? "[" + number_text(e.wald_lower) + ", " + number_text(e.wald_upper) + "]" : "";
      const std::string prof = estimated && e.has_profile
                                   ? "[" + (e.profile.lower_bounded ? number_text(e.profile.lower) : std::string("-inf")) + ", " +
                                         (e.profile.upper_bounded ? number_text(e.profile.upper) : std::string("inf")) + "]"
                                   : "";
      std::printf("  %-12s %10s %10s  %-23s %-23s%s\n", e.name.c_str(),
                  e.fixed ? "(fixed)" : estimated ? number_text(e.estimate).c_str() : "-",
                  estimated && !e.fixed ? number_text(e.se).c_str() : "", wald.c_str(), prof.c_str(),
                  with_truth ? ("  " + number_text(truth[p])).c_str() : "");
    }
  }
  if (f.outcome == VoiceFit::Outcome::kEstimated) {
    std::printf("coefficients b = precision x weight (se):");
    for (size_t k = 0; k < f.coefficients.size() && k < f.voices.size(); ++k)
      std::printf(" %s %s (%s)", f.voices[k].c_str(), number_text(f.coefficients[k]).c_str(),
                  number_text(k < f.coefficient_se.size() ? f.coefficient_se[k] : NAN).c_str());
    std::printf("\nlog-likelihood %.2f (null %.2f), McFadden R^2 %.3f, AIC %.1f, BIC %.1f\n", f.log_likelihood,
                f.null_log_likelihood, f.mcfadden_r2, f.aic, f.bic);
  }
  if (f.held_out.folds)
    std::printf("held out (%d-fold by episode): top-1 agreement %.1f%% of %zu decisions, mean log-likelihood %s\n",
                f.held_out.folds, 100.0 * f.held_out.agreement, f.held_out.decisions,
                f.held_out.log_likelihood_defined ? number_text(f.held_out.mean_log_likelihood).c_str()
                                                  : "not defined (separated folds)");
}

// The estimates with their 95% intervals, each as a ratio to its truth (or, without one, to its
// configured weight; the precision to its own estimate), so that all share one axis.
void write_estimates_figure(const std::string& stem, const VoiceFit& f, const std::vector<double>& truth, bool with_truth) {
  std::vector<eval::PlotSeries> series;
  double lo = 1.0, hi = 1.0;
  int x = 0;
  for (size_t p = 0; p < f.parameters.size(); ++p) {
    const ParameterEstimate& e = f.parameters[p];
    if (e.fixed) continue;
    const int at = x + 1;  // the next free place along the axis
    double base = with_truth && std::isfinite(truth[p]) ? truth[p] : e.name == "precision" ? e.estimate : truth[p];
    eval::PlotSeries s;
    s.label = e.name;
    if (f.outcome == VoiceFit::Outcome::kEstimated && std::isfinite(base) && base != 0.0) {
      const double l = e.has_profile && e.profile.lower_bounded ? e.profile.lower : e.wald_lower;
      const double u = e.has_profile && e.profile.upper_bounded ? e.profile.upper : e.wald_upper;
      s.x = {static_cast<double>(at)};
      s.y = {e.estimate / base};
      s.lo = {std::min(l, u) / base};
      s.hi = {std::max(l, u) / base};
    } else if (f.outcome == VoiceFit::Outcome::kSeparated && e.name != "precision" && std::isfinite(base) && base > 0.0) {
      // No estimate exists: the dot is the configured (true) weight, the bar the region.
      const double l = e.region.lower_bounded ? e.region.lower / base : -1e3;
      const double u = e.region.upper_bounded ? e.region.upper / base : 1e3;
      s.x = {static_cast<double>(at)};
      s.y = {1.0};
      s.lo = {l};
      s.hi = {u};
    }
    for (double v : s.lo) lo = std::min(lo, v);
    for (double v : s.hi) hi = std::max(hi, v);
    if (s.x.empty()) continue;
    x = at;
    series.push_back(s);
  }
  eval::PlotSeries one;
  one.label = with_truth ? "truth" : "configured";
  one.x = {0.5, x + 0.5};
  one.y = {1.0, 1.0};
  series.push_back(one);
  eval::PlotSpec spec;
  spec.title = f.outcome == VoiceFit::Outcome::kSeparated ? "Weights consistent with every choice" : "Estimates and 95% intervals";
  const bool separated = f.outcome == VoiceFit::Outcome::kSeparated;
  spec.note = separated ? std::string("no estimate exists: bars span the weights consistent with every choice")
                        : std::string(with_truth ? "ratio to the true value" : "ratio to the configured weight (precision: to its estimate)") +
                              "; weights relative to " + f.reference + " = " + number_text(f.reference_weight);
  spec.x_label = "parameter";
  spec.y_label = std::string(separated ? "weight" : "estimate") + (with_truth ? " / truth" : " / configured");
  spec.x_min = 0.5;
  spec.x_max = x + 0.5;
  // Ranges far beyond the truth (an unbounded side) run off the frame rather than squash it.
  spec.y_min = std::max(-2.0, std::min(0.0, std::floor(lo * 10.0) / 10.0));
  spec.y_max = std::min(4.0, std::max(1.2, std::ceil(hi * 10.0) / 10.0));
  eval::write_plot(stem, spec, series);
}

// Each parameter's profile deviance against its distance from the estimate in standard errors
// (a parabola through 3.84 at +-1.96 where the Wald and profile intervals agree), with the 95%
// threshold.
void write_profiles_figure(const std::string& stem, const VoiceFit& f) {
  std::vector<eval::PlotSeries> series;
  double lo = -1.0, hi = 1.0, top = fit::kChiSquare95;
  for (const ParameterEstimate& e : f.parameters) {
    if (!e.has_profile || !(e.se > 0.0)) continue;
    eval::PlotSeries s;
    s.label = e.name;
    for (const fit::ProfilePoint& q : e.profile.curve) {
      s.x.push_back((q.value - e.estimate) / e.se);
      s.y.push_back(q.deviance);
    }
    std::vector<size_t> order(s.x.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.x[a] < s.x[b]; });
    eval::PlotSeries sorted;
    sorted.label = s.label;
    for (size_t i : order) {
      sorted.x.push_back(s.x[i]);
      sorted.y.push_back(std::min(s.y[i], 3.0 * fit::kChiSquare95));
      lo = std::min(lo, s.x[i]);
      hi = std::max(hi, s.x[i]);
      top = std::max(top, sorted.y.back());
    }
    series.push_back(sorted);
  }
  eval::PlotSeries threshold;
  threshold.label = "95% (3.84)";
  threshold.x = {lo, hi};
  threshold.y = {fit::kChiSquare95, fit::kChiSquare95};
  series.push_back(threshold);
  eval::PlotSpec spec;
  spec.title = "Profile likelihoods";
  spec.note = "2 (l_max - profile l); the 95% interval is where the curve is under 3.84";
  spec.x_label = "(value - estimate) / standard error";
  spec.y_label = "deviance";
  spec.x_min = lo;
  spec.x_max = hi;
  spec.y_min = 0.0;
  spec.y_max = std::ceil(top);
  eval::write_plot(stem, spec, series);
}

VoiceFit fit_or_refuse(const fit::Decisions& d, const fit::FitOptions& o) {
  try {
    return fit::fit_voices(d, o);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--reference ") + o.reference + ": " + e.what());
  }
}

int run(const FitCliOptions& o) {
  // The voices' definitions of every folder agree, or nothing is fitted.
  std::vector<Config> configs;
  for (const std::string& folder : o.folders) {
    configs.push_back(fit::folder_config(folder));
    const std::string key = fit::differing_voice_key(configs.front(), configs.back());
    if (!key.empty())
      throw InputError(folder + ": " + key + ": " + config_value_yaml(configs.back(), key) + " differs from " +
                       o.folders.front() + "'s " + config_value_yaml(configs.front(), key) +
                       " (folders pool only when their voices agree)");
  }
  const Config& config = configs.front();
  const std::vector<std::string> planner_voices = fit::enabled_voices(config);
  std::vector<std::string> voices = planner_voices;
  if (!o.voices.empty()) {
    voices = split_list(o.voices);
    for (const std::string& v : voices)
      if (std::find(planner_voices.begin(), planner_voices.end(), v) == planner_voices.end())
        throw InputError("--voices " + o.voices + ": " + v + ": not a voice the planner summed (" + joined(planner_voices) + ")");
    for (size_t i = 0; i < voices.size(); ++i)
      if (std::find(voices.begin(), voices.begin() + static_cast<long>(i), voices[i]) != voices.begin() + static_cast<long>(i))
        throw InputError("--voices " + o.voices + ": " + voices[i] + " twice");
  }
  StagedFolder::check(o.out, "--out", kFitFolder);

  fit::Decisions decisions(voices);
  int episodes = 0;
  nlohmann::ordered_json sources = nlohmann::ordered_json::array();
  fit::ChoiceAssignment assignment;
  for (size_t i = 0; i < o.folders.size(); ++i) {
    const fit::FolderDecisions got = fit::folder_decisions(o.folders[i], configs[i], voices, episodes);
    decisions.append(got.decisions);
    episodes += got.episodes;
    assignment.append(got.assignment);
    sources.push_back(source_json(o.folders[i], got));
  }
  if (decisions.empty())
    throw InputError(joined(o.folders) + ": no decisions to fit (the planner's planned steps with commitment new, "
                     "or another controller's steps that no routine took)");

  fit::FitOptions fo;
  fo.reference = o.reference;
  for (const std::string& v : voices) fo.configured.push_back(fit::configured_weight(config, v));
  fo.folds = o.folds;
  if (std::find(voices.begin(), voices.end(), o.reference) == voices.end() && o.reference != "goal")
    throw InputError("--reference " + o.reference + ": not among the fitted voices (" + joined(voices) + ")");
  const VoiceFit f = fit_or_refuse(decisions, fo);
  const std::vector<double> truth = true_values(config, f);

  nlohmann::ordered_json j;
  j["format"] = 1;
  j["folders"] = o.folders;
  j["voices"] = f.voices;
  j["not_identifiable"] = f.not_identifiable;
  j["reference"] = {{"voice", f.reference}, {"weight", f.reference_weight}};
  j["outcome"] = fit::to_string(f.outcome);
  j["note"] = outcome_note(f);
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (size_t p = 0; p < f.parameters.size(); ++p) params.push_back(parameter_json(f, f.parameters[p], truth[p], o.truth));
  j["parameters"] = params;
  j["coefficients"] = coefficients_json(f);
  j["statistics"] = statistics_json(f);
  j["sources"] = sources;
  j["separation"] = {{"separated", f.separation.separated},
                     {"margin", f.separation.margin},
                     {"ties", f.separation.ties},
                     {"comparisons", f.separation.comparisons}};
  nlohmann::ordered_json profiles = nlohmann::ordered_json::array();
  for (const ParameterEstimate& e : f.parameters) {
    if (!e.has_profile) continue;
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const fit::ProfilePoint& q : e.profile.curve) points.push_back({q.value, q.deviance});
    profiles.push_back({{"name", e.name}, {"points", points}});
  }
  j["profiles"] = profiles;

  std::string compare_table;
  if (o.compare) {
    // The full model and each model without one voice: which voices does the behaviour need?
    nlohmann::ordered_json models = nlohmann::ordered_json::array();
    std::string table;
    for (int drop = -1; drop < static_cast<int>(voices.size()); ++drop) {
      if (drop >= 0 && voices.size() < 2) break;
      std::vector<size_t> keep;
      for (size_t k = 0; k < voices.size(); ++k)
        if (static_cast<int>(k) != drop) keep.push_back(k);
      fit::FitOptions mo = fo;
      mo.profiles = false;
      mo.configured.clear();
      for (size_t k : keep) mo.configured.push_back(fo.configured[k]);
      fit::Decisions sub = drop < 0 ? decisions : decisions.with_voices(keep);
      std::vector<std::string> kept_names = sub.voices();
      if (std::find(kept_names.begin(), kept_names.end(), mo.reference) == kept_names.end()) mo.reference = kept_names.front();
      const VoiceFit m = drop < 0 ? f : fit_or_refuse(sub, mo);
      const std::string name = drop < 0 ? "full" : "-" + voices[static_cast<size_t>(drop)];
      const nlohmann::ordered_json st = statistics_json(m);
      models.push_back({{"model", name},
                        {"voices", m.voices},
                        {"outcome", fit::to_string(m.outcome)},
                        {"parameters", m.parameter_count},
                        {"log_likelihood", st["log_likelihood"]},
                        {"aic", st["aic"]},
                        {"bic", st["bic"]},
                        {"held_out_agreement", st["held_out"]["agreement"]}});
      const bool finite = m.outcome == VoiceFit::Outcome::kEstimated || m.outcome == VoiceFit::Outcome::kSeparated;
      char row[256];
      std::snprintf(row, sizeof row, "  %-14s %6d %12s %10s %10s %9s%%%s\n", name.c_str(), m.parameter_count,
                    number_text(m.log_likelihood, finite).c_str(), number_text(m.aic, finite).c_str(),
                    number_text(m.bic, finite).c_str(), m.held_out.folds ? number_text(100.0 * m.held_out.agreement).c_str() : "-",
                    m.outcome == VoiceFit::Outcome::kSeparated ? "  (separated: log-lik is the supremum)" : "");
      table += row;
    }
    j["compare"] = models;
    char head[256];
    std::snprintf(head, sizeof head, "  %-14s %6s %12s %10s %10s %10s\n", "model", "params", "log-lik", "AIC", "BIC", "held-out");
    compare_table = "models (--compare):\n" + std::string(head) + table;
  }

  // Every file into a folder beside OUT that then replaces it: all or nothing.
  StagedFolder folder(o.out, "--out", kFitFolder);
  try {
    const fs::path dir(folder.path());
    AtomicFile json((dir / "fit.json").string());
    json.write(j.dump(2) + "\n");
    json.commit();
    write_estimates_figure((dir / "fit_estimates").string(), f, truth, o.truth);
    if (f.outcome == VoiceFit::Outcome::kEstimated) write_profiles_figure((dir / "fit_profiles").string(), f);
  } catch (const IoError& e) {
    throw IoError(folder.as_target(e.what()));
  } catch (const InputError& e) {
    throw InputError(folder.as_target(e.what()));
  }
  folder.commit();
  if (!o.quiet) {
    print_fit(f, truth, o.truth);
    print_assignment(assignment);
    std::fputs(compare_table.c_str(), stdout);
  }
  std::printf("fit in %s/fit.json\n", printable(o.out).c_str());
  return 0;
}

}  // namespace

Action register_fit(CLI::App& app) {
  auto o = std::make_shared<FitCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit", "fit the voice weights and policy precision that explain an agent's choices (run and eval folders)");
  cmd->add_option("folders", o->folders, "run folders (aif run --log-candidates) and eval folders (aif eval)")
      ->required();
  cmd->add_option("--out", o->out, "output folder (fit.json and figures)")->capture_default_str();
  cmd->add_option("--voices", o->voices, "fit only these voices, e.g. goal,safety (default: every voice the planner summed)");
  cmd->add_option("--reference", o->reference,
                  "the voice whose weight stays at its configured value, fixing the scale (default goal)")
      ->capture_default_str();
  cmd->add_option("--folds", o->folds, "folds of the held-out check, by episode")
      ->check(integer_in(2, 1000))
      ->capture_default_str();
  cmd->add_flag("--compare", o->compare, "also fit each model without one voice: parameters, log-likelihood, AIC, BIC, held-out agreement");
  cmd->add_flag("--truth", o->truth, "the config's weights (and a softmax precision) are the true values: report and draw them");
  cmd->add_flag("--quiet", o->quiet, "no table: only the line naming the output");
  return [o] { return run(*o); };
}

}  // namespace aif::cli
