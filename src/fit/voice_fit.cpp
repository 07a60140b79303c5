#include "aif/fit/voice_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fit/cholesky.hpp"
#include "fit/conditional_logit.hpp"
#include "fit/intervals.hpp"

namespace aif::fit {

const char* to_string(VoiceFit::Outcome o) {
  switch (o) {
    case VoiceFit::Outcome::kEstimated: return "estimated";
    case VoiceFit::Outcome::kSeparated: return "separated";
    case VoiceFit::Outcome::kUnbounded: return "unbounded";
    case VoiceFit::Outcome::kSingular: return "singular";
  }
  return "?";
}

VoiceFit fit_voices(const Decisions& all, const FitOptions& options) {
  if (all.empty()) throw std::invalid_argument("no decisions to fit");
  if (options.configured.size() != all.voice_count())
    throw std::invalid_argument("one configured weight per voice is needed");
  VoiceFit out;
  std::vector<size_t> keep;
  std::vector<double> weights;
  for (size_t k = 0; k < all.voice_count(); ++k) {
    if (all.varies(k)) {
      keep.push_back(k);
      out.voices.push_back(all.voices()[k]);
      weights.push_back(options.configured[k]);
    } else {
      out.not_identifiable.push_back(all.voices()[k]);
    }
  }
  if (keep.empty()) throw std::invalid_argument("no voice varies across the candidates of any decision: nothing is identifiable");
  const auto named = std::find(out.voices.begin(), out.voices.end(), options.reference);
  const auto anywhere = std::find(all.voices().begin(), all.voices().end(), options.reference);
  if (named == out.voices.end() && anywhere != all.voices().end())
    throw std::invalid_argument("the reference voice " + options.reference +
                                " never varies across the candidates: it cannot fix the scale");
  Reference ref;
  ref.voice = named == out.voices.end() ? 0 : static_cast<size_t>(named - out.voices.begin());
  ref.weight = weights[ref.voice];
  if (!(ref.weight > 0.0) || !std::isfinite(ref.weight))
    throw std::invalid_argument("the reference voice " + out.voices[ref.voice] + " needs a configured weight > 0");
  out.reference = out.voices[ref.voice];
  out.reference_weight = ref.weight;

  const Decisions d = keep.size() == all.voice_count() ? all : all.with_voices(keep);
  const size_t k = d.voice_count();
  out.decisions = d.size();
  out.episodes = d.episodes().size();
  out.parameter_count = static_cast<int>(k);
  out.null_log_likelihood = null_log_likelihood(d);

  auto name_of = [&](size_t p) { return p == k ? std::string("precision") : out.voices[p]; };
  // A finite maximum rules separation out; only when Newton finds none is the (costlier) linear
  // program asked whether every choice can be made strict.
  const Maximum best = maximize(d, Subspace::whole(k));
  out.iterations = best.iterations;
  if (best.status != Maximum::Status::kFinite) out.separation = find_separation(d);
  out.held_out = cross_validate(d, options.folds, best.status == Maximum::Status::kFinite ? best.b : std::vector<double>{});
  if (out.separation.separated) {
    out.outcome = VoiceFit::Outcome::kSeparated;
    out.coefficients = out.separation.direction;
    // The supremum of l: every choice certain, but for ties with the chosen candidate.
    out.log_likelihood = 0.0;
    for (size_t n = 0; n < d.size(); ++n) {
      size_t tied = 1;
      for (size_t c = 0; c < d.candidates(n); ++c)
        if (c != d.chosen(n) && std::equal(d.row(n, c), d.row(n, c) + k, d.row(n, d.chosen(n)))) ++tied;
      out.log_likelihood -= std::log(static_cast<double>(tied));
    }
    std::vector<RatioRange> ranges;
    if (out.separation.direction[ref.voice] > 0.0) ranges = consistent_ratios(d, ref.voice, out.separation.direction);
    for (size_t p = 0; p <= k; ++p) {
      ParameterEstimate e;
      e.name = name_of(p);
      e.fixed = p == ref.voice;
      if (p < k && !ranges.empty()) {
        e.region = ranges[p];
        e.region.lower *= ref.weight;
        e.region.upper *= ref.weight;
      } else if (p == k) {
        e.region = {0.0, 0.0, true, false};  // beta: unbounded above
      } else {
        e.region = {0.0, 0.0, false, false};
      }
      if (e.fixed) e.estimate = ref.weight;
      out.parameters.push_back(e);
    }
  } else {
    out.coefficients = best.b;
    out.log_likelihood = best.log_likelihood;
    out.coefficient_se.assign(k, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> l;
    if (best.status == Maximum::Status::kFinite && cholesky(best.information, k, l)) {
      const std::vector<double> covariance = cholesky_inverse(l, k);
      for (size_t j = 0; j < k; ++j) out.coefficient_se[j] = std::sqrt(covariance[j * k + j]);
    }
    if (best.status == Maximum::Status::kUnbounded) out.outcome = VoiceFit::Outcome::kUnbounded;
    else if (best.status != Maximum::Status::kFinite) out.outcome = VoiceFit::Outcome::kSingular;
    for (size_t p = 0; p <= k; ++p) {
      ParameterEstimate e;
      e.name = name_of(p);
      e.fixed = p == ref.voice;
      e.estimate = parameter_value(best.b, p, ref);
      if (out.outcome == VoiceFit::Outcome::kEstimated && !e.fixed) {
        e.se = standard_error(best.b, best.information, p, ref);
        e.wald_lower = e.estimate - kZ95 * e.se;
        e.wald_upper = e.estimate + kZ95 * e.se;
        if (options.profiles && std::isfinite(e.se)) {
          e.profile = profile_interval(d, best, p, ref, e.se);
          e.has_profile = true;
        }
      }
      out.parameters.push_back(e);
    }
  }
  out.mcfadden_r2 = 1.0 - out.log_likelihood / out.null_log_likelihood;
  out.aic = 2.0 * out.parameter_count - 2.0 * out.log_likelihood;
  out.bic = out.parameter_count * std::log(static_cast<double>(out.decisions)) - 2.0 * out.log_likelihood;
  return out;
}

}  // namespace aif::fit
