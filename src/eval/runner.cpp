// `aif eval`'s engine: opens the run folder, plans the shard's episodes still to run, runs them
// on the worker pool and summarises them.
#include "aif/eval/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>

#include "aif/error.hpp"
#include "aif/eval/summary.hpp"
#include "batch/worker_pool.hpp"
#include "run_folder.hpp"
#include "warning.hpp"

namespace aif::eval {

namespace {

using Clock = std::chrono::steady_clock;

void check_options(const EvalSpec& spec, const EvalOptions& options) {
  if (options.jobs < 1 || options.jobs > kMaxJobs)
    throw InputError("--jobs " + std::to_string(options.jobs) + ": expected 1 to " +
                     std::to_string(kMaxJobs) + " worker threads");
  if (spec.episodes < 0) throw InputError("--episodes: expected a non-negative number");
}

// The episodes of the shard (`mine`) not yet in the folder; those found must be of the shard, once each.
std::vector<int> episodes_to_run(const EvalSpec& spec, const std::vector<int>& mine,
                                 const std::vector<EpisodeMetrics>& results, const std::string& episodes_file) {
  {
    std::set<int> seen;
    for (const EpisodeMetrics& m : results) {
      if (m.index >= spec.episodes || !spec.shard.contains(m.index))
        throw InputError(episodes_file + ": episode " + std::to_string(m.index) +
                         " does not belong to this run's shard");
      if (!seen.insert(m.index).second)
        throw InputError(episodes_file + ": episode " + std::to_string(m.index) + " appears twice");
    }
  }
  std::vector<int> todo;
  {
    std::set<int> done;
    for (const EpisodeMetrics& m : results) done.insert(m.index);
    for (int i : mine)
      if (!done.count(i)) todo.push_back(i);
  }
  return todo;
}

// Runs the episodes `todo` on options.jobs worker threads, each appended to the folder as it
// finishes and to `results`; the first failure stops the others taking more. The calling thread
// reports the progress (of `total` episodes) about 5 times a second.
void run_episodes(const EvalSpec& spec, const EvalOptions& options, const std::vector<int>& todo,
                  int total, Clock::time_point t0, RunFolder& folder, std::vector<EpisodeMetrics>& results) {
  Progress progress;
  progress.total = total;
  progress.done = progress.resumed = static_cast<int>(results.size());
  for (const EpisodeMetrics& m : results) progress.successes += m.success ? 1 : 0;

  std::mutex mutex;
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  const auto run_one = [&](size_t k) {
    if (stop) return;
    try {
      const EpisodeMetrics m = run_episode(spec, todo[k]);
      const std::string line = metrics_to_json(m).dump() + "\n";
      std::lock_guard<std::mutex> lock(mutex);
      folder.append(line);
      results.push_back(m);
      ++progress.done;
      progress.successes += m.success ? 1 : 0;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  if (options.progress) options.progress(progress);  // the start, before any worker
  // Fewer threads than asked (the system refuses more) still give the same results.
  const int wanted = std::min<int>(options.jobs, static_cast<int>(todo.size()));
  batch::WorkerPool pool(wanted + 1);  // the calling thread watches
  const int started = pool.threads() - 1;
  if (started < wanted) {
    if (started == 0) throw std::runtime_error("cannot start a worker thread: " + pool.refused());
    warn(options, "--jobs " + std::to_string(options.jobs) + ": started " + std::to_string(started) + " of " +
                      std::to_string(wanted) + " worker threads: " + pool.refused());
  }
  pool.run_watched(todo.size(), run_one, std::chrono::milliseconds(200), [&](bool finished) {
    std::lock_guard<std::mutex> lock(mutex);
    progress.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.finished = finished;
    if (options.progress) options.progress(progress);
  });
  if (error) std::rethrow_exception(error);
}

}  // namespace

nlohmann::ordered_json run_eval(const EvalSpec& spec, const EvalOptions& options) {
  const auto t0 = Clock::now();
  // Open: everything that can be refused is checked before anything is written.
  check_options(spec, options);
  const nlohmann::ordered_json identity = run_identity(spec);
  RunFolder folder(options, identity);
  // Plan: the shard's episodes not yet in the folder. A knob combination that cannot give some
  // episode's room fails here, not halfway through the run (drawing a room costs a fraction of
  // a millisecond).
  const std::vector<int> mine = shard_episodes(spec);
  std::vector<EpisodeMetrics> results = folder.found();
  const std::vector<int> todo = episodes_to_run(spec, mine, results, folder.episodes_file());
  validate_room_seeds(spec, todo);
  // Run.
  folder.begin(spec.config);
  const int total = static_cast<int>(mine.size());
  run_episodes(spec, options, todo, total, t0, folder, results);
  // Summarise, over the episodes in index order.
  std::sort(results.begin(), results.end(),
            [](const EpisodeMetrics& a, const EpisodeMetrics& b) { return a.index < b.index; });
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::ordered_json summary = summarize(results, identity, total, wall);
  folder.write_summary(summary);
  return summary;
}

}  // namespace aif::eval
