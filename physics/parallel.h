#pragma once
// Splits [0, n) into contiguous chunks, one per thread. Each index is
// handled by exactly one thread in a fixed order, so results do not depend
// on the number of threads.

#include <algorithm>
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

}  // namespace brownout::physics
