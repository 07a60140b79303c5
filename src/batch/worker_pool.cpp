#include "worker_pool.hpp"

#include <chrono>
#include <stdexcept>
#include <system_error>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace aif::batch {

namespace {

// A thread waiting for the others spins this long before it sleeps: the batch's loops follow
// each other closely (one per batch step), and waking a sleeping thread costs tens of us (on
// the project's 2-core VM, sleeping at once halved the batch's speed at 4 or 8 slots).
constexpr std::chrono::microseconds kSpinTime{50};

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until done() or the spin time is over; whether done() held. It yields every 16 checks
// (about a us), so that on a busy machine the thread it waits for, if it shares this core,
// gets the time it would spin away (measured with the machine's load at 6: pausing alone made 2
// threads 4 times slower than 1; yielding keeps them at about 1 thread's speed).
template <class Done>
bool spin_until(Done&& done) {
  const auto start = std::chrono::steady_clock::now();
  for (unsigned k = 1;; ++k) {
    if (done()) return true;
    if (k % 16 != 0) {
      relax();
      continue;
    }
    if (std::chrono::steady_clock::now() - start >= kSpinTime) return done();
    std::this_thread::yield();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) : shares_(static_cast<size_t>(threads < 1 ? 1 : threads)) {
  for (int t = 1; t < threads; ++t) {
    try {
      workers_.emplace_back([this, t] { work(t); });
    } catch (const std::system_error& e) {
      refused_ = e.what();
      break;
    }
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::run(size_t n, const std::function<void(size_t)>& task) {
  if (n == 0) return;
  publish(n, task, 0);
  drain(0);
  if (!workers_.empty()) {
    const auto done = [&] { return busy_.load(std::memory_order_acquire) == 0; };
    if (!spin_until(done)) {
      std::unique_lock<std::mutex> lock(mutex_);
      finished_.wait(lock, done);
    }
  }
  finish();
}

void WorkerPool::run_watched(size_t n, const std::function<void(size_t)>& task,
                             std::chrono::milliseconds period, const std::function<void(bool)>& watch) {
  if (n > 0) {
    if (workers_.empty()) throw std::logic_error("WorkerPool::run_watched: no started thread");
    publish(n, task, 1);
    const auto done = [&] { return busy_.load(std::memory_order_acquire) == 0; };
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (finished_.wait_for(lock, period, done)) break;
      }
      watch(false);
    }
  }
  watch(true);
  if (n > 0) finish();
}

void WorkerPool::publish(size_t n, const std::function<void(size_t)>& task, size_t first) {
  const auto t = static_cast<size_t>(threads());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    for (size_t p = 0; p < t; ++p) {
      const size_t q = p < first ? 0 : p - first;
      const size_t sharing = t - first;
      shares_[p].next.store(p < first ? 0 : q * n / sharing, std::memory_order_relaxed);
      shares_[p].end = p < first ? 0 : (q + 1) * n / sharing;
    }
    error_ = nullptr;
    error_index_ = SIZE_MAX;
    if (!workers_.empty()) {
      busy_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
      ++generation_;
      published_.store(generation_, std::memory_order_release);
    }
  }
  if (!workers_.empty()) wake_.notify_all();
}

void WorkerPool::finish() {
  task_ = nullptr;
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void WorkerPool::run_one(size_t i) {
  try {
    (*task_)(i);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (i < error_index_) {
      error_index_ = i;
      error_ = std::current_exception();
    }
  }
}

void WorkerPool::drain(int self) {
  const auto t = static_cast<size_t>(threads());
  for (size_t k = 0; k < t; ++k) {
    Share& share = shares_[(static_cast<size_t>(self) + k) % t];
    for (;;) {
      const size_t i = share.next.fetch_add(1, std::memory_order_relaxed);
      if (i >= share.end) break;
      run_one(i);
    }
  }
}

void WorkerPool::work(int self) {
  uint64_t seen = 0;
  for (;;) {
    spin_until([&] { return published_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(self);
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      // The caller may be asleep: notify under the lock it checks busy_ under.
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.notify_one();
    }
  }
}

}  // namespace aif::batch
