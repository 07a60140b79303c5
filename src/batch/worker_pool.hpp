// The project's threads (the batch's episodes, aif eval's): a fixed set of workers that run one
// parallel loop at a time over indices 0..n-1, the calling thread working too (run) or watching
// (run_watched). Each thread first takes the indices of its own share (thread t of T:
// [t n / T, (t + 1) n / T)), so that from one loop to the next an index tends to run on the
// same thread and its episode's memory stays in that core's cache; a thread done with its share
// then takes what is left of the others'. Which thread runs an index is thus decided at run
// time, so the work of one index must not depend on the thread: the batch's episodes share
// nothing, which is what makes it deterministic whatever the count.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace aif::batch {

class WorkerPool {
 public:
  // `threads` >= 1 threads in all, the caller of run() being one of them (threads - 1 are
  // started here). If the system refuses some, the pool runs with those it got (started()
  // says how many, refused() why); the results are the same.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  const std::string& refused() const { return refused_; }

  // Runs task(i) for every i in [0, n) and returns when all have finished. If tasks throw,
  // every other index still runs, and the exception of the lowest index is rethrown here.
  // Not reentrant: one run() at a time, from one thread.
  void run(size_t n, const std::function<void(size_t)>& task);

  // The same loop on the started threads alone, the caller watching: it runs no task itself but
  // calls watch(false) about every `period` while they work, and watch(true) once all have
  // finished (n == 0 included). A loop with indices needs a started thread (std::logic_error
  // without). For long tasks whose progress the caller reports.
  void run_watched(size_t n, const std::function<void(size_t)>& task, std::chrono::milliseconds period,
                   const std::function<void(bool finished)>& watch);

 private:
  // Sets up a loop over [0, n) shared among threads first .. threads() - 1 and wakes them.
  void publish(size_t n, const std::function<void(size_t)>& task, size_t first);
  void finish();           // ends the loop: rethrows the kept exception
  void work(int self);     // worker `self`'s loop (1 .. threads - 1; the caller is 0)
  void drain(int self);    // takes indices until none are left, its own share first
  void run_one(size_t i);  // task(i), its exception kept

  std::vector<std::thread> workers_;
  std::string refused_;

  std::mutex mutex_;
  std::condition_variable wake_;      // a new loop, or the end
  std::condition_variable finished_;  // the last worker left the loop
  uint64_t generation_ = 0;           // guarded by mutex_; +1 per run()
  bool stop_ = false;                 // guarded by mutex_
  std::atomic<int> busy_{0};          // workers inside the current loop

  // The current loop (set before generation_ moves on, read by the workers after).
  const std::function<void(size_t)>* task_ = nullptr;
  // Each thread's share of the current loop: the next index to take, and the end.
  struct alignas(64) Share {
    std::atomic<size_t> next{0};
    size_t end = 0;
  };
  std::vector<Share> shares_;  // one per thread asked for; the first threads() are used
  std::atomic<uint64_t> published_{0};  // generation_, readable without the lock (spinning)
  std::exception_ptr error_;          // guarded by mutex_: of the lowest failing index
  size_t error_index_ = SIZE_MAX;
};

}  // namespace aif::batch
