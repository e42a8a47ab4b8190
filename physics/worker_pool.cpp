#include "physics/worker_pool.h"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace brownout::physics {
namespace {

// Set while a thread runs a region's task: a region inside it runs on
// threads of its own, never on the pool it is part of.
thread_local bool in_region = false;

// Set in a forked child, which the workers do not follow (checked at every
// region: a flag, where asking for the process id is a system call).
std::atomic<bool> forked{false};

// One turn of a wait loop: the CPU's pause hint (no system call) for the
// first thousands of turns, then a yield to whatever else wants the core.
inline void pause(unsigned spins) {
  if (spins >= 4096) {
    std::this_thread::yield();
    return;
  }
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

class WorkerPool {
 public:
  WorkerPool() {
    pthread_atfork(nullptr, nullptr, [] { forked.store(true); });
  }
  // Never destroyed (see pool()): no worker outlives it, and nothing at
  // exit can reach a destroyed one.
  ~WorkerPool() = delete;

  bool run(unsigned tasks, void (*task)(void*, unsigned), void* context) {
    if (in_region || forked.load()) return false;
    std::unique_lock<std::mutex> owner(owner_, std::try_to_lock);
    if (!owner.owns_lock()) return false;
    // Workers are started as regions first ask for them, up to one per
    // core beside the caller's.
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    if (tasks > cores) return false;
    while (threads_.size() < tasks - 1) {
      const unsigned index = unsigned(threads_.size()) + 1;
      threads_.emplace_back([this, index] { work(index); });
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = task;
      context_ = context;
      tasks_ = tasks;
      error_ = nullptr;
      pending_.store(tasks - 1);
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    std::exception_ptr mine;
    in_region = true;
    try {
      task(context, 0);
    } catch (...) {
      mine = std::current_exception();
    }
    in_region = false;
    // The workers' chunks are about as long as the caller's: spin for them.
    // (Also when the caller's own chunk threw: theirs point into its frame.)
    for (unsigned spins = 0; pending_.load() != 0; ++spins) pause(spins);
    regions_run_.fetch_add(1);
    if (mine) std::rethrow_exception(mine);
    if (error_) std::rethrow_exception(error_);
    return true;
  }

  size_t regions_run() const { return regions_run_.load(); }

 private:
  void work(unsigned index) {
    unsigned long seen = 0;
    bool worked = false;
    for (;;) {
      // A region follows another within microseconds inside a step: a
      // worker that took part in the last one spins a little before
      // sleeping (the clock read every 256 turns: reading it is a good
      // part of a turn).
      if (worked) {
        const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
        for (unsigned spins = 0; generation_.load() == seen; ++spins) {
          if (spins % 256 == 255 && std::chrono::steady_clock::now() >= spin_until) break;
          pause(spins);
        }
      }
      void (*task)(void*, unsigned) = nullptr;
      void* context = nullptr;
      unsigned tasks = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load() != seen; });
        seen = generation_.load();
        task = task_;
        context = context_;
        tasks = tasks_;
      }
      worked = index < tasks;
      if (!worked) continue;
      in_region = true;
      try {
        task(context, index);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      in_region = false;
      pending_.fetch_sub(1);
    }
  }

  std::vector<std::thread> threads_;  // started by the owner only
  std::mutex owner_;                  // held by the one caller running a region
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<unsigned long> generation_{0};
  std::atomic<unsigned> pending_{0};
  std::atomic<size_t> regions_run_{0};
  void (*task_)(void*, unsigned) = nullptr;
  void* context_ = nullptr;
  unsigned tasks_ = 0;
  std::exception_ptr error_;  // the first a worker threw in this region
};

WorkerPool& pool() {
  // Made once and never destroyed: a thread still stepping at exit, or a
  // forked child's exit, must not meet a pool being torn down.
  static WorkerPool* p = new WorkerPool();
  return *p;
}

}  // namespace

bool run_on_workers(unsigned tasks, void (*task)(void*, unsigned), void* context) {
  if (tasks <= 1) {
    if (tasks == 1) task(context, 0);
    return true;
  }
  return pool().run(tasks, task, context);
}

size_t regions_run_on_workers() { return pool().regions_run(); }

}  // namespace brownout::physics
