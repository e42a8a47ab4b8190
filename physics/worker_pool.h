#pragma once
// The process's worker threads, started once and kept: a parallel region
// of the physics (a few per 60 Hz step) hands them its chunks instead of
// starting and joining a thread each time (about 50 us a thread on this
// kind of machine, paid on the step's critical path).

#include <cstddef>

namespace brownout::physics {

// Runs task(context, t) for t = 1 .. tasks - 1 on the pool's workers while
// the caller runs task 0 itself, and returns when all are done. Returns
// false, having run nothing, if the pool cannot take them: another caller
// holds it (two states stepped from two threads), it has fewer than
// tasks - 1 workers, or this is a forked child the workers did not follow.
bool run_on_workers(unsigned tasks, void (*task)(void* context, unsigned t), void* context);

}  // namespace brownout::physics
