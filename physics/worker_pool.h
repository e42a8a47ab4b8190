#pragma once
// The process's worker threads, started once and kept: a parallel region
// of the physics (a few per 60 Hz step) hands them its chunks instead of
// starting and joining a thread each time (about 50 us a thread on this
// kind of machine, paid on the step's critical path).

#include <cstddef>

namespace brownout::physics {

// Runs task(context, t) for t = 1 .. tasks - 1 on the pool's workers while
// the caller runs task 0 itself, and returns when all are done; an
// exception from any task is rethrown here once all have finished (the
// caller's own first). Returns false, having run nothing, if the pool
// cannot take them: another caller holds it (two states stepped from two
// threads), the region is inside another region, it asks for more tasks
// than the machine has cores, or this is a forked child the workers did
// not follow. Workers are started as regions first need them.
bool run_on_workers(unsigned tasks, void (*task)(void* context, unsigned t), void* context);

// How many regions have run on the workers (for tests and diagnostics).
size_t regions_run_on_workers();

}  // namespace brownout::physics
