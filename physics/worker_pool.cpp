#include "physics/worker_pool.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace brownout::physics {
namespace {

// Set while a thread runs a region's task: a region inside it (none today)
// runs on threads of its own, never on the pool it is part of.
thread_local bool in_region = false;

// One turn of a wait loop: the CPU's pause hint (no system call) for the
// first thousands of turns, then a yield to whatever else wants the core.
inline void pause(unsigned spins) {
  if (spins < 4096)
    __builtin_ia32_pause();
  else
    std::this_thread::yield();
}

class WorkerPool {
 public:
  explicit WorkerPool(unsigned workers) : pid_(getpid()) {
    for (unsigned w = 0; w < workers; ++w) threads_.emplace_back([this, w] { work(w + 1); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  bool run(unsigned tasks, void (*task)(void*, unsigned), void* context) {
    if (in_region || getpid() != pid_ || tasks - 1 > threads_.size()) return false;
    std::unique_lock<std::mutex> owner(owner_, std::try_to_lock);
    if (!owner.owns_lock()) return false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = task;
      context_ = context;
      tasks_ = tasks;
      pending_.store(tasks - 1);
      generation_.fetch_add(1);
    }
    wake_.notify_all();
    in_region = true;
    task(context, 0);
    in_region = false;
    // The workers' chunks are about as long as the caller's: spin for them.
    for (unsigned spins = 0; pending_.load() != 0; ++spins) pause(spins);
    return true;
  }

 private:
  void work(unsigned index) {
    unsigned long seen = 0;
    for (;;) {
      // A region follows another within microseconds inside a step: spin a
      // little before sleeping.
      // (The clock is read every 256 turns: reading it is a good part of a turn.)
      const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
      for (unsigned spins = 0; generation_.load() == seen; ++spins) {
        if (spins % 256 == 255 && std::chrono::steady_clock::now() >= spin_until) break;
        pause(spins);
      }
      void (*task)(void*, unsigned) = nullptr;
      void* context = nullptr;
      unsigned tasks = 0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load() != seen; });
        seen = generation_.load();
        if (stop_) return;
        task = task_;
        context = context_;
        tasks = tasks_;
      }
      if (index < tasks) {
        in_region = true;
        task(context, index);
        in_region = false;
        pending_.fetch_sub(1);
      }
    }
  }

  const pid_t pid_;
  std::vector<std::thread> threads_;
  std::mutex owner_;  // held by the one caller running a region
  std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<unsigned long> generation_{0};
  std::atomic<unsigned> pending_{0};
  bool stop_ = false;
  void (*task_)(void*, unsigned) = nullptr;
  void* context_ = nullptr;
  unsigned tasks_ = 0;
};

}  // namespace

bool run_on_workers(unsigned tasks, void (*task)(void*, unsigned), void* context) {
  if (tasks <= 1) {
    if (tasks == 1) task(context, 0);
    return true;
  }
  // One worker per core beside the caller's.
  static WorkerPool pool(std::max(1u, std::thread::hardware_concurrency()) - 1);
  return pool.run(tasks, task, context);
}

}  // namespace brownout::physics
