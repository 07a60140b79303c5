// Behaviour fits (include/aif/fit/): 60,000 decisions of 9 candidates over 5 voices (about 100
// episodes of the default agent), drawn from a known conditional logit. BM_FitMaximum is the
// fit itself (Newton's maximum and the standard errors), BM_FitReport all that `aif fit`
// reports (profile intervals of every parameter and the 5-fold held-out check too).
//
// BM_Replay/<controller> replays one logged episode of the default room (seed 1) under the
// planner as an observer, as `aif fit` does with a run folder (reading steps.csv, re-simulating,
// checking every pose, scoring the candidates); BM_Episode/<controller> runs the same episode
// as `aif bench` does. Both count steps per second, so their ratio is the replay's speed
// against the agent's own.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "aif/recorded_episode.hpp"
#include "fit/replay.hpp"

#include "fit/conditional_logit.hpp"
#include "fit/intervals.hpp"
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

const char* const kControllers[] = {"active_inference", "reactive"};

Config bench_config(int64_t controller) {
  Config c;
  c.controller.kind = controller == 0 ? ControllerKind::kActiveInference : ControllerKind::kReactive;
  return c;
}

// The run folder of seed 1 under the controller, written once per process.
std::filesystem::path logged_run(int64_t controller) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("aif_replay_bench_" + std::string(kControllers[controller]) + "." +
                                     std::to_string(::getpid()));
  if (!std::filesystem::exists(dir / "summary.json")) {
    RecordedEpisode run(bench_config(controller), "bench", default_scene(), "bench", 1, {});
    run.run();
    run.write(dir.string());
  }
  return dir;
}

void BM_Replay(benchmark::State& state) {
  const Config config = bench_config(state.range(0));
  const std::filesystem::path dir = logged_run(state.range(0));
  const std::vector<std::string> voices{"goal", "safety", "epistemic", "efficiency", "memory"};
  long long steps = 0;
  for (auto _ : state) {
    const FolderDecisions d = replay_run_folder(dir, config, voices, 0);
    steps += d.steps;
    benchmark::DoNotOptimize(d.decisions.size());
  }
  state.SetLabel(kControllers[state.range(0)]);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Replay)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Episode(benchmark::State& state) {
  const Config config = bench_config(state.range(0));
  long long steps = 0;
  for (auto _ : state) {
    Episode e(config, default_scene(), 1);
    e.run();
    steps += e.steps_taken();
  }
  state.SetLabel(kControllers[state.range(0)]);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Episode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aif::fit
