#pragma once
// A dynamic work queue over threads and MPI ranks: items go one at a time
// to whichever worker is free, so long and short items balance themselves.
// Rank 0 hands them out and also works on them with its own threads; the
// other ranks ask for an item, work on it, send the result back and ask
// again. Without MPI (or in a world of one) it is a pool of threads.

#include <functional>
#include <string>
#include <vector>

#include "tools/job/mpi_session.h"

namespace brownout::tools {

// `work(item)` runs on some rank for every item (it must not throw);
// `done(item, result)` runs on rank 0 only, one call at a time, in the
// order results arrive. Rank 0 works with `threads` threads (>= 1). An
// exception from `done` stops the hand-out (the other ranks are told there
// is no more) and is rethrown on rank 0 once every worker has stopped.
void run_work_queue(const MpiSession& mpi, const std::vector<size_t>& items, unsigned threads,
                    const std::function<std::string(size_t)>& work,
                    const std::function<void(size_t, const std::string&)>& done);

}  // namespace brownout::tools
