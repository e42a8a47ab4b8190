#include "tools/job/work_queue.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "common/error.h"

#ifdef BROWNOUT_HAVE_MPI
#include <mpi.h>
#endif

namespace brownout::tools {
namespace {

constexpr int kTagResult = 1;  // worker -> rank 0: "ITEM\nRESULT", or empty for the first request
constexpr int kTagItem = 2;    // rank 0 -> worker: the next item, or -1: no more

// What rank 0's threads and its MPI loop share.
struct Queue {
  explicit Queue(const std::vector<size_t>& all) : items(all) {}
  const std::vector<size_t>& items;
  std::mutex mutex;
  size_t next = 0;
  std::exception_ptr failure;  // the first exception from `done`

  std::optional<size_t> take() {
    const std::lock_guard<std::mutex> lock(mutex);
    if (failure || next >= items.size()) return std::nullopt;
    return items[next++];
  }
  // Calls done under the lock; the first failure stops the hand-out.
  void finish(const std::function<void(size_t, const std::string&)>& done, size_t item, const std::string& result) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (failure) return;
    try {
      done(item, result);
    } catch (...) {
      failure = std::current_exception();
    }
  }
};

#ifdef BROWNOUT_HAVE_MPI
void serve_ranks(const MpiSession& mpi, Queue& queue, const std::function<void(size_t, const std::string&)>& done) {
  int working = mpi.size() - 1;
  std::string buffer;
  while (working > 0) {
    // Probe and nap rather than block: Open MPI's blocking receive spins a
    // core, which rank 0's own worker threads need.
    int ready = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &ready, &status);
    if (!ready) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    buffer.resize(size_t(length));
    MPI_Recv(buffer.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (length > 0) {
      const size_t newline = buffer.find('\n');
      queue.finish(done, std::stoul(buffer.substr(0, newline)), buffer.substr(newline + 1));
    }
    const std::optional<size_t> next = queue.take();
    long long item = next ? (long long)*next : -1;
    MPI_Send(&item, 1, MPI_LONG_LONG, status.MPI_SOURCE, kTagItem, MPI_COMM_WORLD);
    if (!next) --working;
  }
}

void work_for_rank0(const std::function<std::string(size_t)>& work) {
  std::string result;
  for (;;) {
    MPI_Send(result.data(), int(result.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    long long item = -1;
    MPI_Recv(&item, 1, MPI_LONG_LONG, 0, kTagItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (item < 0) return;
    result = std::to_string(item) + "\n" + work(size_t(item));
  }
}
#endif

}  // namespace

void run_work_queue([[maybe_unused]] const MpiSession& mpi, const std::vector<size_t>& items, unsigned threads,
                    const std::function<std::string(size_t)>& work,
                    const std::function<void(size_t, const std::string&)>& done) {
#ifdef BROWNOUT_HAVE_MPI
  if (mpi.active() && mpi.rank() != 0) {
    work_for_rank0(work);
    return;
  }
#endif
  Queue queue(items);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t)
    pool.emplace_back([&] {
      while (const std::optional<size_t> item = queue.take()) queue.finish(done, *item, work(*item));
    });
#ifdef BROWNOUT_HAVE_MPI
  if (mpi.active() && mpi.size() > 1) serve_ranks(mpi, queue, done);
#endif
  for (std::thread& t : pool) t.join();
  // The other ranks were told to stop once the failure was seen.
  if (queue.failure) {
    std::rethrow_exception(queue.failure);
  }
}

}  // namespace brownout::tools
