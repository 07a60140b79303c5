// Behaviour fits (include/aif/fit/): 60,000 decisions of 9 candidates over 5 voices (about 100
// episodes of the default agent), drawn from a known conditional logit. BM_FitMaximum is the
// fit itself (Newton's maximum and the standard errors), BM_FitReport all that `aif fit`
// reports (profile intervals of every parameter and the 5-fold held-out check too).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "aif/fit/conditional_logit.hpp"
#include "aif/fit/intervals.hpp"
#include "aif/fit/voice_fit.hpp"

namespace aif::fit {
namespace {

const Decisions& sample() {
  static const Decisions d = [] {
    uint64_t s = 11;
    auto uniform = [&] {
      uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    const double b[5] = {3.0, 6.0, 1.5, 0.6, 1.2};
    Decisions out({"goal", "safety", "epistemic", "efficiency", "memory"});
    std::vector<double> rows(9 * 5), p(9);
    for (int n = 0; n < 60000; ++n) {
      double total = 0.0;
      for (size_t c = 0; c < 9; ++c) {
        double x = 0.0;
        for (size_t k = 0; k < 5; ++k) x += b[k] * (rows[c * 5 + k] = uniform());
        total += (p[c] = std::exp(-x));
      }
      double r = uniform() * total;
      size_t chosen = 0;
      while (chosen + 1 < 9 && (r -= p[chosen]) > 0.0) ++chosen;
      out.add(rows.data(), 9, chosen, n / 600);
    }
    return out;
  }();
  return d;
}

void BM_FitMaximum(benchmark::State& state) {
  const Decisions& d = sample();
  const Reference ref{0, 1.0};
  for (auto _ : state) {
    const Maximum m = maximize(d, Subspace::whole(d.voice_count()));
    double se = 0.0;
    for (size_t p = 1; p <= d.voice_count(); ++p) se += standard_error(m.b, m.information, p, ref);
    benchmark::DoNotOptimize(se);
    state.counters["iterations"] = m.iterations;
  }
  state.counters["decisions"] = static_cast<double>(d.size());
}
BENCHMARK(BM_FitMaximum)->Unit(benchmark::kMillisecond);

void BM_FitReport(benchmark::State& state) {
  const Decisions& d = sample();
  FitOptions o;
  o.configured = {1.0, 1.0, 1.0, 1.0, 1.0};
  for (auto _ : state) {
    const VoiceFit f = fit_voices(d, o);
    benchmark::DoNotOptimize(f.log_likelihood);
  }
}
BENCHMARK(BM_FitReport)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace aif::fit
