#pragma once
// Parallel loops over [0, n) whose every index is handled exactly once:
// parallel_for in contiguous chunks, one per thread; parallel_for_dynamic
// in small runs taken as threads finish. Either way each index's work is
// its own, so results do not depend on the number of threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <type_traits>
#include <vector>

#include "physics/worker_pool.h"

namespace brownout::physics {

// Threads to use when the caller does not say: the machine's cores.
inline unsigned default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

// `min_chunk`: items per thread below which a thread costs more than it
// saves (a few hundred cheap items; one for expensive ones).
template <class Fn>
void parallel_for(size_t n, unsigned threads, Fn&& fn, size_t min_chunk = 256) {
  threads = unsigned(std::min<size_t>(threads, std::max<size_t>(1, n / min_chunk)));
  if (threads <= 1) {
    fn(size_t(0), n);
    return;
  }
  const size_t chunk = (n + threads - 1) / threads;
  // The same chunks on the kept workers, or on threads of their own.
  struct Region {
    std::remove_reference_t<Fn>* fn;
    size_t n, chunk;
  } region{&fn, n, chunk};
  auto task = [](void* context, unsigned t) {
    const Region& r = *static_cast<const Region*>(context);
    const size_t begin = std::min(r.n, t * r.chunk), end = std::min(r.n, begin + r.chunk);
    (*r.fn)(begin, end);
  };
  if (run_on_workers(threads, task, &region)) return;
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back([&region, task, t] { task(&region, t); });
  task(&region, 0);
  for (auto& th : pool) th.join();
}

// For items whose cost varies (boxes of points beside the vortices or far
// from them): `threads` threads take `grain` items at a time from a shared
// counter until none are left, calling fn(thread, begin, end), `thread` in
// [0, threads) for the caller's per-thread scratch. No thread waits for
// another's longer share. Which thread takes an item changes from run to
// run: fn must give each item a result that depends on the item alone.
template <class Fn>
void parallel_for_dynamic(size_t n, unsigned threads, size_t grain, Fn&& fn) {
  grain = std::max<size_t>(1, grain);
  const size_t grabs = (n + grain - 1) / grain;
  threads = unsigned(std::clamp<size_t>(grabs, 1, std::max(1u, threads)));
  std::atomic<size_t> next{0};
  parallel_for(
      threads, threads,
      [&](size_t t0, size_t t1) {
        for (size_t t = t0; t < t1; ++t)
          for (size_t g = next.fetch_add(1, std::memory_order_relaxed); g < grabs;
               g = next.fetch_add(1, std::memory_order_relaxed))
            fn(unsigned(t), g * grain, std::min(n, (g + 1) * grain));
      },
      1);
}

}  // namespace brownout::physics
